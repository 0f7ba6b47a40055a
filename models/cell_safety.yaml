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
