version: 1
duration_s: -1
hands: {}
