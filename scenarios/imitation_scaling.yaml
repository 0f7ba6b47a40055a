# specular imitation scaling set by taps: Precise 0.5, Normal 1.0, Big 1.3 times the hands' 50 mm/s within 2%
version: 1
description: "specular imitation scaling set by taps: Precise 0.5, Normal 1.0, Big 1.3 times the hands' 50 mm/s within 2%"
trace: traces/imitation_scaling.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: menu
expect:
  - tcp_twist: {from_s: 3.8, to_s: 4.4, linear_mm_s: [0, 25, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 9.05, to_s: 9.65, linear_mm_s: [0, 50, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 14.3, to_s: 14.9, linear_mm_s: [0, 65, 0], tolerance_pct: 2}
  - menu_sequence: {menus: [main, options, scaling, options, main, imitation, main, options, scaling, options, main, imitation, main, options, scaling, options, main, imitation, main]}
render:
  times_s: [13.75]
