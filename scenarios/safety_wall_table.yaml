# full-speed linear jog into the table wall (tool down: the fingertips lead); every robot point stops before it
# Start pose [0, 0, 0, 0, 90, 0] (FK): tool straight down, TCP at (0.450, 0, 0.487) m,
# 267 mm above the table wall (z = 0.22 m).
# Rest, from the geometry (models/cell_safety.yaml, geometry:): the lowest shapes are
# the four finger boxes (each finger's whole travel), which end 177.5 mm past the
# flange, 17.5 mm past the TCP, in one face square to the tool axis. The zone stage
# keeps the tool's orientation (a shape rigid with the tool gives up its approach by
# a TCP translation along the wall normal), so that face stays level and stops 2 mm
# (wall_stop_m) above the wall: the TCP rests 2 + 17.5 = 19.5 mm above it; 3 mm more
# cover the ramp's tail (approach speed 5 s^-1 x room across the 50 mm margin): rest
# within 23 mm (19.5 + 3, rounded up).
version: 1
description: "full-speed linear jog into the table wall (tool down: the fingertips lead); every robot point stops before it"
trace: traces/safety_wall_table.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: table, point: tcp, max_penetration_mm: 0, rest_within_mm: 23}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
