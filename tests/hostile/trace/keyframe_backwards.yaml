version: 1
duration_s: 2
hands:
  left:
    start: {palm_mm: [0, 200, 0]}
    keyframes:
      - {t: 1.0, palm_mm: [0, 200, 0]}
      - {t: 0.5, palm_mm: [0, 210, 0]}
