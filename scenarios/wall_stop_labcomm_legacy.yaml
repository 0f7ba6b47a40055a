# wall_stop.yaml over the LabComm link (legacy wire contract, LabComm 2013): the same
# stack drives the twin through extctrl-sim's robot side on loopback TCP, and the
# ground truth must give the same verdicts as in-process (the bounds are
# wall_stop.yaml's, derived there: the TCP rests 19.5 mm above the wall, within 23 mm).
version: 1
description: linear jog at full speed into the table guard wall, over LabComm (legacy)
trace: traces/wall_stop.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
backend: labcomm
wire: legacy
labcomm_version: "2013"
expect:
  - wall_stop: {wall: table, max_penetration_mm: 0, rest_within_mm: 23}
  - no_contact: {}
  - joint_range: {}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 200}
