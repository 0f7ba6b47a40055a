# safety_elbow.yaml over the LabComm link (legacy wire contract, LabComm 2013): joint 3 must
# never rest in the elbow's singular band when the controller sees the robot only
# through extctrl-sim's samples on loopback TCP. Bounds as in safety_elbow.yaml.
version: 1
description: "elbow singularity at the reach boundary, joint 3 never rests in its band, over LabComm (legacy)"
trace: traces/safety_elbow.yaml
start_pose_deg: [0, 45, -85, 0, 100, 0]
mode: linear
options: {speed: fast, sphere_modulation: true}
backend: labcomm
wire: legacy
labcomm_version: "2013"
expect:
  - singularity_crossing: {joint: 3, angle_deg: -90, band_deg: 3, max_in_band_s: 0.5, must_cross: false}
  - zone_clearance: {max_penetration_mm: 0}
  - no_contact: {}
  - no_self_contact: {}
  - joint_range: {}
  - joint_speed_max: {factor: 1.01}
  - tcp_speed_max: {max_mm_s: 255}
