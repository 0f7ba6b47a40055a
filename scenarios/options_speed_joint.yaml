# speed options set by taps, joint jog: Slow 0.5 and Fast 1.5 times 0.2 rad/s within 2% on joint 1
version: 1
description: "speed options set by taps, joint jog: Slow 0.5 and Fast 1.5 times 0.2 rad/s within 2% on joint 1"
trace: traces/options_speed_joint.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: menu
expect:
  - joint_jog: {joint: 1, from_s: 3.8, to_s: 4.5, direction: positive, min_deg: 1, expect_deg_s: 5.7296, tolerance_pct: 2}
  - joint_jog: {joint: 1, from_s: 9.05, to_s: 9.75, direction: positive, min_deg: 1, expect_deg_s: 17.1887, tolerance_pct: 2}
  - menu_sequence: {menus: [main, options, speed, options, main, joint, main, options, speed, options, main, joint, main]}
render:
  times_s: [9]
