# Jog joint 4 (forearm roll) positive at full joint speed from 150 deg into its
# +200 deg limit and keep commanding: the joint must stay inside its range and
# come to rest inside the 0.1 rad safety margin; nothing touches anything.
version: 1
description: joint jog of joint 4 into its upper limit
trace: traces/joint_limit.yaml
start_pose_deg: [0, 0, 0, 150, 90, 0]
mode: joint
joint: 4
options: {speed: fast, sphere_modulation: true}
expect:
  - joint_limit_stop: {joint: 4, side: upper}
  - joint_range: {}
  - no_contact: {}
  - moved: {min_mm: 100}
render:
  times_s: [1.0, 3.0, 5.0]
