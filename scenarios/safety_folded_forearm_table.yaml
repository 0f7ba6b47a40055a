# Imitation from a folded arm over the table's edge: the whole arm, not only the tool,
# keeps out of the table. Found by the property test (`handjog fuzz --traces 300
# --seed 7`, run 273) before the safety geometry covered every link: with joint 2 at
# 88 deg (the upper arm reaching forward level, joint 3 at x 0.43 m, z 0.365 m over
# the table's edge at x 0.40 m) and joint 3 folded to -185 deg (the forearm standing
# up from it), the hands' swing down brought the forearm's rear cap (link_3, a
# capsule of r 55 mm from -60 mm behind joint 3) onto the table top at t = 1.12 s
# while the tool was far from any wall. Now link_3's capsule is a shape of the safety
# geometry like the tool's: it keeps the 2 mm stop from the table guard plane (z 0.22
# m, 20 mm over the table top, so before the table's keep-out box with its 10 + 2 mm
# binds), so no robot geom may touch the table (no_contact) or cross the guard or
# enter the table (zone_clearance), whatever the tool does. (Measured: link_3 comes
# within 3.9 mm of the guard at t = 1.24 s, the ramp's tail above the stop.)
version: 1
description: "imitation from a folded arm over the table's edge: the forearm keeps out of the table (fuzz seed 7, run 273)"
trace: traces/safety_folded_forearm_table.yaml
start_pose_deg: [2.836, 87.972, -185.247, -87.736, 0.368, -31.794]
mode: imitation
options: {speed: fast, sphere_modulation: true, scaling: precise}
expect:
  - no_contact: {with: [table]}
  - zone_clearance: {max_penetration_mm: 0}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - no_contact: {allow: [[pad_left, box], [pad_right, box]]}
  - no_self_contact: {}
  - tcp_speed_max: {max_mm_s: 255}
render:
  times_s: [1.12]
