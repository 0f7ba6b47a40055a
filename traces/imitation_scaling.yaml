# imitation_scaling: for Precise, Normal, Big: set the scaling by taps, enter imitation,
# clap, move both hands 60 mm right at 50 mm/s, clap, hands back, back to main. No noise, so
# the mean velocity is the hands' exactly times the scaling.
version: 1
duration_s: 16.45
seed: 61
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
    keyframes:
      - {t: 3.2, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.4, palm_mm: [-15, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.8, palm_mm: [-15, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.1, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.45, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 9.65, palm_mm: [-15, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 10.05, palm_mm: [-15, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 10.35, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 13.7, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 14.9, palm_mm: [-15, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 15.3, palm_mm: [-15, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 15.6, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [75, 200, 0]}
    keyframes:
      - {t: 3.2, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.4, palm_mm: [135, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.8, palm_mm: [135, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.1, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.45, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 9.65, palm_mm: [135, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 10.05, palm_mm: [135, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 10.35, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 13.7, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 14.9, palm_mm: [135, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 15.3, palm_mm: [135, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 15.6, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 0.5, tap: {hand: left, finger: pinky}}
  - {t: 0.85, tap: {hand: left, finger: ring}}
  - {t: 1.2, tap: {hand: left, finger: index}}
  - {t: 1.55, tap: {hand: right, finger: pinky}}
  - {t: 1.9, tap: {hand: right, finger: pinky}}
  - {t: 2.25, tap: {hand: right, finger: index}}
  - {t: 2.8, clap: {}}
  - {t: 4.7, clap: {}}
  - {t: 5.4, tap: {hand: right, finger: pinky}}
  - {t: 5.75, tap: {hand: left, finger: pinky}}
  - {t: 6.1, tap: {hand: left, finger: ring}}
  - {t: 6.45, tap: {hand: left, finger: middle}}
  - {t: 6.8, tap: {hand: right, finger: pinky}}
  - {t: 7.15, tap: {hand: right, finger: pinky}}
  - {t: 7.5, tap: {hand: right, finger: index}}
  - {t: 8.05, clap: {}}
  - {t: 9.95, clap: {}}
  - {t: 10.65, tap: {hand: right, finger: pinky}}
  - {t: 11, tap: {hand: left, finger: pinky}}
  - {t: 11.35, tap: {hand: left, finger: ring}}
  - {t: 11.7, tap: {hand: left, finger: ring}}
  - {t: 12.05, tap: {hand: right, finger: pinky}}
  - {t: 12.4, tap: {hand: right, finger: pinky}}
  - {t: 12.75, tap: {hand: right, finger: index}}
  - {t: 13.3, clap: {}}
  - {t: 15.2, clap: {}}
  - {t: 15.9, tap: {hand: right, finger: pinky}}
