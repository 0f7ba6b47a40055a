# joint-by-joint jog of joints 4, 5, 6 both ways: tilt up = positive joint motion (ground truth qpos), 0.2 rad/s within 2%
# The tap selects the joint; tilting both hands beyond 0.5 rad jogs it at 0.2 rad/s
# (11.459 deg/s) x medium 1 x modulation 1; the sign must match (the thesis' robot had
# a sign mismatch). Each window is 0.6 s of full speed (6.9 deg), so min_deg 5 fails a
# jog that stalls. Other joints stay put: their stiff axis loops hold them against the
# jogged joint's coupling torques to ~1e-4 deg; others_max_deg 0.1 (under 1 mm at the TCP)
# fails any second joint that really moves.
version: 1
description: "joint-by-joint jog of joints 4, 5, 6 both ways: tilt up = positive joint motion (ground truth qpos), 0.2 rad/s within 2%"
trace: traces/joint_jog_456.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: joint
expect:
  - joint_jog: {joint: 4, from_s: 1.7, to_s: 2.3, direction: positive, min_deg: 5, expect_deg_s: 11.459, tolerance_pct: 2, others_max_deg: 0.1}
  - joint_jog: {joint: 4, from_s: 3, to_s: 3.6, direction: negative, min_deg: 5, expect_deg_s: -11.459, tolerance_pct: 2, others_max_deg: 0.1}
  - joint_jog: {joint: 5, from_s: 4.7, to_s: 5.3, direction: positive, min_deg: 5, expect_deg_s: 11.459, tolerance_pct: 2, others_max_deg: 0.1}
  - joint_jog: {joint: 5, from_s: 6, to_s: 6.6, direction: negative, min_deg: 5, expect_deg_s: -11.459, tolerance_pct: 2, others_max_deg: 0.1}
  - joint_jog: {joint: 6, from_s: 7.7, to_s: 8.3, direction: positive, min_deg: 5, expect_deg_s: 11.459, tolerance_pct: 2, others_max_deg: 0.1}
  - joint_jog: {joint: 6, from_s: 9, to_s: 9.6, direction: negative, min_deg: 5, expect_deg_s: -11.459, tolerance_pct: 2, others_max_deg: 0.1}
  - joint_range: {}
render:
  times_s: [2]
