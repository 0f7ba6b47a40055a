version: 1
duration_s: 2
durration: 3
hands: {}
