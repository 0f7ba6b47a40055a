# full-speed linear jog down onto the cube on the table: the fingertips stop above its keep-out box
version: 1
description: "full-speed linear jog down onto the cube on the table: the fingertips stop above its keep-out box"
trace: traces/safety_wall_table.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: table, max_penetration_mm: 0, rest_within_mm: 80}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {with: [box, table]}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 150}
