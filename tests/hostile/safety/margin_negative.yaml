# Safety rules of the lab cell (models/lab_cell.xml). Walls are planes in the robot's
# base frame (m) with a normal pointing INTO the safe side; they must match the
# translucent vwall_<name> geoms of the cell (a test checks that they do).
# Redefine a wall by editing its point and normal; remove it to disable it.
version: 1
walls:
  - {name: front,   point: [0.85, 0, 0],   normal: [-1, 0, 0]}
  - {name: back,    point: [-0.40, 0, 0],  normal: [1, 0, 0]}
  - {name: left,    point: [0, 0.50, 0],   normal: [0, -1, 0]}
  - {name: right,   point: [0, -0.50, 0],  normal: [0, 1, 0]}
  - {name: ceiling, point: [0, 0, 1.10],   normal: [0, 0, -1]}
  - {name: table,   point: [0, 0, 0.22],   normal: [0, 0, 1]}
margins:
  wall_m: -0.050          # outward TCP speed ramps linearly to zero across this band
  wall_stop_m: 0.002     # ...reaching zero this far inside the wall
  joint_rad: 0.10        # outward joint speed ramps to zero across this band
  joint_stop_rad: 0.01   # ...reaching zero this far inside the limit
speeds:
  cartesian_mps: 0.250   # ISO 10218-1 manual reduced speed (T1): TCP and flange
  angular_radps: 1.0     # the tool's rotation
  tracking_headroom: 0.03  # commands stay this fraction under both caps: the drives'
                           # tracking adds up to ~3 % while an axis catches up
  joint_scale: 1.0       # fraction of each joint's URDF velocity limit
  joint_accel_radps2: 8.0  # per joint: smooth starts and stops
  stop_accel_radps2: 25.0  # per joint: a hold (disengage, stale or invalid input) is a
                           # controlled stop along the path at this deceleration
singularity:
  sigma: 0.04            # damped least squares starts below this smallest singular value
  lambda: 0.05           # damping at the singularity itself
  # the thesis' crosser: inside the band a joint keeps at least this speed until it is
  # out (linear mode), so no joint rests at a singular angle. Joint 3 = -90 deg is the
  # stretched arm (elbow), joint 5 = 0 the aligned wrist.
  crossing:
    enabled: true
    joints:
      - {joint: 3, angle_deg: -90, band_deg: 3, speed_radps: 0.4}
      - {joint: 5, angle_deg: 0, band_deg: 3, speed_radps: 0.8}
# Keep-out boxes are the obstacles of lab_cell.xml exactly (axis-aligned, m; a test
# checks them against the MJCF geoms); the robot's shapes keep wall_stop_m + box
# clearance away from them.
# graspable: true marks an object to be gripped (the 50 mm cube), not furniture: the
# open gripper may enclose it. A shape with `grip: between` (the inner half of each
# finger's travel, y 0..29 mm from the centre line, where the fingers are only when
# they close) is exempt from it while the gripper is commanded open, and while it
# holds the object (the gripper closed with such a shape overlapping the box) until it
# opens again; `grip: finger` shapes (the outer half, y 29..54 mm, where the open
# fingers are) keep out of it by the 2 mm stop alone, so centred over the cube they
# pass its sides with 29 - 25 = 4 mm to spare (2 mm beyond the stop). Every other
# shape keeps box_clearance from it like from any obstacle. A closed gripper that
# does not hold it keeps out. The filter knows the object only where this file puts
# it; once carried away, the box still guards that place.
zones:
  enabled: true
  box_clearance_m: 0.010
  boxes:
    - {name: table,     min: [0.40, -0.40, 0.0],    max: [0.90, 0.40, 0.20]}
    - {name: cabinet,   min: [-0.25, 0.55, 0.0],    max: [0.25, 0.95, 1.0]}
    - {name: box,       min: [0.525, -0.025, 0.20], max: [0.575, 0.025, 0.25], graspable: true}
    - {name: back_wall, min: [-0.62, -1.2, 0.0],    max: [-0.58, 1.2, 2.0]}
