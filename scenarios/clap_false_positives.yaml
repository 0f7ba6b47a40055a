# the two non-claps of the guide (fast motion far apart, slow approach) never engage: the TCP never moves
version: 1
description: "the two non-claps of the guide (fast motion far apart, slow approach) never engage: the TCP never moves"
trace: traces/clap_false_positives.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
expect:
  - engaged: {value: false}
  - tcp_still: {max_mm: 0.1}
render:
  times_s: [4.2]
