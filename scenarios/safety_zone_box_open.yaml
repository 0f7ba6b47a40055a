# Full-speed linear jog down over the cube with the gripper open (the
# safety_wall_table trace, the start of safety_zone_box): the cube is an object to be
# gripped (graspable in models/cell_safety.yaml), so the open fingers pass either
# side of it untouched and the fingertips stop at the table wall, as over a bare table.
# Start pose [0, 15, -15, 0, 90, 0]: tool straight down, TCP 0.4747 m high and
# 0.543 m out (FK), over the cube (x 0.525-0.575 m, y +-25 mm); the fingers close
# along base y.
# Clearances, from the geometry (models/cell_safety.yaml, geometry:): each finger's
# whole travel is covered by two boxes ending 17.5 mm past the TCP, 12 mm either
# side of it along x (inside the cube's x extent). The inner ones (y 0..29 mm from
# the centre line, grip: between) are exempt from the cube while the gripper is
# commanded open; the outer ones (y 29..54 mm, grip: finger) keep the 2 mm stop from
# its sides: 29 - 25 = 4 mm, so centred they pass (the ramp slows them while their
# ends pass the cube's top edges); the open pads themselves (y 40..44 mm) clear its
# sides by 15 mm.
# Rest: the table wall (z 0.22 m) holds the finger boxes' ends 2 mm above it, 17.5 mm
# past the TCP: TCP at 0.2395 m, 19.5 mm above the wall (as in safety_wall_table),
# the pads' tips 28 mm below the cube's top; 3 mm more cover the ramp's tail: rest
# within 23 mm (19.5 + 3, rounded up). The jog is pure -z: the TCP comes down at
# least 474.7 - 239.5 - 3.5 = 231.7 mm (moved >= 231 mm) and at most 235.2 + 3.5 mm
# (tcp_still 239 mm: the drives' tracking), the tool does not turn (1 deg).
# safety_zone_box is the same jog with the gripper closed: it stops above the cube.
version: 1
description: "full-speed linear jog down over the cube with the gripper open: the fingers pass either side of it to the table wall"
trace: traces/safety_wall_table.yaml
start_pose_deg: [0, 15, -15, 0, 90, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: table, max_penetration_mm: 0, rest_within_mm: 23}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {with: [box, table]}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 231}
  - tcp_still: {from_s: 0, max_mm: 239, max_deg: 1}
render:
  times_s: [5.5]
