# The teach library's actions (issue 16): every command on a hostile action file or
# library answers with one line and exit 2 (3 for an environment that fails), and
# leaves the library byte-identical. lib/ holds one file per way an action can be
# hostile, next to pick.json (valid: 200 samples holding the home pose).

# --- item 1: play validates first (the tester's three files) ---
- name: play_joint_out_of_range
  args: [actions, --library, "{tmp}/lib", play, far, --out, "{tmp}/out"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "far.json: not played: sample 1 (t=0.00000 s): joint 2 at 5 rad is outside its limits"
  absent: ["{tmp}/out"]
  unchanged: ["{tmp}/lib"]
- name: play_joint_too_fast
  args: [actions, --library, "{tmp}/lib", play, fast, --out, "{tmp}/out"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "fast.json: not played: sample 2 (t=0.00400 s): joint 2 speed 1250 rad/s is over its limit"
  absent: ["{tmp}/out"]
  unchanged: ["{tmp}/lib"]
- name: play_huge_number
  args: [actions, --library, "{tmp}/lib", play, huge]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "huge.json: not played: sample 1 (t=0.00000 s): joint 2 at 1e+308 rad is outside its limits"
  unchanged: ["{tmp}/lib"]
- name: build_refuses_the_same_content
  args: [actions, --library, "{tmp}/lib", build, copy, "pick,far"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "far.json: not usable in a build: sample 1 (t=0.00000 s): joint 2 at 5 rad"
  absent: ["{tmp}/lib/copy.json"]
  unchanged: ["{tmp}/lib"]
- name: segment_refuses_the_same_content
  args: [actions, --library, "{tmp}/lib", segment, fast]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "fast.json: not segmented: sample 2"
  unchanged: ["{tmp}/lib"]

# --- item 2: a start pose outside the joints' ranges ---
- name: play_start_wrist_past_its_range
  args: [actions, --library, "{tmp}/lib", play, pick, --from-deg, "0", "0", "0", "0", "150", "0"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "--from-deg: joint 5 at 150.0 deg is outside its range [-115.0, 115.0] by 35.0 deg"
  unchanged: ["{tmp}/lib"]
- name: play_start_outside_the_robot_models_range
  # inside the twin's +-115 deg, outside this robot model's +-100 deg
  args: [actions, --library, "{tmp}/lib", --robot, "{here}/narrow_wrist.urdf", play, pick,
         --from-deg, "0", "0", "0", "0", "105", "0"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "--from-deg: joint 5 at 105.0 deg is outside its range [-100.0, 100.0] by 5.0 deg"
  unchanged: ["{tmp}/lib"]
- name: play_start_nan
  args: [actions, --library, "{tmp}/lib", play, pick, --from-deg, "0", "0", nan, "0", "90", "0"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "--from-deg"
  unchanged: ["{tmp}/lib"]
- name: play_start_900_deg
  args: [actions, --library, "{tmp}/lib", play, pick, --from-deg, "0", "0", "0", "0", "900", "0"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "--from-deg"
  unchanged: ["{tmp}/lib"]

# --- item 3: the cap, the library that must exist, unknown keys ---
- name: build_over_the_cap
  # pick is 0.796 s: a thousand of them are 13 minutes
  args: [actions, --library, "{tmp}/lib", build, big, "pick*1000"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "over the cap of one action (600 s and 150001 samples)"
  absent: ["{tmp}/lib/big.json"]
  unchanged: ["{tmp}/lib"]
- name: build_rest_over_the_cap
  args: [actions, --library, "{tmp}/lib", build, big, "pick,rest:601"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "a rest needs seconds in (0, 600]"
  unchanged: ["{tmp}/lib"]
- name: show_header_over_the_cap
  args: [actions, --library, "{tmp}/lib", show, over_cap]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "over_cap.json: the action is 12240.0 s and 3060001 samples, over the cap of one action"
  unchanged: ["{tmp}/lib"]
- name: list_a_library_that_does_not_exist
  args: [actions, --library, "{tmp}/nolib", list]
  exit: 2
  error: "nolib: no such action library (folder)"
  absent: ["{tmp}/nolib"]
- name: list_the_default_library_that_does_not_exist
  args: [actions, list]
  exit: 2
  error: "actions/lab_cell: no such action library (folder)"
  absent: ["{tmp}/actions"]
- name: library_is_a_file
  args: [actions, --library, "{tmp}/lib/pick.json", list]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "pick.json: is not a folder, so not an action library"
  unchanged: ["{tmp}/lib"]
- name: build_into_a_library_that_does_not_exist
  args: [actions, --library, "{tmp}/nolib", build, x, pick]
  exit: 2
  error: "nolib: no such action library (folder)"
  absent: ["{tmp}/nolib"]
- name: show_unknown_key
  args: [actions, --library, "{tmp}/lib", show, unknown_key]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "unknown_key.json: unknown key 'foo' (valid: format, version, name, created, source, robot_hash, cell, period_s, sample_count, duration_s, samples)"
  unchanged: ["{tmp}/lib"]
- name: list_reads_headers_not_samples
  # garbage_samples.json has a valid header and samples that are not JSON: listed
  # from its header; the old format (no counts in the header) is still listed
  args: [actions, --library, "{tmp}/lib", list]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 0
  stdout: "garbage_samples                             0.796 s     200 samples"
  unchanged: ["{tmp}/lib"]
- name: list_the_format_without_counts
  args: [actions, --library, "{tmp}/lib", list]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 0
  stdout: "old_format                                  0.096 s      25 samples"
  unchanged: ["{tmp}/lib"]
- name: show_garbage_samples
  args: [actions, --library, "{tmp}/lib", show, garbage_samples]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "garbage_samples.json: not valid JSON"
  unchanged: ["{tmp}/lib"]

# --- the other ways an action file can be hostile ---
- name: show_not_json
  args: [actions, --library, "{tmp}/lib", show, not_json]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "not_json.json: not valid JSON"
  unchanged: ["{tmp}/lib"]
- name: show_truncated
  args: [actions, --library, "{tmp}/lib", show, truncated]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "truncated.json: not valid JSON"
  unchanged: ["{tmp}/lib"]
- name: play_truncated
  args: [actions, --library, "{tmp}/lib", play, truncated, --out, "{tmp}/out"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "truncated.json: not valid JSON"
  absent: ["{tmp}/out"]
  unchanged: ["{tmp}/lib"]
- name: show_wrong_type
  args: [actions, --library, "{tmp}/lib", show, wrong_type]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "wrong_type.json: \"period_s\" has the wrong type"
  unchanged: ["{tmp}/lib"]
- name: show_nan_in_a_sample
  args: [actions, --library, "{tmp}/lib", show, nan_sample]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "nan_sample.json: not valid JSON"
  unchanged: ["{tmp}/lib"]
- name: show_string_in_a_sample
  args: [actions, --library, "{tmp}/lib", show, string_sample]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "string_sample.json: sample 2 has a non-number"
  unchanged: ["{tmp}/lib"]
- name: show_number_beyond_double
  args: [actions, --library, "{tmp}/lib", show, overflow]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "overflow.json: not valid JSON ([json.exception.out_of_range.406] number overflow parsing '1e400')"
  unchanged: ["{tmp}/lib"]
- name: show_wrong_joint_count
  args: [actions, --library, "{tmp}/lib", show, five_joints]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "five_joints.json: sample 2 is not 14 numbers [t, q1..q6, qd1..qd6, gripper]"
  unchanged: ["{tmp}/lib"]
- name: show_times_not_monotonic
  args: [actions, --library, "{tmp}/lib", show, backwards]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "backwards.json: sample 2: t is not 1 * period_s"
  unchanged: ["{tmp}/lib"]
- name: show_empty_samples
  args: [actions, --library, "{tmp}/lib", show, empty]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "empty.json: \"samples\" is empty"
  unchanged: ["{tmp}/lib"]
- name: show_count_not_the_samples
  args: [actions, --library, "{tmp}/lib", show, count_mismatch]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "count_mismatch.json: \"sample_count\" is 4 but the file has 3 samples"
  unchanged: ["{tmp}/lib"]
- name: show_not_an_object
  args: [actions, --library, "{tmp}/lib", show, top_array]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "top_array.json: not a JSON object"
  unchanged: ["{tmp}/lib"]
- name: show_version_two
  args: [actions, --library, "{tmp}/lib", show, version_two]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "version_two.json: unsupported version 2 (this build reads 1)"
  unchanged: ["{tmp}/lib"]
- name: show_gripper_out_of_range
  args: [actions, --library, "{tmp}/lib", show, gripper]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "gripper.json: sample 2: gripper outside 0..1"
  unchanged: ["{tmp}/lib"]

# --- names: '/' and '..' never leave the library ---
- name: rename_to_a_slash
  args: [actions, --library, "{tmp}/lib", rename, pick, "a/b"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "action name \"a/b\" has a character outside [A-Za-z0-9_.-]"
  unchanged: ["{tmp}/lib"]
- name: rename_to_dot_dot
  args: [actions, --library, "{tmp}/lib", rename, pick, "../pick"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "action name \"../pick\" starts with a dot"
  absent: ["{tmp}/pick.json"]
  unchanged: ["{tmp}/lib"]
- name: rename_from_dot_dot
  args: [actions, --library, "{tmp}/lib", rename, "../lib/pick", stolen]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "action name \"../lib/pick\" starts with a dot"
  unchanged: ["{tmp}/lib"]
- name: build_named_dot_dot
  args: [actions, --library, "{tmp}/lib", build, "../evil", pick]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "action name \"../evil\" starts with a dot"
  absent: ["{tmp}/evil.json"]
  unchanged: ["{tmp}/lib"]
- name: build_spec_with_a_slash
  args: [actions, --library, "{tmp}/lib", build, ok, "pick,sub/pick"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "build spec \"pick,sub/pick\": item 2 \"sub/pick\": the name has a character outside"
  unchanged: ["{tmp}/lib"]
- name: delete_dot_dot
  args: [actions, --library, "{tmp}/lib", delete, "../lib/pick"]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "action name \"../lib/pick\" starts with a dot"
  unchanged: ["{tmp}/lib"]
- name: rename_onto_an_existing_action
  args: [actions, --library, "{tmp}/lib", rename, far, pick]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "an action named \"pick\" already exists"
  unchanged: ["{tmp}/lib"]
- name: play_an_action_that_is_not_there
  args: [actions, --library, "{tmp}/lib", play, nope]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 2
  error: "no action named \"nope\""
  unchanged: ["{tmp}/lib"]

# --- the environment ---
- name: play_out_cannot_be_written
  args: [actions, --library, "{tmp}/lib", play, pick, --out, /proc/handjog-no/out]
  copy: {"{here}/lib": "{tmp}/lib"}
  exit: 3
  error: "/proc/handjog-no/out: cannot create the output directory"
  unchanged: ["{tmp}/lib"]
