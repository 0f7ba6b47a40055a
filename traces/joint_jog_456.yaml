# joint_jog_456: clap, then for each joint: tap its finger (left index = joint 1 ...
# right middle = joint 6), tilt both hands 40 deg up for 0.8 s, level, 40 deg down, level.
version: 1
duration_s: 10.6
seed: 31
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
    keyframes:
      - {t: 1.3, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.5, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 2.3, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 2.5, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.8, palm_mm: [-75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 3.6, palm_mm: [-75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 3.8, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.3, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.5, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 5.3, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 5.5, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.8, palm_mm: [-75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 6.6, palm_mm: [-75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 6.8, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.3, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.5, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 8.3, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 8.5, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.8, palm_mm: [-75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 9.6, palm_mm: [-75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 9.8, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [75, 200, 0]}
    keyframes:
      - {t: 1.3, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.5, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 2.3, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 2.5, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.6, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.8, palm_mm: [75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 3.6, palm_mm: [75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 3.8, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.3, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.5, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 5.3, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 5.5, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.6, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.8, palm_mm: [75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 6.6, palm_mm: [75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 6.8, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.3, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.5, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 8.3, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 8.5, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.6, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.8, palm_mm: [75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 9.6, palm_mm: [75, 200, 0], rpy_deg: [-40, 0, 0]}
      - {t: 9.8, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 0.5, clap: {}}
  - {t: 1, tap: {hand: left, finger: pinky}}
  - {t: 4, tap: {hand: right, finger: index}}
  - {t: 7, tap: {hand: right, finger: middle}}
  - {t: 10.3, clap: {}}
