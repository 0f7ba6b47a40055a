version: 1
duration_s: 2
hands:
  left:
    start: {palm_mm: [1e300, 200, 0]}