# Self-collision: every pair of shapes on links at least two apart is checked each
# cycle (MuJoCo's own contacts skip only a body and its parent).
self_collision:
  enabled: true
  margin_m: 0.030        # approach speed ramps to zero across this band...
  stop_m: 0.005          # ...reaching zero at this clearance
  speed_mps: 0.25        # approach speed allowed at the band's outer edge
# The robot's one safety geometry (src/safety/geometry.h), for the zones and for
# self-collision alike: capsules (a sphere is a capsule of zero length), boxes, and
# cylinders written as `boxes` boxes whose union holds them (a star: the points reach
# 0.071 r beyond the cylinder with 4 boxes, 0.118 r with 3, 0.225 r with 2). Frames:
# link 0 = base, 1..6 = link_1..link_6, all aligned with the base at q = 0, as the
# MJCF bodies of the same names; in link 6's frame x points out of the flange (tool
# z = link_6 x, tool y = link_6 y, tool x = -link_6 z). Each entry mirrors the MJCF
# geom it covers (models/irb140_body.xml); the fingers' boxes cover each finger and
# its pad over their whole travel (0..40 mm open), since the safety layer commands
# the gripper but does not know where between open and closed the fingers are.
# tests/safety/geometry_coverage_test.cc proves against the MJCF, at 10^4 random
# poses, that every robot geom lies inside these shapes and that no shape reaches
# more than 15 mm beyond the geoms it covers: edit the model and this list together.
# A shape rigid with the tool (on link 6, or centred on joint 6's axis like link_5's)
# is kept out by a TCP translation along the zone normal, so the tool's orientation
# and the motion along a wall stay as asked; the others by the least change of the
# joint velocity. `zones: false`: the robot's stand (the base and link_1's column,
# coaxial with axis 1) cannot move toward a zone, and the table guard plane cuts it by
# design; it still counts for self-collision.
geometry:
  shapes:
    - {name: base,            link: 0, cylinder: {a: [0, 0, 0],      b: [0, 0, 0.2],     radius_m: 0.13},  boxes: 4, zones: false}
    - {name: link_1,          link: 1, cylinder: {a: [0, 0, 0.2],    b: [0, 0, 0.3],     radius_m: 0.12},  boxes: 4, zones: false}
    - {name: link_1_shoulder, link: 1, cylinder: {a: [0.07, -0.1, 0.352], b: [0.07, 0.1, 0.352], radius_m: 0.075}, boxes: 3}
    - {name: link_2,          link: 2, box: {center: [0, 0, 0.18], half_m: [0.06, 0.05, 0.14]}}
    - {name: link_3,          link: 3, capsule: {a: [-0.06, 0, 0], b: [0.19, 0, 0], radius_m: 0.055}}
    - {name: link_4,          link: 4, capsule: {a: [0.01, 0, 0],  b: [0.09, 0, 0], radius_m: 0.040}}
    - {name: link_5,          link: 5, cylinder: {a: [0, -0.04, 0], b: [0, 0.04, 0], radius_m: 0.04},  boxes: 2}
    - {name: link_6,          link: 6, cylinder: {a: [-0.015, 0, 0], b: [0, 0, 0],   radius_m: 0.035}, boxes: 2}
    - {name: gripper,         link: 6, box: {center: [0.04, 0, 0], half_m: [0.04, 0.06, 0.035]}}
    - {name: finger_left_inner,  link: 6, box: {center: [0.12875, 0.0145, 0],  half_m: [0.04875, 0.0145, 0.012]}, grip: between}
    - {name: finger_left_outer,  link: 6, box: {center: [0.12875, 0.0415, 0],  half_m: [0.04875, 0.0125, 0.012]}, grip: finger}
    - {name: finger_right_inner, link: 6, box: {center: [0.12875, -0.0145, 0], half_m: [0.04875, 0.0145, 0.012]}, grip: between}
    - {name: finger_right_outer, link: 6, box: {center: [0.12875, -0.0415, 0], half_m: [0.04875, 0.0125, 0.012]}, grip: finger}
