# The command line: a mistyped command, and for every subcommand its flags out of range,
# not numbers, NaN or inf, or an output that cannot be. One line on stderr, exit 2 (3 for
# an output folder the machine cannot write), and nothing run or written.
- name: unknown_command
  args: [scenarioo, scenarios/demo.yaml]
  exit: 2
  error: "unknown command 'scenarioo'"
- name: no_command
  args: []
  exit: 2
  error: "subcommand"
- name: unknown_flag
  args: [scenario, --speeed, "{root}/scenarios/demo.yaml"]
  exit: 2
  error: "--speeed"
# run
- name: run_no_input
  args: [run]
  exit: 2
  error: "--input is required"
- name: run_input_bogus
  args: [run, --input, "camera:0"]
  exit: 2
  error: "--input"
- name: run_duration_nan
  args: [run, --input, "trace:{root}/traces/demo.yaml", --duration, nan]
  exit: 2
  error: "--duration: 'nan' is not a finite number"
- name: run_duration_negative
  args: [run, --input, "trace:{root}/traces/demo.yaml", --duration, "-1"]
  exit: 2
  error: "--duration: -1 is outside [0, 86400]"
- name: run_joint_seven
  args: [run, --input, "trace:{root}/traces/demo.yaml", --mode, joint, --joint, "7"]
  exit: 2
  error: "--joint"
- name: run_mode_bogus
  args: [run, --input, "trace:{root}/traces/demo.yaml", --mode, warp]
  exit: 2
  error: "--mode 'warp'"
- name: run_backend_bogus
  args: [run, --input, "trace:{root}/traces/demo.yaml", --backend, ethercat]
  exit: 2
  error: "unknown backend"
- name: run_backend_egm_no_port
  args: [run, --input, "trace:{root}/traces/demo.yaml", --backend, "egm:"]
  exit: 2
  error: "--backend: 'egm:' needs a port"
- name: run_backend_egm_port_too_large
  args: [run, --input, "trace:{root}/traces/demo.yaml", --backend, "egm:70000"]
  exit: 2
  error: "'70000' is not a port (0..65535)"
- name: run_backend_egm_port_not_a_number
  args: [run, --input, "trace:{root}/traces/demo.yaml", --backend, "egm:robot"]
  exit: 2
  error: "'robot' is not a port"
- name: run_backend_egm_host_not_ipv4
  args: [run, --input, "trace:{root}/traces/demo.yaml", --backend, "egm:controller.lab:6510"]
  exit: 2
  error: "'controller.lab' is not an IPv4 address"
- name: run_backend_egm_empty_host
  args: [run, --input, "trace:{root}/traces/demo.yaml", --backend, "egm::6510"]
  exit: 2
  error: "empty host"
- name: run_egm_timeout_zero
  args: [run, --input, "trace:{root}/traces/demo.yaml", --backend, egm, --egm-timeout, "0"]
  exit: 2
  error: "--egm-timeout: 0 is outside [0.008, 5]"
- name: run_egm_timeout_nan
  args: [run, --input, "trace:{root}/traces/demo.yaml", --backend, egm, --egm-timeout, nan]
  exit: 2
  error: "--egm-timeout: 'nan' is not a finite number"
- name: run_egm_robot_not_ipv4
  args: [run, --input, "trace:{root}/traces/demo.yaml", --backend, egm, --egm-robot, "controller.lab"]
  exit: 2
  error: "--egm-robot: 'controller.lab' is not an IPv4 address"
- name: run_egm_robot_port_too_large
  args: [run, --input, "trace:{root}/traces/demo.yaml", --backend, egm, --egm-robot, "192.168.125.1:70000"]
  exit: 2
  error: "--egm-robot: '70000' is not a port (0..65535)"
- name: run_egm_robot_without_egm
  args: [run, --input, "trace:{root}/traces/demo.yaml", --egm-robot, "192.168.125.1"]
  exit: 2
  error: "--egm-robot: only with --backend egm"
