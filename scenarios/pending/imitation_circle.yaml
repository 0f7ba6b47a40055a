# specular imitation follows a 60 mm circle traced by the hands, with one scroll (right-fist clutch) halfway
# The TCP path (MuJoCo site) between 1.0 and 7.1 s must fit a 60 mm circle in the base
# Y-Z plane within 3 mm and sweep at least 350 deg; while clutched it stands still.
version: 1
description: "specular imitation follows a 60 mm circle traced by the hands, with one scroll (right-fist clutch) halfway"
trace: traces/imitation_circle.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: imitation
expect:
  - tcp_circle: {from_s: 1.0, to_s: 7.1, plane: yz, radius_mm: 60, tolerance_mm: 3, min_arc_deg: 350}
  - tcp_still: {from_s: 3.55, to_s: 4.4, max_mm: 0.5}
  - joint_range: {}
  - no_contact: {}
render:
  times_s: [3, 7.2]
