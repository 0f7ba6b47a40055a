# tracking loss: zero command while lost; on reacquire the 2 s softener ramps up with no speed peak above the pre-loss speed
version: 1
description: "tracking loss: zero command while lost; on reacquire the 2 s softener ramps up with no speed peak above the pre-loss speed"
trace: traces/tracking_softener.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
expect:
  - tcp_still: {from_s: 2.65, to_s: 3.5, max_mm: 0.5}
  - softener_no_peak: {pre_from_s: 1.5, pre_to_s: 2.5, post_from_s: 3.5, post_to_s: 7.0, tolerance_pct: 1}
  - tcp_twist: {from_s: 5.6, to_s: 7.0, linear_mm_s: [0, 0, 40], tolerance_pct: 2}
  - engaged: {from_s: 0.6, value: true}
render:
  times_s: [4.5]
