# safety_wall_table: linear jog toward the table wall
# generated for the safety scenarios (issue 5): clap to engage, both hands shifted
# (0, -150, 0) mm (sensor frame) from the origin at a 300 mm sphere (modulation 2), held,
# back to the origin, clap off.
version: 1
duration_s: 6.0
seed: 21
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [-150, 200, 0]}
      - {t: 1.9, palm_mm: [-150, 50, 0], ease: smooth}
      - {t: 5.0, palm_mm: [-150, 50, 0]}
      - {t: 5.4, palm_mm: [-150, 200, 0], ease: smooth}
  right:
    start: {palm_mm: [150, 200, 0]}
    keyframes:
      - {t: 1.5, palm_mm: [150, 200, 0]}
      - {t: 1.9, palm_mm: [150, 50, 0], ease: smooth}
      - {t: 5.0, palm_mm: [150, 50, 0]}
      - {t: 5.4, palm_mm: [150, 200, 0], ease: smooth}
events:
  - {t: 1.0, clap: {}}
  - {t: 5.8, clap: {}}
