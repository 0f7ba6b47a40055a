# tap navigation to every menu and back from each; nothing moves until a motion mode is engaged
# Starts at the main menu; the clap there only raises the notice. The linear jog at the
# end proves the menu really put the stack in linear commandment (40 mm/s up).
version: 1
description: "tap navigation to every menu and back from each; nothing moves until a motion mode is engaged"
trace: traces/menu_navigation.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: menu
expect:
  - menu_sequence: {menus: [main, teaching, main, joint, main, linear, main, options, speed, options, scaling, options, dimensions, options, main, imitation, main, linear, main]}
  - tcp_still: {to_s: 7.25, max_mm: 0.1}
  - engaged: {to_s: 7.2, value: false}
  - tcp_twist: {from_s: 8.15, to_s: 8.95, linear_mm_s: [0, 0, 40], tolerance_pct: 2}
  - engaged: {from_s: 9.65, value: false}
render:
  times_s: [0.6, 3.9]
