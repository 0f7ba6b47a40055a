# Joint jog of joint 5 upward with joint 6 turned 90 deg: the gripper housing folds onto
# the forearm (link_4), a real self-collision of this tool before joint 5's limit.
# The capsule model slows and stops it with clearance; unfolding stays free.
version: 1
description: "folding the gripper into the arm stops before contact"
trace: traces/safety_jog_pos.yaml
start_pose_deg: [0, 0, -40, 0, 60, 90]
mode: joint
joint: 5
options: {speed: fast, sphere_modulation: true}
expect:
  - no_self_contact: {}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - standstill: {from_s: 4.8}
  - moved: {min_mm: 60}
