# Imitation mode sweeping the hands toward the ceiling wall faster than the cap: every
# robot point stops before the wall, ground truth, and the TCP stays there while the
# hands keep pushing up.
# Start pose [0, -20, -5, 0, 25, 0] (as safety_wall_ceiling): upper arm 20 deg back,
# forearm 25 deg up, tool level; FK: TCP at z 0.851 m, 249 mm below the ceiling
# (z 1.10 m), the wrist centre level with it.
# Rest distance, from the geometry: the zone stage keeps the tool's orientation (a
# sphere rigid with the tool gives up its approach by a TCP translation along the
# wall normal), so the tool stays level and the TCP, the wrist centre and the
# gripper housing's centre (on the tool axis 105 mm past the wrist centre) are all
# equally far from the ceiling. The housing (radius 80 mm) leads the wrist sphere
# (60 mm), and the zone ramp stops it 2 mm (wall_stop_m) from the wall: the TCP rests
# 2 + 80 = 82 mm from the ceiling; 3 mm more cover the ramp's tail (approach speed
# 5 s^-1 x room across the 50 mm margin): rest within 85 mm. So the TCP must rise
# at least 249 - 85 = 164 mm: moved >= 160 mm, and never gets farther than
# 249 - 82 = 167 mm from its start (3 mm more for the drives' tracking: 170 mm; a
# TCP driven down, away from the ceiling, fails this too). The hands only push up,
# so the tool must not turn: 1 deg covers the hands' small rotations.
# Before the fix the joint-space projection turned the tool 43 deg and drove the
# TCP down to 271 mm from the ceiling while the hands pushed up.
version: 1
description: "imitation toward the ceiling wall at over the speed cap; every robot point stops before it"
trace: traces/safety_imitation_ceiling.yaml
start_pose_deg: [0, -20, -5, 0, 25, 0]
mode: imitation
options: {scaling: big, sphere_modulation: false}
expect:
  - wall_stop: {wall: ceiling, point: tcp, max_penetration_mm: 0, rest_within_mm: 85}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 160}
  - tcp_still: {from_s: 0, max_mm: 170, max_deg: 1}
