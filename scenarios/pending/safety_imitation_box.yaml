# Imitation mode sweeping the hands down onto the cube on the table faster than the
# cap (the safety_imitation_table trace), the tool straight above the cube: the
# keep-out box should stop the fingertips before the table wall does.
# PENDING (defect, see README.md): the hands ask for pure -z, but the zone stage's
# joint-space projection slides the arm off the cube: the TCP ends 145 mm farther
# out (x 0.543 -> 0.688 m) with the tool leaning 38 deg, and stops at the table wall
# instead (29.9 mm). Nothing is touched, so the expectations below still pass; the
# rest bound needs a lower limit (TCP >= 72.5 - 7.5 mm above the wall) that
# wall_stop cannot express yet.
# Rest, from the geometry: the cube's keep-out box tops out at z = 0.25 m; a sphere
# keeps box_clearance 10 mm + the 2 mm stop from it, so the closed-fingertip sphere
# (r 13 mm, on the tool axis 17.5 mm past the TCP, straight above the cube) rests
# with its centre at 0.275 m and the TCP at 0.2925 m, 72.5 mm above the table wall
# (z = 0.22 m); 80 mm bounds it (7.5 mm for the ramp's tail and a lean of the tool).
# Start: TCP 0.475 m high, 0.543 m out (FK), over the cube (x 0.525-0.575 m), so
# it must come down at least 475 - 292.5 - 7.5 = 175 mm: moved >= 150 mm.
version: 1
description: "imitation down onto the cube at over the speed cap; the keep-out box stops the fingertips"
trace: traces/safety_imitation_table.yaml
start_pose_deg: [0, 15, -15, 0, 90, 0]
mode: imitation
options: {scaling: big, sphere_modulation: false}
expect:
  - wall_stop: {wall: table, max_penetration_mm: 0, rest_within_mm: 80}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {with: [box, table]}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 150}
