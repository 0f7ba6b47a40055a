# Imitation mode sweeping the hands toward the front wall faster than the cap: every
# robot point stops before the wall, ground truth.
version: 1
description: "imitation toward the front wall at over the speed cap; every robot point stops before it"
trace: traces/safety_imitation_front.yaml
start_pose_deg: [0, 0, 30, 0, -30, 0]
mode: imitation
options: {scaling: big, sphere_modulation: false}
expect:
  - wall_stop: {wall: front, point: tcp, max_penetration_mm: 0, rest_within_mm: 60}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
