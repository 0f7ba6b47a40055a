version: 1
duration_s: 2
hands:
  left:
    start: {palm_mm: [0, 200, 0]}
    keyframes:
      - {t: 0.5, palm_mm: [.nan, 200, 0]}
