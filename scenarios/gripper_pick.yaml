# the gripper picks the box from the table and puts it back (left fist + right tilt, ground truth box height)
# The cube is graspable (models/cell_safety.yaml): the space between the open fingers
# (the inner finger boxes, y 0..29 mm, grip: between) may enclose it, the outer finger
# boxes (y 29..54 mm, grip: finger) keep the 2 mm stop from its sides (4 mm away). The
# +X push brings the TCP from x 0.450 to 0.550 m, over the cube's centre (y 0); the push
# down ends where the table wall (z 0.22 m) holds the finger boxes' ends (17.5 mm past
# the TCP, geometry: in models/cell_safety.yaml) 2 mm above it: TCP 0.2395 m; the pads
# (TCP +-17.5 mm along the tool) reach 28 mm below the cube's top (z 0.25 m), so they
# close on its upper 28 mm.
# The lift runs at full speed from 6.5 s: by 7.0 s the TCP is at least 0.5 s x 120 mm/s
# = 60 mm up, so the box must be 60 mm above its start height throughout 7.0..8.2 s (a
# box that slipped or was never gripped stays on the table), and end at rest within 2 mm
# of its start height (put back and released). Only the pads may touch it; the robot
# touches no furniture and no point of it enters a wall or an obstacle.
version: 1
description: "the gripper picks the box from the table and puts it back (left fist + right tilt, ground truth box height)"
trace: traces/gripper_pick.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
options: {speed: fast}
expect:
  - pick_and_place: {body: box, lift_mm: 60, held_from_s: 7.0, held_to_s: 8.2, rest_tolerance_mm: 2}
  - joint_range: {}
  - no_contact: {with: [table, floor, back_wall, cabinet]}
  - no_contact: {with: [box], allow: [[pad_left, box], [pad_right, box]]}
  - zone_clearance: {max_penetration_mm: 0, allow: [[pad_left, box], [pad_right, box]]}
  - no_self_contact: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
render:
  times_s: [5.5, 7.8]
