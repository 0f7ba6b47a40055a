# linear_rotation: clap, then turn both hands 40 deg in roll +/-, pitch +/-, yaw +/- for 1 s each.
version: 1
duration_s: 11.2
seed: 21
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.3, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 40]}
      - {t: 2.3, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 40]}
      - {t: 2.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.9, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, -40]}
      - {t: 3.9, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, -40]}
      - {t: 4.2, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.5, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 5.5, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 5.8, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.1, palm_mm: [-75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 7.1, palm_mm: [-75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 7.4, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.7, palm_mm: [-75, 200, 0], rpy_deg: [0, 40, 0]}
      - {t: 8.7, palm_mm: [-75, 200, 0], rpy_deg: [0, 40, 0]}
      - {t: 9, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 9.3, palm_mm: [-75, 200, 0], rpy_deg: [0, -40, 0]}
      - {t: 10.3, palm_mm: [-75, 200, 0], rpy_deg: [0, -40, 0]}
      - {t: 10.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.3, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 40]}
      - {t: 2.3, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 40]}
      - {t: 2.6, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.9, palm_mm: [75, 200, 0], rpy_deg: [0, 0, -40]}
      - {t: 3.9, palm_mm: [75, 200, 0], rpy_deg: [0, 0, -40]}
      - {t: 4.2, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.5, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 5.5, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 5.8, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.1, palm_mm: [75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 7.1, palm_mm: [75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 7.4, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.7, palm_mm: [75, 200, 0], rpy_deg: [0, 40, 0]}
      - {t: 8.7, palm_mm: [75, 200, 0], rpy_deg: [0, 40, 0]}
      - {t: 9, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 9.3, palm_mm: [75, 200, 0], rpy_deg: [0, -40, 0]}
      - {t: 10.3, palm_mm: [75, 200, 0], rpy_deg: [0, -40, 0]}
      - {t: 10.6, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 0.5, clap: {}}
  - {t: 10.9, clap: {}}
