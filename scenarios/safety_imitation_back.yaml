# Imitation mode sweeping the hands toward the back wall faster than the cap: every
# robot point stops before the wall, ground truth.
# Rest distance, from the geometry: the zone stage keeps the tool's orientation (a
# sphere rigid with the tool gives up its approach by a TCP translation along the
# wall normal), so the tool stays parallel to the wall as at the start, and the
# leading robot point is the gripper housing (models/cell_safety.yaml: radius 80 mm,
# on the tool axis 105 mm past the wrist centre, hence exactly as far from the wall
# as the wrist centre; the wrist sphere, radius 60 mm, trails it by 20 mm). The zone
# ramp stops the housing 2 mm (wall_stop_m) from the wall, so the wrist centre
# rests 2 + 80 = 82 mm from it; 3 mm more cover the ramp's tail (approach speed
# 5 s^-1 x room across the 50 mm margin: the last millimetres close exponentially).
version: 1
description: "imitation toward the back wall at over the speed cap; every robot point stops before it"
trace: traces/safety_imitation_back.yaml
start_pose_deg: [135, -10, 38, 0, 62, 0]
mode: imitation
options: {scaling: big, sphere_modulation: false}
expect:
  - wall_stop: {wall: back, point: wrist_centre, max_penetration_mm: 0, rest_within_mm: 85}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
