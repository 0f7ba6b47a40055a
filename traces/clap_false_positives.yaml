# clap_false_positives: no clap in here. Hands 300 mm apart sweep 200 mm sideways in
# 0.15 s and back (fast, far apart); dart to 100 mm apart and back; then close slowly to
# 20 mm apart over 1.5 s (slow approach) and part; finally push down 150 mm.
version: 1
duration_s: 6.5
seed: 101
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 0.5, palm_mm: [-150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 0.65, palm_mm: [50, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 0.8, palm_mm: [-150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.4, palm_mm: [-150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.52, palm_mm: [-50, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.7, palm_mm: [-50, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.82, palm_mm: [-150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.5, palm_mm: [-150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4, palm_mm: [-10, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.3, palm_mm: [-10, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5, palm_mm: [-150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.2, palm_mm: [-150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.5, palm_mm: [-150, 50, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 0.5, palm_mm: [150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 0.65, palm_mm: [350, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 0.8, palm_mm: [150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.4, palm_mm: [150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.52, palm_mm: [50, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.7, palm_mm: [50, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.82, palm_mm: [150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.5, palm_mm: [150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4, palm_mm: [10, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.3, palm_mm: [10, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5, palm_mm: [150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.2, palm_mm: [150, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.5, palm_mm: [150, 50, 0], rpy_deg: [0, 0, 0]}
