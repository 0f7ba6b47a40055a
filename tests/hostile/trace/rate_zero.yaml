version: 1
duration_s: 2
rate_hz: 0
hands: {}
