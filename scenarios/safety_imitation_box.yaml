# Imitation mode sweeping the hands down onto the cube on the table faster than the
# cap (the safety_imitation_table trace), the tool straight above the cube and the
# gripper closed: the keep-out box should stop the fingertips before the table wall
# does (the cube is graspable: open, the fingers could enclose it).
# The zone stage keeps the tool's orientation (a shape rigid with the tool gives
# up its approach by a TCP translation along the zone normal), so the tool stays
# straight down over the cube. Before the fix the joint-space projection slid the
# arm 145 mm off the cube (tool leaning 38 deg) onto the table wall.
# Rest, from the geometry (models/cell_safety.yaml, geometry:): the cube's keep-out
# box tops out at z = 0.25 m. The lowest shapes are the four finger boxes (each
# finger's whole travel), which end 17.5 mm past the TCP in one face square to the
# tool axis, 12 mm either side of it along x (inside the cube's x 0.525-0.575 m).
# The inner ones (y 0..29 mm from the centre line, grip: between) are over the cube
# (y +-25 mm) and, the gripper closed and holding nothing, keep box_clearance 10 mm
# + the 2 mm stop from it: their ends rest at 0.262 m and the TCP at 0.2795 m, 59.5 mm
# above the table wall (z = 0.22 m); the outer ones (y 29..54 mm, grip: finger) pass
# beside the cube and keep the 2 mm stop alone. 3 mm more cover the ramp's tail
# (approach speed 5 s^-1 x room across the 50 mm margin): rest within 63 mm
# (59.5 + 3, rounded up).
# Start: TCP 0.4747 m high, 0.543 m out (FK), over the cube (x 0.525-0.575 m). The
# hands ask for pure -z, so the TCP must come down at least 474.7 - 279.5 - 3.5 =
# 191.7 mm (moved >= 191 mm) and at most to its stop: the TCP never gets farther than
# 474.7 - 279.5 = 195.2 mm from its start (3.5 mm more, the allowance above, for the
# drives' tracking and the hands' small sideways drift: 199 mm), which bounds the
# rest from below (a slide off the cube onto the table wall would reach 235 mm), and
# the tool must not turn (1 deg for the hands' small rotations).
version: 1
description: "imitation down onto the cube at over the speed cap, gripper closed; the keep-out box stops the fingertips"
trace: traces/safety_imitation_table.yaml
start_pose_deg: [0, 15, -15, 0, 90, 0]
start_gripper: 1
mode: imitation
options: {scaling: big, sphere_modulation: false}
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
