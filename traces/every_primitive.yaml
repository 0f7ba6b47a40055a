# Every primitive once, for recogniser and expander tests: a smooth and a linear
# keyframe segment, a roll of the right hand, a clap (0.5 s, custom gap), a left fist,
# right index and left pinky taps, a right thumb shift, a left pinch, and a tracking
# loss of both hands; light position noise (0.3 mm), seed 7.
version: 1
rate_hz: 200
duration_s: 6.0
seed: 7
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0], rpy_deg: [0, 0, 0]}
    keyframes:
      - {t: 2.0, palm_mm: [-150, 200, 0]}
      - {t: 3.0, palm_mm: [-150, 250, -50], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 2.0, rpy_deg: [0, 0, 0]}
      - {t: 3.0, palm_mm: [150, 250, -50], rpy_deg: [0, 0, -30]}
      - {t: 3.5, rpy_deg: [0, 0, 0], ease: smooth}
events:
  - {t: 0.5, clap: {approach_s: 0.15, gap_mm: 20}}
  - {t: 1.0, fist: left, until: 1.5}
  - {t: 1.8, tap: {hand: right, finger: index}}
  - {t: 2.2, tap: {hand: left, finger: pinky, duration_s: 0.2}}
  - {t: 3.8, thumb_shift: right, until: 4.4}
  - {t: 4.0, pinch: left, until: 4.3}
  - {t: 5.0, lost: both, until: 5.5}
