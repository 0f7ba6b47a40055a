# full-speed linear jog into the ceiling wall (tool forward: the wrist sphere stops first); every robot point stops before it
# Rest distance, from the geometry: the zone stage keeps the tool's orientation (a
# sphere rigid with the tool gives up its approach by a TCP translation along the
# wall normal), so the tool stays parallel to the wall as at the start, and the
# leading robot point is the gripper housing (models/cell_safety.yaml: radius 80 mm,
# on the tool axis 105 mm past the wrist centre, hence exactly as far from the wall
# as the wrist centre; the wrist sphere, radius 60 mm, trails it by 20 mm). The zone
# ramp stops the housing 2 mm (wall_stop_m) from the wall, so the wrist centre
# rests 2 + 80 = 82 mm from it; 3 mm more cover the ramp's tail (approach speed
# 5 s^-1 x room across the 50 mm margin: the last millimetres close exponentially).
# Start pose: upper arm 20 deg back, forearm 25 deg up, tool level. The old start
# ([0, 0, -40, 0, 40, 0]) had the wrist sphere 84 mm below the ceiling and left the
# TCP 35 mm to move; here the wrist sphere starts 189 mm below it (FK of the start
# pose: wrist centre 249 mm, so the housing, level with it, 169 mm), and the
# stretched-arm reach (0.74 m from axis 2) still allows the wrist centre to reach
# its stop (0.70 m away there), so the wrist centre must rise at least
# 169 - 2 - 3 = 164 mm: moved >= 160 mm.
version: 1
description: "full-speed linear jog into the ceiling wall (tool forward: the wrist sphere stops first); every robot point stops before it"
trace: traces/safety_wall_ceiling.yaml
start_pose_deg: [0, -20, -5, 0, 25, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: ceiling, point: wrist_centre, max_penetration_mm: 0, rest_within_mm: 85}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {point: wrist_centre, min_mm: 160}
