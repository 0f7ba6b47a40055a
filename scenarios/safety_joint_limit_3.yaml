# joint jog of joint 3 into its upper limit: only releasing motion there
version: 1
description: "joint jog of joint 3 into its upper limit: only releasing motion there"
trace: traces/safety_jog_pos.yaml
start_pose_deg: [0, -40, 20, 0, 60, 0]
mode: joint
joint: 3
options: {speed: fast, sphere_modulation: true}
expect:
  - joint_limit_stop: {joint: 3, side: upper}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
