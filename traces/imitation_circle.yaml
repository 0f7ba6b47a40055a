# imitation_circle: specular imitation. Clap; the hands trace the upper half of a 60 mm
# circle in the sensor x-y plane (2 s), pause, close the right fist (clutch) and carry
# the sphere back to the start, open it, pause, and trace the lower half shifted by the
# clutch, so the robot completes one full circle in its Y-Z plane.
version: 1
duration_s: 7.6
seed: 71
noise: {position_mm: 0.1}
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.111, palm_mm: [-75.912, 210.419, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.222, palm_mm: [-78.618, 220.521, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.333, palm_mm: [-83.038, 230, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.444, palm_mm: [-89.037, 238.567, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.556, palm_mm: [-96.433, 245.963, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.667, palm_mm: [-105, 251.962, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.778, palm_mm: [-114.479, 256.382, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.889, palm_mm: [-124.581, 259.088, 0], rpy_deg: [0, 0, 0]}
      - {t: 2, palm_mm: [-135, 260, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.111, palm_mm: [-145.419, 259.088, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.222, palm_mm: [-155.521, 256.382, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.333, palm_mm: [-165, 251.962, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.444, palm_mm: [-173.567, 245.963, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.556, palm_mm: [-180.963, 238.567, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.667, palm_mm: [-186.962, 230, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.778, palm_mm: [-191.382, 220.521, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.889, palm_mm: [-194.088, 210.419, 0], rpy_deg: [0, 0, 0]}
      - {t: 3, palm_mm: [-195, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.5, palm_mm: [-195, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.6, palm_mm: [-195, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.2, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.7, palm_mm: [-75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.811, palm_mm: [-74.088, 189.581, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.922, palm_mm: [-71.382, 179.479, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.033, palm_mm: [-66.962, 170, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.144, palm_mm: [-60.963, 161.433, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.256, palm_mm: [-53.567, 154.037, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.367, palm_mm: [-45, 148.038, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.478, palm_mm: [-35.521, 143.618, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.589, palm_mm: [-25.419, 140.912, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.7, palm_mm: [-15, 140, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.811, palm_mm: [-4.581, 140.912, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.922, palm_mm: [5.521, 143.618, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.033, palm_mm: [15, 148.038, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.144, palm_mm: [23.567, 154.037, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.256, palm_mm: [30.963, 161.433, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.367, palm_mm: [36.962, 170, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.478, palm_mm: [41.382, 179.479, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.589, palm_mm: [44.088, 189.581, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.7, palm_mm: [45, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.1, palm_mm: [45, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [75, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.111, palm_mm: [74.088, 210.419, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.222, palm_mm: [71.382, 220.521, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.333, palm_mm: [66.962, 230, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.444, palm_mm: [60.963, 238.567, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.556, palm_mm: [53.567, 245.963, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.667, palm_mm: [45, 251.962, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.778, palm_mm: [35.521, 256.382, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.889, palm_mm: [25.419, 259.088, 0], rpy_deg: [0, 0, 0]}
      - {t: 2, palm_mm: [15, 260, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.111, palm_mm: [4.581, 259.088, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.222, palm_mm: [-5.521, 256.382, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.333, palm_mm: [-15, 251.962, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.444, palm_mm: [-23.567, 245.963, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.556, palm_mm: [-30.963, 238.567, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.667, palm_mm: [-36.962, 230, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.778, palm_mm: [-41.382, 220.521, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.889, palm_mm: [-44.088, 210.419, 0], rpy_deg: [0, 0, 0]}
      - {t: 3, palm_mm: [-45, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.5, palm_mm: [-45, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.6, palm_mm: [-45, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.2, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.7, palm_mm: [75, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.811, palm_mm: [75.912, 189.581, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.922, palm_mm: [78.618, 179.479, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.033, palm_mm: [83.038, 170, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.144, palm_mm: [89.037, 161.433, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.256, palm_mm: [96.433, 154.037, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.367, palm_mm: [105, 148.038, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.478, palm_mm: [114.479, 143.618, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.589, palm_mm: [124.581, 140.912, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.7, palm_mm: [135, 140, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.811, palm_mm: [145.419, 140.912, 0], rpy_deg: [0, 0, 0]}
      - {t: 5.922, palm_mm: [155.521, 143.618, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.033, palm_mm: [165, 148.038, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.144, palm_mm: [173.567, 154.037, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.256, palm_mm: [180.963, 161.433, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.367, palm_mm: [186.962, 170, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.478, palm_mm: [191.382, 179.479, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.589, palm_mm: [194.088, 189.581, 0], rpy_deg: [0, 0, 0]}
      - {t: 6.7, palm_mm: [195, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 7.1, palm_mm: [195, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 0.5, clap: {}}
  - {t: 3.5, fist: right, until: 4.4}
  - {t: 7.3, clap: {}}
