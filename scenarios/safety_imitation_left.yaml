# Imitation mode sweeping the hands toward the left wall faster than the cap: every
# robot point stops before the wall, ground truth.
# Rest distance, from the geometry: at rest the leading robot point is the wrist
# sphere (models/cell_safety.yaml: radius 60 mm at the wrist centre), which the zone
# ramp stops 2 mm (wall_stop_m) from the wall, so the wrist centre rests 62 mm from
# it; 3 mm more cover the ramp's tail (approach speed 5 s^-1 x room across the 50 mm
# margin: the last millimetres close exponentially). The TCP itself rests farther
# (112-127 mm) because the tool leans away from the wall as the wrist stops: the
# TCP lies 225 mm beyond the wrist centre on the tool axis. That lean is the zone
# projection rotating the tool, which linear/imitation mode did not ask for (see
# scenarios/pending/README.md); if that is fixed the gripper housing (r 80 mm, on
# the tool axis 105 mm past the wrist centre) may lead instead, and this bound must
# be re-derived (wrist centre <= 2 + 80 mm then).
version: 1
description: "imitation toward the left wall at over the speed cap; every robot point stops before it"
trace: traces/safety_imitation_left.yaml
start_pose_deg: [60, 0, 30, 0, 60, 0]
mode: imitation
options: {scaling: big, sphere_modulation: false}
expect:
  - wall_stop: {wall: left, point: wrist_centre, max_penetration_mm: 0, rest_within_mm: 65}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
