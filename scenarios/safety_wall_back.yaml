# full-speed linear jog into the back wall (arm turned back-left, tool down: the gripper housing stops first); every robot point stops before it
# Start pose [135, -10, 38, 0, 62, 0] (FK): arm turned back-left, tool straight down,
# wrist centre at (-0.243, 0.243, 0.528) m, 157 mm from the back wall (x = -0.40 m).
# Rest distance, from the geometry (models/cell_safety.yaml, geometry:): the zone
# stage keeps the tool's orientation (a shape rigid with the tool gives up its
# approach by a TCP translation along the wall normal), so the tool stays vertical,
# parallel to the wall, with the wrist centre and the TCP on its axis. The leading
# shape is the gripper housing's box (link 6: 0..80 mm along the tool, +-60 mm along
# tool y, +-35 mm across it); joint 1 at 135 deg sets both its sides 45 deg to the
# wall, so its corner reaches (60 + 35) cos 45 deg = 67.2 mm from the tool axis
# toward it (link_5's star, points 49 mm from its axis, trails it by over 10 mm; the
# fingers' boxes by over 20 mm). The zone ramp stops that corner 2 mm (wall_stop_m)
# from the wall, so the wrist centre rests 2 + 67.2 = 69.2 mm from it; 3 mm more
# cover the ramp's tail (approach speed 5 s^-1 x room across the 50 mm margin: the
# last millimetres close exponentially): rest within 73 mm (69.2 + 3, rounded up).
version: 1
description: "full-speed linear jog into the back wall (arm turned back-left, tool down: the gripper housing stops first); every robot point stops before it"
trace: traces/safety_wall_back.yaml
start_pose_deg: [135, -10, 38, 0, 62, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: back, point: wrist_centre, max_penetration_mm: 0, rest_within_mm: 73}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
