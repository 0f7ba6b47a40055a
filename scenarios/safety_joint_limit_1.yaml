# joint jog of joint 1 into its upper limit: only releasing motion there
version: 1
description: "joint jog of joint 1 into its upper limit: only releasing motion there"
trace: traces/safety_jog_pos.yaml
start_pose_deg: [150, -30, 0, 0, 90, 0]
mode: joint
joint: 1
options: {speed: fast, sphere_modulation: true}
expect:
  - joint_limit_stop: {joint: 1, side: upper}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
