# dimension neglect: with TransZ and RotX off, a push toward +X and down with a roll moves along +X only; modulation 1.5 (hands 225 mm apart)
version: 1
description: "dimension neglect: with TransZ and RotX off, a push toward +X and down with a roll moves along +X only; modulation 1.5 (hands 225 mm apart)"
trace: traces/options_neglect.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
options: {neglect: [trans_z, rot_x]}
expect:
  - tcp_twist: {from_s: 1.5, to_s: 2.3, linear_mm_s: [60, 0, 0], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 3.4, to_s: 4.2, linear_mm_s: [0, 60, 0], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
render:
  times_s: [2]
