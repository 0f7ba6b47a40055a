# joint jog of joint 4 into its upper limit (200 deg): only releasing motion there.
# Joint 5 at 60 deg keeps the wrist off its singular band; turning joint 4 spins the
# bent wrist about the forearm's own axis, so its clearance to the arm is unchanged.
version: 1
description: "joint jog of joint 4 into its upper limit: only releasing motion there"
trace: traces/safety_jog_pos.yaml
start_pose_deg: [0, 0, 0, 170, 60, 0]
mode: joint
joint: 4
options: {speed: fast, sphere_modulation: true}
expect:
  - joint_limit_stop: {joint: 4, side: upper}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
