version: 1
duration_s: 2
noise: {position_mm: -1}
hands: {}
