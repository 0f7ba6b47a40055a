# full-speed linear jog into the left wall (tool down: the gripper housing stops first); every robot point stops before it
# Start pose [60, 0, 30, 0, 60, 0] (FK): tool straight down, wrist centre at
# (0.200, 0.346, 0.522) m, 154 mm from the left wall (y = 0.50 m).
# Rest distance, from the geometry (models/cell_safety.yaml, geometry:): the zone
# stage keeps the tool's orientation (a shape rigid with the tool gives up its
# approach by a TCP translation along the wall normal), so the tool stays vertical,
# parallel to the wall, with the wrist centre and the TCP on its axis. The leading
# shape is the gripper housing's box (link 6: 0..80 mm along the tool, +-60 mm along
# tool y, +-35 mm across it); joint 1 at 60 deg sets its 120 mm side 30 deg and its
# 70 mm side 60 deg to the wall, so its corner reaches 60 sin 30 deg + 35 sin 60 deg
# = 60.3 mm from the tool axis toward it (link_5's star, points 49 mm from its axis,
# trails it by over 5 mm; the fingers' boxes by over 20 mm). The zone ramp stops
# that corner 2 mm (wall_stop_m) from the wall, so the wrist centre rests
# 2 + 60.3 = 62.3 mm from it; 3 mm more cover the ramp's tail (approach speed
# 5 s^-1 x room across the 50 mm margin: the last millimetres close
# exponentially): rest within 66 mm (62.3 + 3, rounded up).
version: 1
description: "full-speed linear jog into the left wall (tool down: the gripper housing stops first); every robot point stops before it"
trace: traces/safety_wall_left.yaml
start_pose_deg: [60, 0, 30, 0, 60, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: left, point: wrist_centre, max_penetration_mm: 0, rest_within_mm: 66}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
