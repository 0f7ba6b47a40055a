duration_s: 2
hands: {}
