version: 1
description: "hostile"
trace: traces/demo.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
duration_s: 3
expect: []
render:
  times_s: [0.5, 1.0]
