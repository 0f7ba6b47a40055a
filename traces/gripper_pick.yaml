# gripper_pick: linear commandment at Fast (120 mm/s). Clap; jog +X 100 mm over the cube and
# down until the table wall holds the open fingertips beside it; left fist + right hand
# tilted up: grab; lift ~120 mm; lower; left fist + right hand tilted down: release; jog up
# away; clap.
version: 1
duration_s: 14
seed: 81
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.3, palm_mm: [-75, 50, 150], rpy_deg: [0, 0, 0]}
      - {t: 1.933, palm_mm: [-75, 50, 150], rpy_deg: [0, 0, 0]}
      - {t: 2.233, palm_mm: [-75, 50, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.3, palm_mm: [-75, 50, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.8, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.8, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.2, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.5, palm_mm: [-75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.3, palm_mm: [-75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.2, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.5, palm_mm: [-75, 50, 0], rpy_deg: [0, 0, 0]}
      - {t: 10, palm_mm: [-75, 50, 0], rpy_deg: [0, 0, 0]}
      - {t: 10.3, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 10.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 10.8, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 11.2, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 11.4, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 11.7, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 12, palm_mm: [-75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 12.5, palm_mm: [-75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 12.8, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.3, palm_mm: [75, 50, 150], rpy_deg: [0, 0, 0]}
      - {t: 1.933, palm_mm: [75, 50, 150], rpy_deg: [0, 0, 0]}
      - {t: 2.233, palm_mm: [75, 50, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.3, palm_mm: [75, 50, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.6, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.8, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 5.6, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 5.8, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.2, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.5, palm_mm: [75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.3, palm_mm: [75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.6, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.2, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.5, palm_mm: [75, 50, 0], rpy_deg: [0, 0, 0]}
      - {t: 10, palm_mm: [75, 50, 0], rpy_deg: [0, 0, 0]}
      - {t: 10.3, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 10.6, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 10.8, palm_mm: [75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 11.2, palm_mm: [75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 11.4, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 11.7, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 12, palm_mm: [75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 12.5, palm_mm: [75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 12.8, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 0.5, clap: {}}
  - {t: 4.8, fist: left, until: 6.0}
  - {t: 10.5, fist: left, until: 11.5}
  - {t: 13.2, clap: {}}
