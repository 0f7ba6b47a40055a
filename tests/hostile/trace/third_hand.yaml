version: 1
duration_s: 2
hands:
  middle:
    start: {palm_mm: [0, 200, 0]}
