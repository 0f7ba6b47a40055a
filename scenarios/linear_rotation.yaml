# linear commandment about each robot axis both ways: 0.1 rad/s x medium 1 x modulation 1 within 2%
# Both hands turn 40 deg (beyond the 0.5 rad dead band) for 1 s: roll (about sensor z)
# -> robot rotX, pitch (about sensor x) -> rotY, yaw (about sensor y) -> minus rotZ. The
# TCP turns about itself: its linear velocity stays ~0.
version: 1
description: "linear commandment about each robot axis both ways: 0.1 rad/s x medium 1 x modulation 1 within 2%"
trace: traces/linear_rotation.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
expect:
  - tcp_twist: {from_s: 1.5, to_s: 2.3, linear_mm_s: [0, 0, 0], angular_deg_s: [5.73, 0, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 3.1, to_s: 3.9, linear_mm_s: [0, 0, 0], angular_deg_s: [-5.73, 0, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 4.7, to_s: 5.5, linear_mm_s: [0, 0, 0], angular_deg_s: [0, 5.73, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 6.3, to_s: 7.1, linear_mm_s: [0, 0, 0], angular_deg_s: [0, -5.73, 0], tolerance_pct: 2}
  - tcp_twist: {from_s: 7.9, to_s: 8.7, linear_mm_s: [0, 0, 0], angular_deg_s: [0, 0, -5.73], tolerance_pct: 2}
  - tcp_twist: {from_s: 9.5, to_s: 10.3, linear_mm_s: [0, 0, 0], angular_deg_s: [0, 0, 5.73], tolerance_pct: 2}
  - joint_range: {}
  - no_contact: {}
render:
  times_s: [1.9]
