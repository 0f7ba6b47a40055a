# single-dimension lock: with the right thumb shifted only the strongest commanded axis moves (X for 150/120 mm, Z for 120/150 mm)
version: 1
description: "single-dimension lock: with the right thumb shifted only the strongest commanded axis moves (X for 150/120 mm, Z for 120/150 mm)"
trace: traces/options_single_lock.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
options: {single_dimension_lock: true}
expect:
  - tcp_twist: {from_s: 1.5, to_s: 2.3, linear_mm_s: [40, 0, 0], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 3.4, to_s: 4.2, linear_mm_s: [40, 0, -40], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 5.3, to_s: 6.1, linear_mm_s: [0, 0, -40], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
render:
  times_s: [2]
