# Safety configs (models/cell_safety.yaml): each bad one is refused in one line naming
# the file, line and problem, exit 2, before the arm moves.

- name: wall_normal_zero
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/wall_normal_zero.yaml", --duration, "0.05"]
  exit: 2
  error: "normal"
- name: wall_normal_nan
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/wall_normal_nan.yaml", --duration, "0.05"]
  exit: 2
  error: "normal"
- name: wall_point_two
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/wall_point_two.yaml", --duration, "0.05"]
  exit: 2
  error: "point"
- name: wall_duplicate_name
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/wall_duplicate_name.yaml", --duration, "0.05"]
  exit: 2
  error: "front"
- name: margin_negative
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/margin_negative.yaml", --duration, "0.05"]
  exit: 2
  error: "wall_m"
- name: margin_stop_beyond_band
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/margin_stop_beyond_band.yaml", --duration, "0.05"]
  exit: 2
  error: "wall_stop_m"
- name: speed_zero
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/speed_zero.yaml", --duration, "0.05"]
  exit: 2
  error: "cartesian_mps"
- name: speed_inf
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/speed_inf.yaml", --duration, "0.05"]
  exit: 2
  error: "cartesian_mps"
- name: speed_string
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/speed_string.yaml", --duration, "0.05"]
  exit: 2
  error: "cartesian_mps"
- name: joint_scale_above_one
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/joint_scale_above_one.yaml", --duration, "0.05"]
  exit: 2
  error: "joint_scale"
- name: sigma_negative
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/sigma_negative.yaml", --duration, "0.05"]
  exit: 2
  error: "sigma"
- name: crossing_joint_seven
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/crossing_joint_seven.yaml", --duration, "0.05"]
  exit: 2
  error: "joint"
- name: unknown_top_key
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/unknown_top_key.yaml", --duration, "0.05"]
  exit: 2
  error: "wallz"
- name: unknown_wall_key
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/unknown_wall_key.yaml", --duration, "0.05"]
  exit: 2
  error: "offset"
- name: version_3
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/version_3.yaml", --duration, "0.05"]
  exit: 2
  error: "version"
- name: not_yaml
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/not_yaml.yaml", --duration, "0.05"]
  exit: 2
  error: "safety"
- name: empty
  args: [run, --input, "trace:{root}/traces/demo.yaml", --safety, "{here}/empty.yaml", --duration, "0.05"]
  exit: 2
  error: "safety"
