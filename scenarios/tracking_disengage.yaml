# tracking lost longer than 2.5 s disengages: the hands come back and nothing moves until a new clap
# Lost 2.0..5.0 s. The TCP moves at 40 mm/s before the loss, then never again: it stops
# within 0.2 s and stands still (< 0.1 mm, the dead band's drift bound) although the hands
# come back at 5.0 s still 150 mm past the origin; the clap at 6.2 s re-engages at that
# pose, so nothing moves after it either. Engagement holds for the first 2.5 s of the
# loss (to 4.5 s) and is gone from then until the clap.
version: 1
description: "tracking lost longer than 2.5 s disengages: the hands come back and nothing moves until a new clap"
trace: traces/tracking_disengage.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
expect:
  - tcp_twist: {from_s: 1.4, to_s: 2.0, linear_mm_s: [0, 40, 0], tolerance_pct: 2}
  - tcp_still: {from_s: 2.2, max_mm: 0.1}
  - engaged: {from_s: 0.6, to_s: 4.49, value: true}
  - engaged: {from_s: 4.51, to_s: 6.15, value: false}
  - engaged: {from_s: 6.25, value: true}
render:
  times_s: [5.5]
