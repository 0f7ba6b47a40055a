version: 1
description: "hostile"
trace: traces/demo.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
duration_s: 3
expect:
  - joint_range: {}
render:
  times_s: [1.0, 1.0]
