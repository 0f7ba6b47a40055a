# speed options set by taps, linear: Slow 0.5 and Fast 3 times 40 mm/s within 2% (Medium: linear_translation)
version: 1
description: "speed options set by taps, linear: Slow 0.5 and Fast 3 times 40 mm/s within 2% (Medium: linear_translation)"
trace: traces/options_speed_linear.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: menu
expect:
  - tcp_twist: {from_s: 3.8, to_s: 4.5, linear_mm_s: [0, 0, 20], tolerance_pct: 2}
  - tcp_twist: {from_s: 9.05, to_s: 9.75, linear_mm_s: [0, 0, 120], tolerance_pct: 2}
  - menu_sequence: {menus: [main, options, speed, options, main, linear, main, options, speed, options, main, linear, main]}
render:
  times_s: [9]
