# Hostile .jsonl recordings: each is refused in one line naming the file (and the
# line, where there is one), exit 2, whichever command reads it. A recording's lines
# the Leap parser drops one by one (NaN, absurd, out of order...) are counted, not
# refused; these are files that are no recording at all or that no Leap service
# could have sent.

# the span: checked against kMaxTraceDurationS (3600 s) before anything is sized by it
- name: span_1e6_s_show
  args: [trace, show, "{here}/span_1e6_s.jsonl"]
  exit: 2
  error: "span_1e6_s.jsonl:4: timestamp 1000000000000 us is 1000000.0 s after the first frame's (line 2): a recording spans at most 3600.0 s"
- name: span_1e6_s_run
  args: [run, --input, "trace:{here}/span_1e6_s.jsonl", --duration, "1"]
  exit: 2
  error: "span_1e6_s.jsonl:4: timestamp 1000000000000 us"
- name: span_1e6_s_run_own_duration
  args: [run, --input, "trace:{here}/span_1e6_s.jsonl"]
  exit: 2
  error: "a recording spans at most 3600.0 s"
- name: span_1e6_s_scenario
  args: [scenario, "{here}/span_scenario.yaml", --out, "{tmp}/out"]
  exit: 2
  error: "span_1e6_s.jsonl:4: timestamp 1000000000000 us"
  absent: ["{tmp}/out/span_scenario"]
- name: span_1e6_s_leap_serve
  args: [leap-serve, "{here}/span_1e6_s.jsonl", --port, "0"]
  exit: 2
  error: "span_1e6_s.jsonl:4: timestamp"
- name: span_just_over_the_cap
  args: [trace, show, "{here}/span_just_over.jsonl"]
  exit: 2
  error: "span_just_over.jsonl:3: timestamp 3600010000 us is 3600.01 s after the first frame's (line 2)"
- name: span_negative_to_positive
  args: [trace, show, "{here}/span_negative_to_positive.jsonl"]
  exit: 2
  error: "span_negative_to_positive.jsonl:2: timestamp 9000000000000 us is 18000000.0 s after"

# not a recording of text messages
- name: not_json
  args: [trace, show, "{here}/not_json.jsonl"]
  exit: 2
  error: "not_json.jsonl: no frame in the recording (3 lines dropped; line 1: malformed_json"
- name: binary_blob_line
  args: [trace, show, "{here}/binary_blob_line.jsonl"]
  exit: 2
  error: "binary_blob_line.jsonl:4: binary byte 0x00 at byte 3: a recording holds one text message per line"
- name: binary_blob_line_run
  args: [run, --input, "trace:{here}/binary_blob_line.jsonl", --duration, "1"]
  exit: 2
  error: "binary_blob_line.jsonl:4: binary byte 0x00"
- name: binary_blob_line_leap_serve
  args: [leap-serve, "{here}/binary_blob_line.jsonl", --port, "0"]
  exit: 2
  error: "binary_blob_line.jsonl:4: binary byte 0x00"
- name: nul_in_frame
  args: [trace, show, "{here}/nul_in_frame.jsonl"]
  exit: 2
  error: "nul_in_frame.jsonl:4: binary byte 0x00 at byte 41"
- name: line_10mb
  args: [trace, show, "{tmp}/line_10mb.jsonl"]
  write:
    - path: "{tmp}/line_10mb.jsonl"
      head: "{\"serviceVersion\":\"handjog-leap-serve\",\"version\":6}\n{\"id\":1,\"timestamp\":0,\"hands\":[],\"pointables\":["
      body: "0,"
      repeat: 5242880
      tail: "0]}\n"
  exit: 2
  error: "line_10mb.jsonl:2: a line of 10485810 bytes: longer than any Leap message (at most 1048576)"
- name: line_10mb_run
  args: [run, --input, "trace:{tmp}/line_10mb.jsonl", --duration, "1"]
  write:
    - path: "{tmp}/line_10mb.jsonl"
      head: "{\"serviceVersion\":\"handjog-leap-serve\",\"version\":6}\n{\"id\":1,\"timestamp\":0,\"hands\":[],\"pointables\":["
      body: "0,"
      repeat: 5242880
      tail: "0]}\n"
  exit: 2
  error: "line_10mb.jsonl:2: a line of 10485810 bytes"

# no frame survives the parser
- name: truncated_only_frame
  args: [trace, show, "{here}/truncated_only_frame.jsonl"]
  exit: 2
  error: "truncated_only_frame.jsonl: no frame in the recording (1 line dropped; line 2: malformed_json"
- name: nan_palm
  args: [trace, show, "{here}/nan_palm.jsonl"]
  exit: 2
  error: "nan_palm.jsonl: no frame in the recording (2 lines dropped; line 2: non_finite"
- name: nan_token
  args: [run, --input, "trace:{here}/nan_token.jsonl", --duration, "1"]
  exit: 2
  error: "nan_token.jsonl: no frame in the recording (1 line dropped; line 2: non_finite: a NaN or Infinity token)"
- name: missing_hands
  args: [trace, show, "{here}/missing_hands.jsonl"]
  exit: 2
  error: "missing_hands.jsonl: no frame in the recording (2 lines dropped; line 2: missing_field"
- name: empty
  args: [trace, show, "{here}/empty.jsonl"]
  exit: 2
  error: "empty.jsonl: no frame in the recording"
- name: blank_lines
  args: [run, --input, "trace:{here}/blank_lines.jsonl", --duration, "1"]
  exit: 2
  error: "blank_lines.jsonl: no frame in the recording"
- name: no_frame_only_events
  args: [trace, show, "{here}/no_frame_only_events.jsonl"]
  exit: 2
  error: "no_frame_only_events.jsonl: no frame in the recording"
- name: missing_file
  args: [trace, show, "{here}/no_such_recording.jsonl"]
  exit: 2
  error: "no_such_recording.jsonl"
