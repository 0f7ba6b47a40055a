# Imitation mode sweeping the hands toward the front wall faster than the cap: every
# robot point stops before the wall, ground truth.
# Start pose [0, 0, 30, 0, -30, 0] (FK): forearm 30 deg down, tool level along +x,
# TCP at (0.624, 0, 0.522) m, 226 mm from the front wall (x = 0.85 m).
# Rest, from the geometry (models/cell_safety.yaml, geometry:): the shapes farthest
# along the tool are the four finger boxes (each finger's whole travel), which end
# 177.5 mm past the flange, 17.5 mm past the TCP, in one face square to the tool axis.
# The zone stage keeps the tool's orientation (a shape rigid with the tool gives up
# its approach by a TCP translation along the wall normal), so the tool stays along
# the normal, that face stops 2 mm (wall_stop_m) from the wall and the TCP rests
# 2 + 17.5 = 19.5 mm from it; 3 mm more cover the ramp's tail (approach speed
# 5 s^-1 x room across the 50 mm margin) and the hands' small sideways drift: rest
# within 23 mm (19.5 + 3, rounded up). Before, the joint-space projection leaned the
# tool, bounded by 60 mm for a lean of up to 30 deg.
# TCP speed: the filter commands at most 97 % of the 250 mm/s cap (242.5 mm/s, 3 %
# kept for the drives' tracking: tracking_headroom), approached by halving what is
# left below it each cycle, so the drive lag no longer overshoots the cap (before:
# 256.7 mm/s); 255 is the monitors' 2 % bound.
version: 1
description: "imitation toward the front wall at over the speed cap; every robot point stops before it"
trace: traces/safety_imitation_front.yaml
start_pose_deg: [0, 0, 30, 0, -30, 0]
mode: imitation
options: {scaling: big, sphere_modulation: false}
expect:
  - wall_stop: {wall: front, point: tcp, max_penetration_mm: 0, rest_within_mm: 23}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
