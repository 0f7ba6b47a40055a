# wall_stop: clap to engage, hold both hands 150 mm below the origin (robot -Z) at a
# wide sphere (300 mm: modulation 2), so linear commandment jogs the TCP straight
# down at full speed toward the table guard wall; hands back to the origin, clap off.
version: 1
duration_s: 7.5
seed: 11
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [-150, 200, 0]}
      - {t: 1.9, palm_mm: [-150, 50, 0], ease: smooth}
      - {t: 5.5, palm_mm: [-150, 50, 0]}
      - {t: 5.9, palm_mm: [-150, 200, 0], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [150, 200, 0]}
      - {t: 1.9, palm_mm: [150, 50, 0], ease: smooth}
      - {t: 5.5, palm_mm: [150, 50, 0]}
      - {t: 5.9, palm_mm: [150, 200, 0], ease: smooth}
events:
  - {t: 1.0, clap: {}}
  - {t: 6.6, clap: {}}
