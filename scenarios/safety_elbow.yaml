# Linear jog outward along an almost stretched arm (joint 3 at -85 deg, 5 deg from the
# elbow singularity at -90): the arm cannot go further; joint 3 must never rest in
# its singular band (the motion turns there, so the band acts as a limit after at
# most one crossing) and nothing else may be violated.
# Bound on the time in the band, from the joint limits: inside the +-3 deg band
# joint 3 is driven at no less than the crossing speed 0.4 rad/s
# (models/cell_safety.yaml), so the 6 deg (0.105 rad) band takes at most 0.26 s,
# plus at most 0.05 s to reach 0.4 rad/s from rest at the 8 rad/s^2 acceleration
# bound: 0.31 s; max_in_band_s 0.5 leaves room for the common speed scale. After the
# crossing the motion turns (the arm cannot reach farther), and the band then acts
# as a limit whose stop lies 0.5 deg outside it, so the joint never rests on the
# band's edge (measured before that fix: 0.71 s, resting at -3.000 deg).
# TCP speed: the cap is approached by halving the headroom each cycle, so the drive
# lag no longer overshoots it (before: 258 mm/s); 255 is the monitors' 2 % bound.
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
