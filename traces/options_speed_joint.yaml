# options_speed_joint: from the main menu set each speed option by taps, enter the mode, clap, jog, clap, back.
version: 1
duration_s: 11.2
seed: 51
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
    keyframes:
      - {t: 3.2, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.5, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 4.5, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 4.8, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.45, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.75, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 9.75, palm_mm: [-75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 10.05, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [75, 200, 0]}
    keyframes:
      - {t: 3.2, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.5, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 4.5, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 4.8, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.45, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.75, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 9.75, palm_mm: [75, 200, 0], rpy_deg: [40, 0, 0]}
      - {t: 10.05, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 0.5, tap: {hand: left, finger: pinky}}
  - {t: 0.85, tap: {hand: left, finger: middle}}
  - {t: 1.2, tap: {hand: left, finger: index}}
  - {t: 1.55, tap: {hand: right, finger: pinky}}
  - {t: 1.9, tap: {hand: right, finger: pinky}}
  - {t: 2.25, tap: {hand: left, finger: middle}}
  - {t: 2.8, clap: {}}
  - {t: 5.1, clap: {}}
  - {t: 5.4, tap: {hand: right, finger: pinky}}
  - {t: 5.75, tap: {hand: left, finger: pinky}}
  - {t: 6.1, tap: {hand: left, finger: middle}}
  - {t: 6.45, tap: {hand: left, finger: ring}}
  - {t: 6.8, tap: {hand: right, finger: pinky}}
  - {t: 7.15, tap: {hand: right, finger: pinky}}
  - {t: 7.5, tap: {hand: left, finger: middle}}
  - {t: 8.05, clap: {}}
  - {t: 10.35, clap: {}}
  - {t: 10.65, tap: {hand: right, finger: pinky}}
