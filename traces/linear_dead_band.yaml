# linear_dead_band: engaged, the hands wander up to 80-95 mm and 20 deg from the origin,
# always inside the dead band (100 mm, 0.5 rad).
version: 1
duration_s: 5
seed: 5
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.5, palm_mm: [-15, 200, 0], rpy_deg: [0, 0, 0], ease: smooth}
      - {t: 2, palm_mm: [-135, 240, 0], rpy_deg: [0, 0, 0], ease: smooth}
      - {t: 2.5, palm_mm: [-75, 140, 80], rpy_deg: [20, 0, 0], ease: smooth}
      - {t: 3, palm_mm: [-25, 250, -80], rpy_deg: [0, -20, 20], ease: smooth}
      - {t: 3.5, palm_mm: [-155, 160, 40], rpy_deg: [-20, 20, -20], ease: smooth}
      - {t: 4, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0], ease: smooth}
  right:
    start: {palm_mm: [75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.5, palm_mm: [135, 200, 0], rpy_deg: [0, 0, 0], ease: smooth}
      - {t: 2, palm_mm: [15, 240, 0], rpy_deg: [0, 0, 0], ease: smooth}
      - {t: 2.5, palm_mm: [75, 140, 80], rpy_deg: [20, 0, 0], ease: smooth}
      - {t: 3, palm_mm: [125, 250, -80], rpy_deg: [0, -20, 20], ease: smooth}
      - {t: 3.5, palm_mm: [-5, 160, 40], rpy_deg: [-20, 20, -20], ease: smooth}
      - {t: 4, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0], ease: smooth}
events:
  - {t: 0.5, clap: {}}
  - {t: 4.5, clap: {}}
