# Linear jog forward through a storm of NaN frames (both palms NaN from 2.5 s to 3.5 s):
# every NaN frame is rejected with halt_invalid_input, after 100 ms the input is stale,
# the arm holds at standstill, nothing non-finite reaches the robot.
version: 1
description: "a NaN storm holds the arm at standstill"
trace: traces/safety_nan_storm.yaml
start_pose_deg: [0, 0, 30, 0, 60, 0]
mode: linear
options: {speed: medium, sphere_modulation: true}
expect:
  - standstill: {from_s: 3.0, until_s: 3.5}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - moved: {min_mm: 100}
