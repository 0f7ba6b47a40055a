# options_neglect: hands 225 mm apart (modulation 1.5): push +X, down and roll 40 deg; then +Y.
version: 1
duration_s: 5.1
seed: 91
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-112.5, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [-112.5, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.3, palm_mm: [-112.5, 50, 150], rpy_deg: [0, 0, 40]}
      - {t: 2.3, palm_mm: [-112.5, 50, 150], rpy_deg: [0, 0, 40]}
      - {t: 2.6, palm_mm: [-112.5, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.9, palm_mm: [-112.5, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.2, palm_mm: [37.5, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.2, palm_mm: [37.5, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.5, palm_mm: [-112.5, 200, 0], rpy_deg: [0, 0, 0]}
  right:
    start: {palm_mm: [112.5, 200, 0]}
    keyframes:
      - {t: 1, palm_mm: [112.5, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 1.3, palm_mm: [112.5, 50, 150], rpy_deg: [0, 0, 40]}
      - {t: 2.3, palm_mm: [112.5, 50, 150], rpy_deg: [0, 0, 40]}
      - {t: 2.6, palm_mm: [112.5, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 2.9, palm_mm: [112.5, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 3.2, palm_mm: [262.5, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.2, palm_mm: [262.5, 200, 0], rpy_deg: [0, 0, 0]}
      - {t: 4.5, palm_mm: [112.5, 200, 0], rpy_deg: [0, 0, 0]}
events:
  - {t: 0.5, clap: {}}
  - {t: 4.8, clap: {}}
