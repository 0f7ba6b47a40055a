# Imitation mode sweeping the hands toward the ceiling wall faster than the cap: every
# robot point stops before the wall, ground truth.
# PENDING (defect, see README.md): start pose moved down to [0, -20, -5, 0, 25, 0]
# (the old one left 35 mm to move). The wrist sphere stops at the ceiling, then
# while the hands keep pushing up the zone projection and the DLS damping turn the
# tool down and drive the TCP 116 mm AWAY from the ceiling (0.115 -> 0.231 m); the
# wall_stop expectation fails on that, correctly.
version: 1
description: "imitation toward the ceiling wall at over the speed cap; every robot point stops before it"
trace: traces/safety_imitation_ceiling.yaml
start_pose_deg: [0, -20, -5, 0, 25, 0]
mode: imitation
options: {scaling: big, sphere_modulation: false}
expect:
  - wall_stop: {wall: ceiling, point: tcp, max_penetration_mm: 0, rest_within_mm: 100}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
