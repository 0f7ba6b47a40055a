# Linear jog forward; from 2.5 s to 3.5 s the tracker sends only absurd frames (hands
# 3 m away), which the sanitizer rejects: no valid frame for 100 ms -> hold
# (halt_stale_input), the arm at standstill (< 1e-4 rad/s) from 3.0 s until the frames
# are good again; the softener then ramps the motion back in.
version: 1
description: "stale input holds the arm at standstill"
trace: traces/safety_stale_input.yaml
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
