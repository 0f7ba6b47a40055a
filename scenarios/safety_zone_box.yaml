# Full-speed linear jog down onto the cube on the table with the gripper closed
# (the safety_wall_table trace): the fingertips stop above its keep-out box, not at
# the table wall. The cube is graspable (models/cell_safety.yaml): closed fingers
# that do not hold it keep out of it; open, they may enclose it
# (safety_zone_box_open), but a finger may not land on it (safety_zone_box_finger).
# Start pose [0, 15, -15, 0, 90, 0] (as safety_imitation_box): tool straight down,
# TCP 0.4747 m high and 0.543 m out (FK), over the cube (x 0.525-0.575 m). The old
# start ([0, 0, 0, 0, 90, 0]) put the TCP at x 0.45 m, 75 mm short of the cube, so
# it came down to the table wall (as safety_wall_table) and never met the cube.
# Rest, from the geometry (models/cell_safety.yaml, geometry:): the cube's keep-out
# box tops out at z = 0.25 m. The lowest shapes are the four finger boxes (each
# finger's whole travel), which end 17.5 mm past the TCP in one face square to the
# tool axis, 12 mm either side of it along x (inside the cube's x 0.525-0.575 m).
# The inner ones (y 0..29 mm from the centre line, grip: between) are over the cube
# (y +-25 mm) and, the gripper closed and holding nothing, keep box_clearance 10 mm
# + the 2 mm stop from it: their ends rest at 0.262 m and the TCP at 0.2795 m, 59.5 mm
# above the table wall (z = 0.22 m). The outer ones (y 29..54 mm, grip: finger) pass
# beside the cube with 29 - 25 = 4 mm and keep the 2 mm stop alone. The zone stage
# keeps the tool's orientation (a shape rigid with the tool gives up its approach by
# a TCP translation along the zone normal), so the tool stays over the cube; 3 mm
# more cover the ramp's tail (approach speed 5 s^-1 x room across the 50 mm margin):
# rest within 63 mm (59.5 + 3, rounded up). The jog is pure -z, so the TCP must come
# down at least 474.7 - 279.5 - 3.5 = 191.7 mm (moved >= 191 mm) and never gets
# farther than 474.7 - 279.5 = 195.2 mm from its start (3.5 mm more, the allowance
# above, for the drives' tracking: 199 mm), which bounds the rest from below (a slide
# off the cube onto the table wall would reach 235 mm), and the tool must not turn
# (1 deg).
version: 1
description: "full-speed linear jog down onto the cube on the table, gripper closed: the fingertips stop above its keep-out box"
trace: traces/safety_wall_table.yaml
start_pose_deg: [0, 15, -15, 0, 90, 0]
start_gripper: 1
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: table, max_penetration_mm: 0, rest_within_mm: 63}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {with: [box, table]}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 191}
  - tcp_still: {from_s: 0, max_mm: 199, max_deg: 1}
