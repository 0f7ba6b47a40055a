# options_plane: push +X 150, +Y 130, down 120 mm and roll 40 deg with the left thumb shifted,
# then the same without it.
version: 1
duration_s: 5.1
seed: 91
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.3, palm_mm: [55, 80, 150], rpy_deg: [0, 0, 40]}
      - {t: 2.3, palm_mm: [55, 80, 150], rpy_deg: [0, 0, 40]}
      - {t: 2.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.9, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.2, palm_mm: [55, 80, 150], rpy_deg: [0, 0, 40]}
      - {t: 4.2, palm_mm: [55, 80, 150], rpy_deg: [0, 0, 40]}
      - {t: 4.5, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.3, palm_mm: [205, 80, 150], rpy_deg: [0, 0, 40]}
      - {t: 2.3, palm_mm: [205, 80, 150], rpy_deg: [0, 0, 40]}
      - {t: 2.6, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.9, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.2, palm_mm: [205, 80, 150], rpy_deg: [0, 0, 40]}
      - {t: 4.2, palm_mm: [205, 80, 150], rpy_deg: [0, 0, 40]}
      - {t: 4.5, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 0.5, clap: {}}
  - {t: 0.8, thumb_shift: left, until: 2.7}
  - {t: 4.8, clap: {}}
