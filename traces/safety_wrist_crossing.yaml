# safety_wrist_crossing: linear jog straight down with the tool level: the forearm passes horizontal, so joint 5 must pass through 0
version: 1
duration_s: 4.5
seed: 23
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [-150, 200, 0]}
      - {t: 1.9, palm_mm: [-150, 50, 0], ease: smooth}
      - {t: 3.5, palm_mm: [-150, 50, 0]}
      - {t: 3.9, palm_mm: [-150, 200, 0], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [150, 200, 0]}
      - {t: 1.9, palm_mm: [150, 50, 0], ease: smooth}
      - {t: 3.5, palm_mm: [150, 50, 0]}
      - {t: 3.9, palm_mm: [150, 200, 0], ease: smooth}
events:
  - {t: 1.0, clap: {}}
  - {t: 4.3, clap: {}}
