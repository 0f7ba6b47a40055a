# tracking lost longer than 2.5 s disengages: the hands come back and nothing moves until a new clap
version: 1
description: "tracking lost longer than 2.5 s disengages: the hands come back and nothing moves until a new clap"
trace: traces/tracking_disengage.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
expect:
  - tcp_still: {from_s: 2.2, max_mm: 0.5}
  - engaged: {from_s: 4.55, to_s: 6.15, value: false}
  - engaged: {from_s: 6.25, value: true}
render:
  times_s: [5.5]
