# Imitation mode sweeping the hands toward the front wall faster than the cap: every
# robot point stops before the wall, ground truth.
# Rest: the fingertip spheres (r 13 mm, 17.5 mm beyond the TCP on the tool axis)
# lead with the tool forward and stop 2 mm from the wall: the TCP rests about
# 2 + 13 + 17.5 = 32.5 mm from it. The zone stage keeps the tool's orientation (a
# sphere rigid with the tool gives up its approach by a TCP translation along the
# wall normal), so the tool stays along the normal; 3 mm more cover the ramp's tail
# (approach speed 5 s^-1 x room across the 50 mm margin): rest within 36 mm
# (32.5 + 3, rounded up). Before, the joint-space projection leaned the tool and the
# TCP rested at 35 mm, bounded by 60 mm for a lean of up to 30 deg.
# TCP speed: the cap is approached by halving the headroom each cycle, so the drive
# lag no longer overshoots it (before: 256.7 mm/s); 255 is the monitors' 2 % bound.
version: 1
description: "imitation toward the front wall at over the speed cap; every robot point stops before it"
trace: traces/safety_imitation_front.yaml
start_pose_deg: [0, 0, 30, 0, -30, 0]
mode: imitation
options: {scaling: big, sphere_modulation: false}
expect:
  - wall_stop: {wall: front, point: tcp, max_penetration_mm: 0, rest_within_mm: 36}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
