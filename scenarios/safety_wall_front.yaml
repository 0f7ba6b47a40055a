# full-speed linear jog into the front wall (tool forward: the fingertips lead); every robot point stops before it
# Start pose [0, 0, 30, 0, -30, 0] (FK): forearm 30 deg down, tool level along +x,
# TCP at (0.624, 0, 0.522) m, 226 mm from the front wall (x = 0.85 m).
# Rest, from the geometry (models/cell_safety.yaml, geometry:): the shapes farthest
# along the tool are the four finger boxes (each finger's whole travel), which end
# 177.5 mm past the flange, 17.5 mm past the TCP, in one face square to the tool axis;
# the gripper housing ends 80 mm past the flange. The zone stage keeps the tool's
# orientation (a shape rigid with the tool gives up its approach by a TCP translation
# along the wall normal), so the tool stays along the normal, that face stops 2 mm
# (wall_stop_m) from the wall and the TCP rests 2 + 17.5 = 19.5 mm from it; 3 mm more
# cover the ramp's tail (approach speed 5 s^-1 x room across the 50 mm margin): rest
# within 23 mm (19.5 + 3, rounded up; it was 60 mm while the tool leaned).
version: 1
description: "full-speed linear jog into the front wall (tool forward: the fingertips lead); every robot point stops before it"
trace: traces/safety_wall_front.yaml
start_pose_deg: [0, 0, 30, 0, -30, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: front, point: tcp, max_penetration_mm: 0, rest_within_mm: 23}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
