# The short tour `make demo` runs: clap, jog forward, left, then down into the table
# guard wall, which stops the arm softly; clap off. Frames along the way.
version: 1
description: "make demo: clap, jog forward, left and down into the table guard"
trace: traces/demo.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
options: {speed: medium, sphere_modulation: true}
expect:
  - wall_stop: {wall: table, max_penetration_mm: 0, rest_within_mm: 50}
  - no_contact: {}
  - joint_range: {}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 200}
render:
  times_s: [0.5, 2.5, 4.5, 6.5, 8.5, 10.0]
