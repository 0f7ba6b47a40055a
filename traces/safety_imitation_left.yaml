# safety_imitation_left: imitation (tracking) toward the left wall: the hands sweep
# 300 mm in 1.2 s (250 mm/s x 1.3 big scaling, over the 250 mm/s cap) and again
# after a clutch (right fist) brings them back.
version: 1
duration_s: 6.5
seed: 24
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-300, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [-300, 200, 0]}
      - {t: 2.7, palm_mm: [0, 200, 0]}
      - {t: 3.2, palm_mm: [0, 200, 0]}
      - {t: 3.8, palm_mm: [-300, 200, 0], ease: smooth}
      - {t: 4.2, palm_mm: [-300, 200, 0]}
      - {t: 5.4, palm_mm: [0, 200, 0]}
  right:
    start: {palm_mm: [0, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [0, 200, 0]}
      - {t: 2.7, palm_mm: [300, 200, 0]}
      - {t: 3.2, palm_mm: [300, 200, 0]}
      - {t: 3.8, palm_mm: [0, 200, 0], ease: smooth}
      - {t: 4.2, palm_mm: [0, 200, 0]}
      - {t: 5.4, palm_mm: [300, 200, 0]}
events:
  - {t: 1.0, clap: {}}
  - {t: 3.1, fist: right, until: 4.1}
  - {t: 6.2, clap: {}}
