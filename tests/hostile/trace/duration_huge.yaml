version: 1
duration_s: 1e6
hands: {}
