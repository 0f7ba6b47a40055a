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
  wall_m: 0.050          # outward TCP speed ramps linearly to zero across this band
  wall_stop_m: 0.002     # ...reaching zero this far inside the wall
  joint_rad: 0.10        # outward joint speed ramps to zero across this band
  joint_stop_rad: 0.01   # ...reaching zero this far inside the limit
speeds:
  cartesian_mps: 0.250   # ISO 10218-1 manual reduced speed (T1)
  angular_radps: 1.0
  joint_scale: 1.0       # fraction of each joint's URDF velocity limit
  joint_accel_radps2: 8.0  # per joint: smooth starts and stops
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
# checks them against the MJCF geoms); the spheres below keep wall_stop_m + box
# clearance away from them. Spheres: points of the robot (link 0 = base, 1..6 =
# link_1..link_6 frames, all aligned with the base at q = 0; in link_6's frame x
# points out of the flange, tool z = link_6 x, tool y = link_6 y). A sphere rigid
# with the tool (on link 6, or on joint 6's axis like the wrist centre) is kept out
# by a TCP translation along the zone normal, so the tool's orientation and the
# motion along a wall stay as asked; the others by the least change of the joint
# velocity.
# graspable: true marks an object to be gripped (the 50 mm cube), not furniture: the
# open gripper may enclose it. A sphere with `grip: between` (the TCP and the closed
# fingertips, the space between the open fingers) is exempt from it while the
# gripper is commanded open, and while it holds the object (the gripper closed with
# that sphere's centre inside the box) until it opens again; `grip: finger` spheres
# (the open fingertips, +-42 mm) keep out of it by the 2 mm stop alone, so centred
# over the cube they pass its sides with 42 - 13 - 25 = 4 mm to spare (2 mm beyond
# the stop). Every other sphere keeps box_clearance from it like from any obstacle.
# A closed gripper that does not hold it keeps out. The filter knows the object
# only where this file puts it; once carried away, the box still guards that place.
zones:
  enabled: true
  box_clearance_m: 0.010
  boxes:
    - {name: table,     min: [0.40, -0.40, 0.0],    max: [0.90, 0.40, 0.20]}
    - {name: cabinet,   min: [-0.25, 0.55, 0.0],    max: [0.25, 0.95, 1.0]}
    - {name: box,       min: [0.525, -0.025, 0.20], max: [0.575, 0.025, 0.25], graspable: true}
    - {name: back_wall, min: [-0.62, -1.2, 0.0],    max: [-0.58, 1.2, 2.0]}
  spheres:
    - {name: tcp,               link: 6, center: [0.16, 0, 0],      radius_m: 0.0,   grip: between}
    - {name: fingertip_left,    link: 6, center: [0.1775, 0.042, 0],  radius_m: 0.013, grip: finger}
    - {name: fingertip_right,   link: 6, center: [0.1775, -0.042, 0], radius_m: 0.013, grip: finger}
    - {name: fingertips_closed, link: 6, center: [0.1775, 0, 0],      radius_m: 0.013, grip: between}
    - {name: gripper_housing,   link: 6, center: [0.04, 0, 0],        radius_m: 0.080}
    - {name: flange,            link: 6, center: [0, 0, 0],           radius_m: 0.040}
    - {name: wrist,             link: 5, center: [0, 0, 0],           radius_m: 0.060}
    - {name: forearm,           link: 3, center: [0.19, 0, 0],        radius_m: 0.060}
    - {name: elbow,             link: 3, center: [0, 0, 0],           radius_m: 0.070}
# Self-collision: capsules covering each link's geoms (segment a-b in the link's
# frame, radius); every pair on links at least two apart is checked each cycle.
self_collision:
  enabled: true
  margin_m: 0.030        # approach speed ramps to zero across this band...
  stop_m: 0.005          # ...reaching zero at this clearance
  speed_mps: 0.25        # approach speed allowed at the band's outer edge
  capsules:
    - {name: link_1_column,   link: 1, a: [0, 0, 0.20],       b: [0, 0, 0.30],        radius_m: 0.125}
    - {name: link_1_shoulder, link: 1, a: [0.07, -0.10, 0.352], b: [0.07, 0.10, 0.352], radius_m: 0.075}
    - {name: link_2,          link: 2, a: [0, 0, 0.04],       b: [0, 0, 0.32],        radius_m: 0.079}
    - {name: link_3,          link: 3, a: [-0.06, 0, 0],      b: [0.19, 0, 0],        radius_m: 0.055}
    - {name: link_4,          link: 4, a: [0.01, 0, 0],       b: [0.09, 0, 0],        radius_m: 0.040}
    - {name: link_5,          link: 5, a: [0, -0.02, 0],      b: [0, 0.02, 0],        radius_m: 0.045}
    - {name: link_6,          link: 6, a: [-0.0075, 0, 0],    b: [-0.0075, 0, 0],     radius_m: 0.036}
    - {name: gripper_base,    link: 6, a: [0.02, -0.06, 0],   b: [0.02, 0.06, 0],     radius_m: 0.041}
    - {name: gripper_front,   link: 6, a: [0.06, -0.06, 0],   b: [0.06, 0.06, 0],     radius_m: 0.041}
    - {name: finger_left,     link: 6, a: [0.08, 0.027, 0],   b: [0.1775, 0.027, 0],  radius_m: 0.030}
    - {name: finger_right,    link: 6, a: [0.08, -0.027, 0],  b: [0.1775, -0.027, 0], radius_m: 0.030}
