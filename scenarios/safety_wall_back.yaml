# full-speed linear jog into the back wall (arm turned back-left, tool down: the wrist sphere stops first); every robot point stops before it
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
description: "full-speed linear jog into the back wall (arm turned back-left, tool down: the wrist sphere stops first); every robot point stops before it"
trace: traces/safety_wall_back.yaml
start_pose_deg: [135, -10, 38, 0, 62, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: back, point: wrist_centre, max_penetration_mm: 0, rest_within_mm: 85}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
