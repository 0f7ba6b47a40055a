# tracking_softener: clap, push right (robot +Y at 40 mm/s), both hands lost for 1 s and
# back still pushing right: the softener ramps the speed back over 2 s.
version: 1
duration_s: 7
seed: 111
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
  - {t: 2.5, lost: both, until: 3.5}
