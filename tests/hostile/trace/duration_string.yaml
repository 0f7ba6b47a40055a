version: 1
duration_s: three
hands: {}
