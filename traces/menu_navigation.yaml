# menu_navigation: a clap at the main menu (ignored), then taps: Teaching, back, Jog by
# joints, back, Linear, back, Options > Speed, back, Scaling, back, Dimensions, back,
# back, Imitation, back, Linear; there a clap, a push up, a clap and back to main.
version: 1
duration_s: 10.25
seed: 41
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
    keyframes:
      - {t: 7.65, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.95, palm_mm: [-75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.95, palm_mm: [-75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 9.25, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [75, 200, 0]}
    keyframes:
      - {t: 7.65, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.95, palm_mm: [75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 8.95, palm_mm: [75, 350, 0], rpy_deg: [0, 0, 0]}
      - {t: 9.25, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 0.4, clap: {}}
  - {t: 1, tap: {hand: left, finger: index}}
  - {t: 1.35, tap: {hand: right, finger: pinky}}
  - {t: 1.7, tap: {hand: left, finger: middle}}
  - {t: 2.05, tap: {hand: right, finger: pinky}}
  - {t: 2.4, tap: {hand: left, finger: ring}}
  - {t: 2.75, tap: {hand: right, finger: pinky}}
  - {t: 3.1, tap: {hand: left, finger: pinky}}
  - {t: 3.45, tap: {hand: left, finger: middle}}
  - {t: 3.8, tap: {hand: right, finger: pinky}}
  - {t: 4.15, tap: {hand: left, finger: ring}}
  - {t: 4.5, tap: {hand: right, finger: pinky}}
  - {t: 4.85, tap: {hand: left, finger: pinky}}
  - {t: 5.2, tap: {hand: right, finger: pinky}}
  - {t: 5.55, tap: {hand: right, finger: pinky}}
  - {t: 5.9, tap: {hand: right, finger: index}}
  - {t: 6.25, tap: {hand: right, finger: pinky}}
  - {t: 6.6, tap: {hand: left, finger: ring}}
  - {t: 7.25, clap: {}}
  - {t: 9.55, clap: {}}
  - {t: 9.85, tap: {hand: right, finger: pinky}}
