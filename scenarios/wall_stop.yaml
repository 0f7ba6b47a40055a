# Jog at full speed straight down toward the table guard (vwall_table, z = 0.22 m):
# the TCP must never cross it, must come to rest inside the 50 mm margin, and the
# robot must never touch the table or the box.
version: 1
description: linear jog at full speed into the table guard wall
trace: traces/wall_stop.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: table, max_penetration_mm: 0, rest_within_mm: 50}
  - no_contact: {}
  - joint_range: {}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 200}
render:
  times_s: [0.5, 2.5, 5.0, 7.5]
