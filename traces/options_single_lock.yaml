# options_single_lock: push +X 150 mm and down 120 mm with the right thumb shifted, then the
# same without it, then +X 120 mm and down 150 mm with the thumb shifted.
version: 1
duration_s: 7
seed: 91
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.3, palm_mm: [-75, 80, 150], rpy_deg: [0, 0, 0]}
      - {t: 2.3, palm_mm: [-75, 80, 150], rpy_deg: [0, 0, 0]}
      - {t: 2.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.9, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.2, palm_mm: [-75, 80, 150], rpy_deg: [0, 0, 0]}
      - {t: 4.2, palm_mm: [-75, 80, 150], rpy_deg: [0, 0, 0]}
      - {t: 4.5, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.8, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.1, palm_mm: [-75, 50, 120], rpy_deg: [0, 0, 0]}
      - {t: 6.1, palm_mm: [-75, 50, 120], rpy_deg: [0, 0, 0]}
      - {t: 6.4, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.3, palm_mm: [75, 80, 150], rpy_deg: [0, 0, 0]}
      - {t: 2.3, palm_mm: [75, 80, 150], rpy_deg: [0, 0, 0]}
      - {t: 2.6, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.9, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.2, palm_mm: [75, 80, 150], rpy_deg: [0, 0, 0]}
      - {t: 4.2, palm_mm: [75, 80, 150], rpy_deg: [0, 0, 0]}
      - {t: 4.5, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.8, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.1, palm_mm: [75, 50, 120], rpy_deg: [0, 0, 0]}
      - {t: 6.1, palm_mm: [75, 50, 120], rpy_deg: [0, 0, 0]}
      - {t: 6.4, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 0.5, clap: {}}
  - {t: 0.8, thumb_shift: right, until: 2.7}
  - {t: 4.6, thumb_shift: right, until: 6.5}
  - {t: 6.7, clap: {}}
