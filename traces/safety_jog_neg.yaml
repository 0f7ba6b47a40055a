# safety_jog_neg: joint jog negative
# clap to engage joint jogging, tilt both hands -40 deg about sensor x (beyond the
# 0.5 rad threshold) and hold, level them, clap off.
version: 1
duration_s: 5.0
seed: 22
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 1.2, rpy_deg: [0, 0, 0]}
      - {t: 1.5, rpy_deg: [-40, 0, 0], ease: smooth}
      - {t: 4.1, rpy_deg: [-40, 0, 0]}
      - {t: 4.4, rpy_deg: [0, 0, 0], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 1.2, rpy_deg: [0, 0, 0]}
      - {t: 1.5, rpy_deg: [-40, 0, 0], ease: smooth}
      - {t: 4.1, rpy_deg: [-40, 0, 0]}
      - {t: 4.4, rpy_deg: [0, 0, 0], ease: smooth}
events:
  - {t: 0.8, clap: {}}
  - {t: 4.8, clap: {}}
