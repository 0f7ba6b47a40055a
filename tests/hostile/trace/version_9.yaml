version: 9
duration_s: 2
hands: {}
