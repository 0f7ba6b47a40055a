# Linear jog straight down at constant tool orientation (tool level, pointing forward):
# as the forearm passes horizontal, joint 5 must go through 0 (the wrist singularity).
# The crosser drives it through the +-3 deg band; it never rests there.
version: 1
description: "wrist singularity crossing during a linear motion (joint 5 passes through 0)"
trace: traces/safety_wrist_crossing.yaml
start_pose_deg: [0, 0, -20, 0, 20, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - singularity_crossing: {joint: 5, angle_deg: 0, band_deg: 3, max_in_band_s: 0.5, must_cross: true}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 200}
