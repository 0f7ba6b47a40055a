# A scenario replaying the 1e6 s recording: refused while loading, before the
# run's series is sized by the trace's length.
version: 1
trace: span_1e6_s.jsonl
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: linear
expect:
  - joint_range: {}
