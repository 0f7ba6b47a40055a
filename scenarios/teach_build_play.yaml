# Teaching mode: a built action with a repeat and a rest plays end to end inside
# the limits. Recorded and built by gestures (traces/teach_build_play.yaml); the
# twin's ground truth judges the playback: it runs to its end, no contact, every
# joint inside its range, the TCP never faster than the cap.
version: 1
description: "teaching: record, build (repeat + rest) and play the built action by gestures"
trace: traces/teach_build_play.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: menu
clock_utc: "2026-12-13T07:45:00"
options: {speed: medium, sphere_modulation: true}
expect:
  - teach_play_complete: {min_played_s: 8.0}
  - no_contact: {}
  - joint_range: {}
  - tcp_speed_max: {max_mm_s: 255}
