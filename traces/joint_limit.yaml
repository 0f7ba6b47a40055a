# joint_limit: clap to engage joint-by-joint jogging, tilt both hands up 40 deg
# (beyond the 0.5 rad threshold) and keep them there, so the selected joint keeps
# being commanded in the positive direction well past the moment it reaches its
# limit; level the hands, clap off.
version: 1
duration_s: 6.5
seed: 12
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 1.5, rpy_deg: [0, 0, 0]}
      - {t: 1.9, rpy_deg: [40, 0, 0], ease: smooth}
      - {t: 5.0, rpy_deg: [40, 0, 0]}
      - {t: 5.4, rpy_deg: [0, 0, 0], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 1.5, rpy_deg: [0, 0, 0]}
      - {t: 1.9, rpy_deg: [40, 0, 0], ease: smooth}
      - {t: 5.0, rpy_deg: [40, 0, 0]}
      - {t: 5.4, rpy_deg: [0, 0, 0], ease: smooth}
events:
  - {t: 1.0, clap: {}}
  - {t: 6.0, clap: {}}
