# dead band: engaged hand motion inside the band moves nothing (TCP drift < 0.1 mm)
# Engaged from 0.5 s; the sphere wanders inside the +-100 mm / +-0.5 rad dead band.
version: 1
description: "dead band: engaged hand motion inside the band moves nothing (TCP drift < 0.1 mm)"
trace: traces/linear_dead_band.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
expect:
  - tcp_still: {from_s: 0.4, max_mm: 0.1, max_deg: 0.01}
  - engaged: {from_s: 0.6, to_s: 4.4, value: true}
render:
  times_s: [3]