- name: run_out_unwritable_before_the_session
  args: [run, --input, "trace:{root}/traces/demo.yaml", --duration, "0.5", --out, "/proc/handjog-no/run"]
  exit: 3
  error: "/proc/handjog-no/run"
- name: run_out_is_a_file
  args: [run, --input, "trace:{root}/traces/demo.yaml", --out, "{root}/README.md"]
  exit: 2
  error: "exists and is not a directory"
# trace
- name: trace_no_subcommand
  args: [trace]
  exit: 2
  error: "subcommand"
- name: trace_record_connect_wait_nan
  args: [trace, record, -o, "{tmp}/r.jsonl", --connect-wait, nan]
  exit: 2
  error: "--connect-wait: 'nan' is not a finite number"
  absent: ["{tmp}/r.jsonl"]
- name: trace_record_connect_wait_inf
  args: [trace, record, -o, "{tmp}/r.jsonl", --connect-wait, inf]
  exit: 2
  error: "--connect-wait: 'inf' is not a finite number"
  absent: ["{tmp}/r.jsonl"]
- name: trace_record_duration_zero
  args: [trace, record, -o, "{tmp}/r.jsonl", --duration, "0"]
  exit: 2
  error: "--duration: 0 is outside (0, 3600]"
  absent: ["{tmp}/r.jsonl"]
- name: trace_record_output_is_a_directory
  args: [trace, record, -o, "{tmp}"]
  exit: 2
  error: "is a directory, not a file"
# extctrl-sim
- name: extctrl_period_nan
  args: [extctrl-sim, --listen, "0", --period-s, nan]
  exit: 2
  error: "--period-s: 'nan' is not a finite number"
- name: extctrl_period_zero
  args: [extctrl-sim, --listen, "0", --period-s, "0"]
  exit: 2
  error: "--period-s: 0 is outside [0.001, 0.1]"
- name: extctrl_start_pose_inf
  args: [extctrl-sim, --listen, "0", --start-pose-deg, "0,0,inf,0,90,0"]
  exit: 2
  error: "--start-pose-deg: 'inf' is not a finite number"
# egm-sim
- name: egm_sim_no_connect
  args: [egm-sim]
  exit: 2
  error: "--connect is required"
- name: egm_sim_connect_bogus
  args: [egm-sim, --connect, "127.0.0.1:99999"]
  exit: 2
  error: "--connect"
- name: egm_sim_timeout_nan
  args: [egm-sim, --connect, "127.0.0.1:6510", --timeout, nan]
  exit: 2
  error: "--timeout: 'nan' is not a finite number"
- name: egm_sim_timeout_negative
  args: [egm-sim, --connect, "127.0.0.1:6510", --timeout, "-1"]
  exit: 2
  error: "--timeout: -1 is outside [0, 3600]"
- name: egm_sim_lp_above_nyquist
  args: [egm-sim, --connect, "127.0.0.1:6510", --lp-hz, "200"]
  exit: 2
  error: "--lp-hz: 200 Hz is not below half the EGM cycle's rate (125 Hz)"
- name: egm_sim_start_pose_short
  args: [egm-sim, --connect, "127.0.0.1:6510", --start-pose-deg, "0,0,0"]
  exit: 2
  error: "--start-pose-deg: needs 6 joint angles in degrees"
# leap-serve
- name: leap_serve_port_too_big
  args: [leap-serve, "{root}/traces/demo.yaml", --port, "70000"]
  exit: 2
  error: "--port"
# actions
- name: actions_play_scale_zero
  args: [actions, play, anything, --scale, "0"]
  exit: 2
  error: "--scale: 0 is outside (0, 4]"
- name: actions_play_from_deg_nan
  args: [actions, play, anything, --from-deg, "0", "0", nan, "0", "90", "0"]
  exit: 2
  error: "--from-deg: 'nan' is not a finite number"
