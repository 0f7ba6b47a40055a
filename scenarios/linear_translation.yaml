# linear commandment along each robot axis both ways: speed = 40 mm/s x medium 1 x modulation 1 within 2%
# Hands 150 mm apart (modulation 1); each segment pushes the sphere 150 mm past the
# origin (beyond the 100 mm dead band) along one sensor axis for 1 s: sensor +z -> robot
# +X, sensor +x -> robot +Y, sensor +y -> robot +Z. The mean TCP site velocity from
# MuJoCo over each hold must be the commanded 40 mm/s along that axis only.
version: 1
description: "linear commandment along each robot axis both ways: speed = 40 mm/s x medium 1 x modulation 1 within 2%"
trace: traces/linear_translation.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
expect:
  - tcp_twist: {from_s: 1.5, to_s: 2.3, linear_mm_s: [40, 0, 0], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 3.1, to_s: 3.9, linear_mm_s: [-40, 0, 0], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 4.7, to_s: 5.5, linear_mm_s: [0, 40, 0], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 6.3, to_s: 7.1, linear_mm_s: [0, -40, 0], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 7.9, to_s: 8.7, linear_mm_s: [0, 0, 40], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 9.5, to_s: 10.3, linear_mm_s: [0, 0, -40], angular_deg_s: [0, 0, 0], tolerance_pct: 2}
  - joint_range: {}
  - no_contact: {}
render:
  times_s: [1.9]
