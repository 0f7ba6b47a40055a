# Imitation mode sweeping the hands toward the ceiling wall faster than the cap: every
# robot point stops before the wall, ground truth, and the TCP stays there while the
# hands keep pushing up.
# Start pose [0, -30, 0, 0, 30, 0] (as safety_wall_ceiling): upper arm 30 deg back,
# forearm 30 deg up, tool level; FK: TCP at z 0.854 m, 246 mm below the ceiling
# (z 1.10 m), the wrist centre level with it.
# Rest distance, from the geometry (models/cell_safety.yaml, geometry:): the zone
# stage keeps the tool's orientation (a shape rigid with the tool gives up its
# approach by a TCP translation along the wall normal), so the tool stays level, joint
# 6 at 0, and the TCP and the wrist centre are equally far from the ceiling. The
# highest shape is then link_5's star (2 boxes about the wrist centre, radius 40 mm,
# one of them upright): it tops out 40 mm above the wrist centre, 5 mm above the
# gripper housing's box (+-35 mm across the tool), and stops 2 mm (wall_stop_m) below
# the ceiling: the TCP rests 2 + 40 = 42 mm from it; 3 mm more cover the ramp's tail
# (approach speed 5 s^-1 x room across the 50 mm margin): rest within 45 mm. The
# stop lies within the arm's reach, short of the elbow's singular band (see
# safety_wall_ceiling). So the TCP must rise at least 246 - 45 = 201 mm: moved >=
# 201 mm, and never gets farther than 246 - 42 = 204 mm from its start (3 mm more for
# the drives' tracking: 207 mm; a TCP driven down, away from the ceiling, fails this
# too). The hands only push up, so the tool must not turn: 1 deg covers the hands'
# small rotations.
# Before the fix the joint-space projection turned the tool 43 deg and drove the
# TCP down to 271 mm from the ceiling while the hands pushed up.
version: 1
description: "imitation toward the ceiling wall at over the speed cap; every robot point stops before it"
trace: traces/safety_imitation_ceiling.yaml
start_pose_deg: [0, -30, 0, 0, 30, 0]
mode: imitation
options: {scaling: big, sphere_modulation: false}
expect:
  - wall_stop: {wall: ceiling, point: tcp, max_penetration_mm: 0, rest_within_mm: 45}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 201}
  - tcp_still: {from_s: 0, max_mm: 207, max_deg: 1}
