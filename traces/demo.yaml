# demo: the short tour `make demo` runs. Clap to engage linear commandment, move
# both hands toward you (robot forward), then to the right (robot left), then down
# (robot down) until the table guard wall stops the arm softly; hands back, clap off.
version: 1
duration_s: 10.0
seed: 3
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [-150, 200, 0]}
      - {t: 1.9, palm_mm: [-150, 200, 150], ease: smooth}
      - {t: 3.4, palm_mm: [-150, 200, 150]}
      - {t: 3.8, palm_mm: [0, 200, 0], ease: smooth}
      - {t: 5.0, palm_mm: [0, 200, 0]}
      - {t: 5.4, palm_mm: [-150, 50, 0], ease: smooth}
      - {t: 8.8, palm_mm: [-150, 50, 0]}
      - {t: 9.2, palm_mm: [-150, 200, 0], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [150, 200, 0]}
      - {t: 1.9, palm_mm: [150, 200, 150], ease: smooth}
      - {t: 3.4, palm_mm: [150, 200, 150]}
      - {t: 3.8, palm_mm: [300, 200, 0], ease: smooth}
      - {t: 5.0, palm_mm: [300, 200, 0]}
      - {t: 5.4, palm_mm: [150, 50, 0], ease: smooth}
      - {t: 8.8, palm_mm: [150, 50, 0]}
      - {t: 9.2, palm_mm: [150, 200, 0], ease: smooth}
events:
  - {t: 1.0, clap: {}}
  - {t: 9.6, clap: {}}
