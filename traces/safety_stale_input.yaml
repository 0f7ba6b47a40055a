# safety_stale_input: linear jog forward; from 2.5 s to 3.5 s every frame is absurd (rejected), so no valid frame arrives
version: 1
duration_s: 6.0
seed: 23
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [-150, 200, 0]}
      - {t: 1.9, palm_mm: [-150, 200, 150], ease: smooth}
      - {t: 5.0, palm_mm: [-150, 200, 150]}
      - {t: 5.4, palm_mm: [-150, 200, 0], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [150, 200, 0]}
      - {t: 1.9, palm_mm: [150, 200, 150], ease: smooth}
      - {t: 5.0, palm_mm: [150, 200, 150]}
      - {t: 5.4, palm_mm: [150, 200, 0], ease: smooth}
events:
  - {t: 1.0, clap: {}}
  - {t: 5.8, clap: {}}
  - {t: 2.5, absurd: both, until: 3.5}
