# safety_elbow: linear jog outward along the stretched arm (robot +X +Z)
version: 1
duration_s: 5.0
seed: 23
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [-150, 200, 0]}
      - {t: 1.9, palm_mm: [-150, 350, 150], ease: smooth}
      - {t: 4.0, palm_mm: [-150, 350, 150]}
      - {t: 4.4, palm_mm: [-150, 200, 0], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [150, 200, 0]}
      - {t: 1.9, palm_mm: [150, 350, 150], ease: smooth}
      - {t: 4.0, palm_mm: [150, 350, 150]}
      - {t: 4.4, palm_mm: [150, 200, 0], ease: smooth}
events:
  - {t: 1.0, clap: {}}
  - {t: 4.8, clap: {}}
