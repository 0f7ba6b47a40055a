# the gripper picks the box from the table and puts it back (left fist + right tilt, ground truth box height)
# The box must be 60 mm above its start height throughout 7.0..8.2 s (held and lifted)
# and end at rest within 2 mm of its start height (back on the table, released).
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
render:
  times_s: [5.5, 7.8]
