# A recorded Leap session replays like the scripted trace it was recorded from:
# traces/record_demo.jsonl is traces/record_demo.yaml served by `handjog leap-serve`
# and recorded by `handjog trace record` (traces/README.md says how). A clap engages
# linear commandment, both palms go 120 mm down (robot -Z at 40 mm/s x sphere 2) and
# back, the hands are lost for 150 ms, a clap disengages. The same expectations hold
# for the scripted trace; tests/integration/replay_recording_test.cc runs both and
# compares the TCP paths.
version: 1
description: "a recorded Leap session (.jsonl) replayed closed loop: linear jog down and stop"
trace: traces/record_demo.jsonl
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
options: {speed: medium, sphere_modulation: true}
expect:
  - engaged: {from_s: 0.6, to_s: 2.55, value: true}
  - engaged: {from_s: 3.2, value: false}
  - tcp_twist: {from_s: 1.45, to_s: 1.95, linear_mm_s: [0, 0, -80], tolerance_pct: 2}
  - tcp_still: {from_s: 2.45, max_mm: 0.5}
  - moved: {min_mm: 50}
  - no_contact: {}
  - joint_range: {}
  - tcp_speed_max: {max_mm_s: 90}
