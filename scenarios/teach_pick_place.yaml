# Teaching mode: a pick-and-place demonstration recorded by gestures in the twin
# (approach, grasp, carry, release, retreat; traces/teach_pick_place.yaml). The
# recording is saved to the run's library (OUT/teach_pick_place/actions/);
# tests/integration/teach_segment_test.cc segments it and checks the boundaries
# against the pauses the trace scripts.
version: 1
description: "teaching: record a pick-and-place by gestures (to be segmented)"
trace: traces/teach_pick_place.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: menu
clock_utc: "2026-12-13T08:00:00"
options: {speed: medium, sphere_modulation: true}
expect:
  - engaged: {from_s: 2.7, to_s: 12.5, value: true}
  - moved: {min_mm: 100}
  - no_contact: {}
  - joint_range: {}
  - tcp_speed_max: {max_mm_s: 255}
