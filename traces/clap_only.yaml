# Two claps, nothing else: both hands held still 300 mm apart at 200 mm height,
# clapping at t = 1.0 s and t = 2.5 s (default approach 0.12 s, gap 30 mm). The palms
# peak at about 1.7 m/s each. A clap recogniser must report exactly two claps.
version: 1
duration_s: 3.5
seed: 1
hands:
  left:
    start: {palm_mm: [-150, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [150, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 1.0, clap: {}}
  - {t: 2.5, clap: {}}
