# tracking loss: zero command while lost; on reacquire the 2 s softener ramps up with no speed peak above the pre-loss speed
# Lost 2.5..3.5 s: the TCP stands still (< 0.1 mm, the dead band's drift bound) once the
# 40 mm/s stop is over (0.15 s). From 3.5 s the softener ramps linearly 0 -> 1 over 2 s,
# so the mean TCP velocity over 3.5..5.5 s is half of 40 mm/s (the softener is one of
# the speed factors: 2 %); after the ramp it is 40 mm/s again (2 %). softener_no_peak
# compares two maxima of the same 40 mm/s command as the axis drives track it; the 1 %
# covers their ripple (the pre-loss maximum itself is 40.4 mm/s, 0.9 % above the command).
version: 1
description: "tracking loss: zero command while lost; on reacquire the 2 s softener ramps up with no speed peak above the pre-loss speed"
trace: traces/tracking_softener.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
expect:
  - tcp_still: {from_s: 2.65, to_s: 3.5, max_mm: 0.1}
  - tcp_twist: {from_s: 3.5, to_s: 5.5, linear_mm_s: [0, 20, 0], tolerance_pct: 2}
  - softener_no_peak: {pre_from_s: 1.5, pre_to_s: 2.5, post_from_s: 3.5, post_to_s: 7.0, tolerance_pct: 1}
  - tcp_twist: {from_s: 5.6, to_s: 7.0, linear_mm_s: [0, 40, 0], tolerance_pct: 2}
  - engaged: {from_s: 0.6, value: true}
render:
  times_s: [4.5]
