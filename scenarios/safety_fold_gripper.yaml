# Joint jog of joint 5 upward with joint 6 turned 90 deg: the gripper housing folds onto
# the forearm (link_4), a real self-collision of this tool before joint 5's limit.
# The safety geometry slows and stops it with clearance; unfolding stays free.
# Stop, from the geometry (models/cell_safety.yaml, geometry:): joint 6 at 90 deg puts
# the housing box's 120 mm width (tool y) in joint 5's plane of motion. Its flange-side
# edge toward the forearm lies 65 mm along the tool from the wrist centre and 60 mm
# off its axis: R = sqrt(65^2 + 60^2) = 88.5 mm from the wrist centre, 42.7 deg off
# the tool axis. It folds onto the end of link_4's capsule (90 mm behind the wrist
# centre on the forearm axis, r 40 mm), and self-collision stops it 5 mm (stop_m)
# from it, 45 mm from that end point: 45^2 = 88.5^2 + 90^2 - 2 88.5 90 cos a gives
# a = 29.2 deg between the edge and the forearm, so joint 5 stops at
# 180 - 29.2 - 42.7 = 108.1 deg, short of the joint-limit ramp (115 deg less
# 0.10 rad = 109.3 deg). The TCP, 225 mm out on the tool axis, swings from 60 to
# 108.1 deg: a chord of 2 x 225 sin(48.1 / 2 deg) = 183.4 mm. 3 mm more clearance
# cover the ramp's tail (approach speed 8.3 s^-1 x room across the 30 mm band); they
# are reached at joint 5 = 106.1 deg, a chord of 176.2 mm: moved >= 176 mm.
version: 1
description: "folding the gripper into the arm stops before contact"
trace: traces/safety_jog_pos.yaml
start_pose_deg: [0, 0, -40, 0, 60, 90]
mode: joint
joint: 5
options: {speed: fast, sphere_modulation: true}
expect:
  - no_self_contact: {}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - standstill: {from_s: 4.8}
  - moved: {min_mm: 176}
