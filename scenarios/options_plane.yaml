# plane control: with the left thumb shifted rotations and the weakest translation are dropped (motion in the X-Y plane)
version: 1
description: "plane control: with the left thumb shifted rotations and the weakest translation are dropped (motion in the X-Y plane)"
trace: traces/options_plane.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
options: {plane_control: true}
expect:
  - tcp_twist: {from_s: 1.5, to_s: 2.3, linear_mm_s: [40, 40, 0], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 3.4, to_s: 4.2, linear_mm_s: [40, 40, -40], angular_deg_s: [5.73, 0, 0], tolerance_pct: 2}
render:
  times_s: [2]
