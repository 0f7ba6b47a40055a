# Scenario files: each bad one is refused in one line naming the file, line and
# problem, exit 2, before anything is simulated or written.

- name: not_yaml
  args: [scenario, "{here}/not_yaml.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "scenario"
  absent: ["{tmp}/out/not_yaml"]
- name: empty
  args: [scenario, "{here}/empty.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "empty"
  absent: ["{tmp}/out/empty"]
- name: unknown_key
  args: [scenario, "{here}/unknown_key.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "speeed"
  absent: ["{tmp}/out/unknown_key"]
- name: version_2
  args: [scenario, "{here}/version_2.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "version"
  absent: ["{tmp}/out/version_2"]
- name: no_expect
  args: [scenario, "{here}/no_expect.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "expect"
  absent: ["{tmp}/out/no_expect"]
- name: expect_empty
  args: [scenario, "{here}/expect_empty.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "expect"
  absent: ["{tmp}/out/expect_empty"]
- name: expect_unknown_kind
  args: [scenario, "{here}/expect_unknown_kind.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "joint_rang"
  absent: ["{tmp}/out/expect_unknown_kind"]
- name: expect_bad_param
  args: [scenario, "{here}/expect_bad_param.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "max_mm_s"
  absent: ["{tmp}/out/expect_bad_param"]
- name: start_pose_nan
  args: [scenario, "{here}/start_pose_nan.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "start_pose_deg"
  absent: ["{tmp}/out/start_pose_nan"]
- name: start_pose_five
  args: [scenario, "{here}/start_pose_five.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "start_pose_deg"
  absent: ["{tmp}/out/start_pose_five"]
- name: start_past_joint_limit
  args: [scenario, "{here}/start_past_joint_limit.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "joint 5"
  absent: ["{tmp}/out/start_past_joint_limit"]
- name: mode_unknown
  args: [scenario, "{here}/mode_unknown.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "warp"
  absent: ["{tmp}/out/mode_unknown"]
- name: duration_nan
  args: [scenario, "{here}/duration_nan.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "duration_s"
  absent: ["{tmp}/out/duration_nan"]
- name: duration_huge
  args: [scenario, "{here}/duration_huge.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "duration_s"
  absent: ["{tmp}/out/duration_huge"]
- name: trace_missing
  args: [scenario, "{here}/trace_missing.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "no_such_trace.yaml"
  absent: ["{tmp}/out/trace_missing"]
- name: cell_missing
  args: [scenario, "{here}/cell_missing.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "no_such_cell.xml"
  absent: ["{tmp}/out/cell_missing"]
- name: render_times_too_many
  args: [scenario, "{here}/render_times_too_many.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "at most 100"
  absent: ["{tmp}/out/render_times_too_many"]
- name: render_time_past_duration
  args: [scenario, "{here}/render_time_past_duration.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "past the scenario's end"
  absent: ["{tmp}/out/render_time_past_duration"]
- name: render_time_past_trace_end
  args: [scenario, "{here}/render_time_past_trace_end.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "past the scenario's end"
  absent: ["{tmp}/out/render_time_past_trace_end"]
- name: render_times_too_close
  args: [scenario, "{here}/render_times_too_close.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "1 ms"
  absent: ["{tmp}/out/render_times_too_close"]
- name: render_times_duplicate
  args: [scenario, "{here}/render_times_duplicate.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "1 ms"
  absent: ["{tmp}/out/render_times_duplicate"]
- name: render_times_descending
  args: [scenario, "{here}/render_times_descending.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "ascending"
  absent: ["{tmp}/out/render_times_descending"]
- name: render_time_negative
  args: [scenario, "{here}/render_time_negative.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "render time"
  absent: ["{tmp}/out/render_time_negative"]
- name: render_camera_unknown
  args: [scenario, "{here}/render_camera_unknown.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "nowhere"
  absent: ["{tmp}/out/render_camera_unknown"]
- name: render_width_huge
  args: [scenario, "{here}/render_width_huge.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "width"
  absent: ["{tmp}/out/render_width_huge"]
- name: out_empty
  args: [scenario, "{root}/scenarios/demo.yaml", --out, ""]
  exit: 2
  error: "--out: the output directory name is empty"
- name: out_is_a_file
  args: [scenario, "{root}/scenarios/demo.yaml", --out, "{here}/cases.yaml"]
  exit: 2
  error: "exists and is not a directory"
- name: out_unwritable
  args: [scenario, "{root}/scenarios/demo.yaml", --out, "/proc/handjog-no/out"]
  exit: 3
  error: "/proc/handjog-no/out"
- name: video_without_render
  args: [scenario, "{root}/scenarios/demo.yaml", --no-render, --video, --out, "{tmp}/out"]
  exit: 2
  error: "--video cannot be combined with --no-render"
- name: no_files
  args: [scenario]
  exit: 2
  error: "no scenario file given"
- name: filter_matches_nothing
  args: [scenario, "{root}/scenarios/demo.yaml", --filter, "wall_*", --out, "{tmp}/out"]
  exit: 2
  error: "--filter 'wall_*' matches none of the 1 scenarios (demo)"
  absent: ["{tmp}/out/demo"]
- name: jobs_negative
  args: [scenario, "{root}/scenarios/demo.yaml", --jobs, "-1", --out, "{tmp}/out"]
  exit: 2
  error: "--jobs"
- name: run_id_with_slash
  args: [scenario, "{root}/scenarios/demo.yaml", --run-id, "../x", --out, "{tmp}/out"]
  exit: 2
  error: "holds a character other than"
- name: junit_is_a_directory
  args: [scenario, "{root}/scenarios/demo.yaml", --junit, "{tmp}", --out, "{tmp}/out"]
  exit: 2
  error: "is a directory, not a file"
- name: one_bad_of_two_runs_none
  args: [scenario, "{root}/scenarios/demo.yaml", "{here}/unknown_key.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "speeed"
  absent: ["{tmp}/out/demo"]
