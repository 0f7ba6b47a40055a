# joint jog of joint 2 into its lower limit: only releasing motion there
version: 1
description: "joint jog of joint 2 into its lower limit: only releasing motion there"
trace: traces/safety_jog_neg.yaml
start_pose_deg: [0, -60, 0, 0, 90, 0]
mode: joint
joint: 2
options: {speed: fast, sphere_modulation: true}
expect:
  - joint_limit_stop: {joint: 2, side: lower}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
