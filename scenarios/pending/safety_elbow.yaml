# Linear jog outward along an almost stretched arm (joint 3 at -85 deg, 5 deg from the
# elbow singularity at -90): the arm cannot go further; joint 3 must never rest in
# its singular band (the motion turns there, so the band acts as a limit after at
# most one crossing) and nothing else may be violated.
version: 1
description: "elbow singularity at the reach boundary, joint 3 never rests in its band"
trace: traces/safety_elbow.yaml
start_pose_deg: [0, 45, -85, 0, 100, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - singularity_crossing: {joint: 3, angle_deg: -90, band_deg: 3, max_in_band_s: 0.5, must_cross: false}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
