# Full-speed linear jog down with the gripper open but 30 mm off the cube's centre
# line (the safety_wall_table trace): one finger is over the cube, not beside it, and
# must stop above it. The cube is graspable (models/cell_safety.yaml): the space
# between the open fingers may enclose it, a finger may not land on it.
# Start pose [3.17, 15, -15, 0, 90, 0]: joint 1 turned so that the TCP is at
# y = 0.543 sin(3.17 deg) = 30.0 mm (FK), 0.475 m high, tool straight down; the
# fingers close along the tool's y, turned 3.17 deg from base y: the right
# fingertip sphere (42 mm from the TCP, r 13 mm) is at y -11.9 mm, over the cube
# (y +-25 mm); the left one at y 71.9 mm is clear of it.
# Rest, from the geometry: a finger keeps the 2 mm stop alone from a graspable box
# (no box_clearance: the fingers pass right beside what they grip), so the right
# fingertip sphere's centre rests at 0.25 + 0.013 + 0.002 = 0.265 m and the TCP at
# 0.2825 m, 62.5 mm above the table wall (z = 0.22 m); 3 mm more cover the ramp's
# tail: rest within 66 mm. The jog is pure -z: the TCP comes down at least
# 475 - 282.5 - 3.5 = 189 mm (moved >= 188 mm) and at most 192.5 + 3.5 mm
# (tcp_still 196 mm): a finger sliding off the cube or through it to the table wall
# would travel 222.5 mm. The tool must not turn (1 deg).
version: 1
description: "full-speed linear jog down with the open gripper 30 mm off the cube's centre: the finger over it stops above it"
trace: traces/safety_wall_table.yaml
start_pose_deg: [3.17, 15, -15, 0, 90, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: table, max_penetration_mm: 0, rest_within_mm: 66}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {with: [box, table]}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 188}
  - tcp_still: {from_s: 0, max_mm: 196, max_deg: 1}
render:
  times_s: [5.5]
