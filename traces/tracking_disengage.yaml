# tracking_disengage: clap, push right, both hands lost for 3 s, back still pushing right:
# nothing moves until the clap at 6.2 s, which re-engages at the current hand pose.
version: 1
duration_s: 7
seed: 112
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
    keyframes:
      - {t: 0.8, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.1, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [75, 200, 0]}
    keyframes:
      - {t: 0.8, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.1, palm_mm: [225, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 0.5, clap: {}}
  - {t: 2.0, lost: both, until: 5.0}
  - {t: 6.2, clap: {}}
