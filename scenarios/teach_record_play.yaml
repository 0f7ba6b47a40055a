# Teaching mode end to end by gestures: record a jogged demonstration between two
# claps, then play it back from where the arm ended. The twin's TCP path during the
# replay matches the one during the recording within 1 mm RMS (ground truth: the
# MuJoCo site, not the controller's FK).
version: 1
description: "teaching: record by claps in linear mode, play back from the menu list"
trace: traces/teach_record_play.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: menu
clock_utc: "2026-12-13T07:45:00"
options: {speed: medium, sphere_modulation: true}
expect:
  - teach_replay: {max_rms_mm: 1.0, min_record_s: 2.0}
  - no_contact: {}
  - joint_range: {}
  - tcp_speed_max: {max_mm_s: 255}
