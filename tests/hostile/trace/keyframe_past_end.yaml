version: 1
duration_s: 2
hands:
  left:
    start: {palm_mm: [0, 200, 0]}
    keyframes:
      - {t: 5.0, palm_mm: [0, 200, 0]}
