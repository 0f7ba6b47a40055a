# specular imitation follows a 60 mm circle traced by the hands, with one scroll (right-fist clutch) halfway
# The TCP path (MuJoCo site) between 1.0 and 7.1 s must fit a 60 mm circle in the base
# Y-Z plane within 3 mm and sweep at least 350 deg; while clutched it stands still
# (< 0.1 mm, the dead band's drift bound). The 3 mm is the 2 Hz low-pass filter's doing:
# its time constant (80 ms) at the hands' 94 mm/s makes the path lag 7.5 mm behind the
# hands, so at each start and stop of an arc the path cuts or runs past the curve by about
# 7.5^2 / (2 * 60) = 0.5 mm, and its gain at the circle's 0.25 Hz shrinks the radius by
# 0.5 mm; the 0.1 mm sensor noise and the drives add well under a millimetre. 3 mm (5 %
# of the radius) leaves room for these and fails a wrong radius, shape or plane.
version: 1
description: "specular imitation follows a 60 mm circle traced by the hands, with one scroll (right-fist clutch) halfway"
trace: traces/imitation_circle.yaml
start_pose_deg: [0, 0, 0, 0, 90, 0]
mode: imitation
expect:
  - tcp_circle: {from_s: 1.0, to_s: 7.1, plane: yz, radius_mm: 60, tolerance_mm: 3, min_arc_deg: 350}
  - tcp_still: {from_s: 3.55, to_s: 4.4, max_mm: 0.1}
  - joint_range: {}
  - no_contact: {}
render:
  times_s: [3, 7.2]
