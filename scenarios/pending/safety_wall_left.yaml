# full-speed linear jog into the left wall (tool down: the gripper housing leads); every robot point stops before it
version: 1
description: "full-speed linear jog into the left wall (tool down: the gripper housing leads); every robot point stops before it"
trace: traces/safety_wall_left.yaml
start_pose_deg: [60, 0, 30, 0, 60, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: left, point: tcp, max_penetration_mm: 0, rest_within_mm: 100}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
