# Full-speed linear jog down with the gripper open but 30 mm off the cube's centre
# line (the safety_wall_table trace): one finger is over the cube, not beside it, and
# must stop above it. The cube is graspable (models/cell_safety.yaml): the space
# between the open fingers may enclose it, a finger may not land on it.
# Start pose [3.17, 15, -15, 0, 90, 0]: joint 1 turned so that the TCP is at
# y = 0.543 sin(3.17 deg) = 30.0 mm (FK), 0.4747 m high, tool straight down; the
# fingers close along the tool's y, turned 3.17 deg from base y, and their boxes
# (models/cell_safety.yaml, geometry:, each finger's whole travel) end 17.5 mm past
# the TCP in one face square to the tool axis, 12 mm either side of it along x
# (inside the cube's x 0.525-0.575 m). The gripper is open, so the inner boxes
# (y 0..29 mm from the centre line, grip: between) are exempt from the cube; the
# right outer box (29..54 mm to the right, grip: finger) spans base y from
# 30.0 - 29 cos 3.17 deg = +1.0 mm to 30.0 - 54 cos 3.17 deg = -23.9 mm (0.7 mm more
# at its corners, 12 sin 3.17 deg), all over the cube (y +-25 mm); the left outer
# box, at y 59..84 mm, is clear of it.
# Rest, from the geometry: a finger keeps the 2 mm stop alone from a graspable box
# (no box_clearance: the fingers pass right beside what they grip), so the right
# outer box's end rests at 0.25 + 0.002 = 0.252 m and the TCP at 0.2695 m, 49.5 mm
# above the table wall (z = 0.22 m); 3 mm more cover the ramp's tail: rest within
# 53 mm (49.5 + 3, rounded up). The jog is pure -z: the TCP comes down at least
# 474.7 - 269.5 - 3.5 = 201.7 mm (moved >= 201 mm) and at most 205.2 + 3.5 mm
# (tcp_still 209 mm): a finger sliding off the cube or through it to the table wall
# would travel 235.2 mm. The tool must not turn (1 deg).
version: 1
description: "full-speed linear jog down with the open gripper 30 mm off the cube's centre: the finger over it stops above it"
trace: traces/safety_wall_table.yaml
start_pose_deg: [3.17, 15, -15, 0, 90, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: table, max_penetration_mm: 0, rest_within_mm: 53}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {with: [box, table]}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 201}
  - tcp_still: {from_s: 0, max_mm: 209, max_deg: 1}
render:
  times_s: [5.5]