- name: actions_play_from_deg_900
  args: [actions, play, anything, --from-deg, "0", "0", "0", "0", "900", "0"]
  exit: 2
  error: "--from-deg: 900 is outside [-360, 360]"
- name: actions_segment_pause_nan
  args: [actions, segment, anything, --pause-speed, nan]
  exit: 2
  error: "--pause-speed: 'nan' is not a finite number"
# view
- name: view_speed_nan
  args: [view, "{root}/scenarios/demo.yaml", --speed, nan]
  exit: 2
  error: "--speed: 'nan' is not a finite number"
- name: view_width_tiny
  args: [view, "{root}/scenarios/demo.yaml", --width, "10"]
  exit: 2
  error: "--width"
# bench
- name: bench_cycles_zero
  args: [bench, --cycles, "0"]
  exit: 2
  error: "--cycles"
- name: bench_only_bogus
  args: [bench, --only, everything]
  exit: 2
  error: "--only"
- name: bench_json_is_a_directory
  args: [bench, --json, "{tmp}"]
  exit: 2
  error: "is a directory, not a file"
- name: bench_help_lists_json
  args: [bench, --help]
  exit: 0
  stdout: "--json"
# fuzz
- name: fuzz_traces_zero
  args: [fuzz, --traces, "0", --out, "{tmp}/f"]
  exit: 2
  error: "--traces"
  absent: ["{tmp}/f"]
- name: fuzz_duration_nan
  args: [fuzz, --duration, nan, --out, "{tmp}/f"]
  exit: 2
  error: "--duration: 'nan' is not a finite number"
  absent: ["{tmp}/f"]
- name: fuzz_jobs_negative
  args: [fuzz, --jobs, "-1", --out, "{tmp}/f"]
  exit: 2
  error: "--jobs"
  absent: ["{tmp}/f"]
- name: fuzz_out_empty
  args: [fuzz, --out, ""]
  exit: 2
  error: "--out: the output directory name is empty"
- name: fuzz_shard_zero
  args: [fuzz, --shard, "0/3", --out, "{tmp}/f"]
  exit: 2
  error: "--shard: '0/3': K must be in 1..3"
  absent: ["{tmp}/f"]
- name: fuzz_shard_past_its_count
  args: [fuzz, --shard, "4/3", --out, "{tmp}/f"]
  exit: 2
  error: "--shard: '4/3': K must be in 1..3"
  absent: ["{tmp}/f"]
- name: fuzz_shard_not_k_of_n
  args: [fuzz, --shard, "2", --out, "{tmp}/f"]
  exit: 2
  error: "--shard: '2' is not K/N (shard K of N, e.g. 2/8)"
  absent: ["{tmp}/f"]
- name: fuzz_shard_more_than_traces
  args: [fuzz, --traces, "2", --shard, "1/3", --out, "{tmp}/f"]
  exit: 2
  error: "--shard 1/3: more shards than the campaign's 2 traces"
  absent: ["{tmp}/f"]
- name: fuzz_merge_no_out
  args: [fuzz, merge, "{here}"]
  exit: 2
  error: "--out is required"
- name: fuzz_merge_not_an_output
  args: [fuzz, merge, "{here}", --out, "{tmp}/m"]
  exit: 2
  error: "fuzz.json: no such file (not a fuzz output folder)"
  absent: ["{tmp}/m"]
- name: fuzz_options_before_merge
  args: [fuzz, --traces, "5", merge, "{here}", --out, "{tmp}/m"]
  exit: 2
  error: "fuzz merge: --traces is an option of fuzz, not of fuzz merge"
  absent: ["{tmp}/m"]
# labcomm
- name: labcomm_no_subcommand
  args: [labcomm]
  exit: 2
  error: "subcommand"
- name: labcomm_bench_samples_zero
  args: [labcomm, bench, --samples, "0"]
  exit: 2
  error: "--samples"
- name: labcomm_dump_file_and_listen
  args: [labcomm, dump, "{here}/cases.yaml", --listen, "0"]
  exit: 2
  error: "excludes"
