# full-speed linear jog into the ceiling wall (tool forward: the wrist stops first); every robot point stops before it
# Start pose [0, -30, 0, 0, 30, 0] (FK): upper arm 30 deg back, forearm 30 deg up,
# tool level along +x; the wrist centre at (0.219, 0, 0.854) m, 246 mm below the
# ceiling (z = 1.10 m), the TCP level with it. (The old start, [0, 0, -40, 0, 40, 0],
# left the TCP 35 mm to move; [0, -20, -5, 0, 25, 0] put the stop right at the arm's
# reach, where the elbow's singular band begins, so the crossing stage, not the
# wall, decided where the wrist rested.)
# Rest distance, from the geometry (models/cell_safety.yaml, geometry:): the zone
# stage keeps the tool's orientation (a shape rigid with the tool gives up its
# approach by a TCP translation along the wall normal), so the tool stays level and
# joint 6 at 0. The highest shape is then link_5's star (2 boxes about the wrist
# centre, radius 40 mm, one of them upright): it tops out 40 mm above the wrist
# centre, 5 mm above the gripper housing's box (+-35 mm across the tool), and stops
# 2 mm (wall_stop_m) below the ceiling, so the wrist centre rests 2 + 40 = 42 mm below
# it; 3 mm more cover the ramp's tail (approach speed 5 s^-1 x room across the 50 mm
# margin): rest within 45 mm. The reach allows it: rising straight up 0.149 m in
# front of axis 2 (x 0.07, z 0.352 m), the wrist centre is 0.722 m from axis 2 at its
# stop (z 1.058 m), short of the stretched arm's 0.74 m (the elbow's singular band
# lies beyond 0.7397 m), which would let it rise to 0.352 + sqrt(0.74^2 - 0.149^2) =
# 1.077 m. So the wrist centre must rise at least 246 - 45 = 201 mm: moved >= 201 mm.
version: 1
description: "full-speed linear jog into the ceiling wall (tool forward: the wrist stops first); every robot point stops before it"
trace: traces/safety_wall_ceiling.yaml
start_pose_deg: [0, -30, 0, 0, 30, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: ceiling, point: wrist_centre, max_penetration_mm: 0, rest_within_mm: 45}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {point: wrist_centre, min_mm: 201}
