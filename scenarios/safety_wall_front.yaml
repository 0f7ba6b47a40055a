# full-speed linear jog into the front wall (tool forward: the fingertips lead); every robot point stops before it
# Rest: the fingertip spheres (r 13 mm, 17.5 mm beyond the TCP on the tool axis)
# lead with the tool forward and stop 2 mm from the wall; the zone stage keeps the
# tool's orientation (a sphere rigid with the tool gives up its approach by a TCP
# translation along the wall normal), so the TCP rests 2 + 13 + 17.5 = 32.5 mm from
# it; 3 mm more cover the ramp's tail (approach speed 5 s^-1 x room across the 50 mm
# margin): rest within 36 mm (32.5 + 3, rounded up; it was 60 mm while the tool
# leaned, measured 33.9 mm).
version: 1
description: "full-speed linear jog into the front wall (tool forward: the fingertips lead); every robot point stops before it"
trace: traces/safety_wall_front.yaml
start_pose_deg: [0, 0, 30, 0, -30, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
expect:
  - wall_stop: {wall: front, point: tcp, max_penetration_mm: 0, rest_within_mm: 36}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 40}
