version: 1
duration_s: .nan
hands: {}
