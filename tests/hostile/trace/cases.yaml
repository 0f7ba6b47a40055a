# Scripted hand traces (traces/*.yaml) and `trace expand`'s flags: each bad trace is
# refused in one line naming the file, line and problem, exit 2, with nothing written.

- name: duration_huge
  args: [trace, expand, "{here}/duration_huge.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "is longer than the 3600.0 s a trace may last"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: duration_nan
  args: [trace, expand, "{here}/duration_nan.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "duration_s must be a number"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: duration_negative
  args: [trace, expand, "{here}/duration_negative.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "duration_s must be > 0"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: duration_string
  args: [trace, expand, "{here}/duration_string.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "duration_s must be a number, not 'three'"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: empty
  args: [trace, expand, "{here}/empty.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "not nothing"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: keyframe_backwards
  args: [trace, expand, "{here}/keyframe_backwards.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "is not after the previous keyframe"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: keyframe_nan
  args: [trace, expand, "{here}/keyframe_nan.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "palm_mm[0] must be a number"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: keyframe_past_end
  args: [trace, expand, "{here}/keyframe_past_end.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "is outside the trace's [0, 2.0]"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: no_version
  args: [trace, expand, "{here}/no_version.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "needs 'version'"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: noise_negative
  args: [trace, expand, "{here}/noise_negative.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "position_mm must be >= 0"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: not_yaml
  args: [trace, expand, "{here}/not_yaml.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "YAML syntax error"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: palm_huge
  args: [trace, expand, "{here}/palm_huge.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "is outside +-2000.0 mm"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: palm_two_values
  args: [trace, expand, "{here}/palm_two_values.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "list of 3 numbers"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: rate_zero
  args: [trace, expand, "{here}/rate_zero.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "rate_hz must be > 0"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: third_hand
  args: [trace, expand, "{here}/third_hand.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "unknown key 'middle'"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: unknown_key
  args: [trace, expand, "{here}/unknown_key.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "unknown key 'durration'"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: version_9
  args: [trace, expand, "{here}/version_9.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "version must be 1"
  absent: ["{tmp}/out.jsonl", "{tmp}/out.jsonl.tmp"]
- name: rate_flag_zero
  args: [trace, expand, "{root}/traces/demo.yaml", -o, "{tmp}/out.jsonl", --rate, "0"]
  exit: 2
  error: "--rate: 0 is outside"
  absent: ["{tmp}/out.jsonl"]
- name: rate_flag_negative
  args: [trace, expand, "{root}/traces/demo.yaml", -o, "{tmp}/out.jsonl", --rate, "-5"]
  exit: 2
  error: "--rate: -5 is outside"
  absent: ["{tmp}/out.jsonl"]
- name: rate_flag_nan
  args: [trace, expand, "{root}/traces/demo.yaml", -o, "{tmp}/out.jsonl", --rate, "nan"]
  exit: 2
  error: "--rate: 'nan' is not a finite number"
  absent: ["{tmp}/out.jsonl"]
- name: rate_flag_inf
  args: [trace, expand, "{root}/traces/demo.yaml", -o, "{tmp}/out.jsonl", --rate, "inf"]
  exit: 2
  error: "--rate: 'inf' is not a finite number"
  absent: ["{tmp}/out.jsonl"]
- name: rate_flag_text
  args: [trace, expand, "{root}/traces/demo.yaml", -o, "{tmp}/out.jsonl", --rate, "fast"]
  exit: 2
  error: "--rate: 'fast' is not a number"
  absent: ["{tmp}/out.jsonl"]
- name: output_is_a_directory
  args: [trace, expand, "{root}/traces/demo.yaml", -o, "{tmp}"]
  exit: 2
  error: "is a directory, not a file"
  absent: ["{tmp}.tmp"]
- name: output_unwritable
  args: [trace, expand, "{root}/traces/demo.yaml", -o, "/proc/handjog-no/out.jsonl"]
  exit: 3
  error: "/proc/handjog-no"
- name: missing_file
  args: [trace, expand, "{tmp}/nothing.yaml", -o, "{tmp}/out.jsonl"]
  exit: 2
  error: "nothing.yaml"
  absent: ["{tmp}/out.jsonl"]
- name: directory_as_trace
  args: [trace, show, "{here}"]
  exit: 2
  error: "trace"
