# safety_wrist_crossing.yaml over the LabComm link (legacy wire contract, LabComm 2006): the
# crossing of joint 5 through 0 must complete the same way when the controller sees the
# robot only through extctrl-sim's samples on loopback TCP.
version: 1
description: "wrist singularity crossing during a linear motion (joint 5 passes through 0), over LabComm (legacy)"
trace: traces/safety_wrist_crossing.yaml
start_pose_deg: [0, 0, -20, 0, 20, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
backend: labcomm
wire: legacy
labcomm_version: "2006"
expect:
  - singularity_crossing: {joint: 5, angle_deg: 0, band_deg: 3, max_in_band_s: 0.5, must_cross: true}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
  - moved: {min_mm: 200}
