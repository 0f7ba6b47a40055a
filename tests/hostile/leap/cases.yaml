# The Leap side from the command line: `trace record` and `leap-serve` refuse bad
# addresses in one line (exit 2), and a Leap that is not there is the environment
# (exit 3), said as what happened, with no recording left behind. Hostile bytes on
# the wire are in tests/hand/leap_wire_hostile_test.cc (a fake service in process)
# and tests/integration/leap_wire_test.cc (trace record against it).
- name: record_connection_refused
  args: [trace, record, --leap, "ws://127.0.0.1:1/v6.json", -o, "{tmp}/r.jsonl", --connect-wait, "1"]
  exit: 3
  error: "cannot connect to 127.0.0.1:1: connection refused (tried for 1.0 s); nothing recorded"
  absent: ["{tmp}/r.jsonl", "{tmp}/r.jsonl.tmp"]
- name: record_connection_refused_short_address
  args: [trace, record, --leap, "127.0.0.1:1", -o, "{tmp}/r.jsonl", --connect-wait, "0.5"]
  exit: 3
  error: "cannot connect to 127.0.0.1:1: connection refused"
  absent: ["{tmp}/r.jsonl", "{tmp}/r.jsonl.tmp"]
- name: record_wss_refused
  args: [trace, record, --leap, "wss://127.0.0.1:6436/v6.json", -o, "{tmp}/r.jsonl"]
  exit: 2
  error: "bad Leap address 'wss://127.0.0.1:6436/v6.json': only ws:// is supported"
  absent: ["{tmp}/r.jsonl", "{tmp}/r.jsonl.tmp"]
- name: record_port_zero
  args: [trace, record, --leap, "ws://127.0.0.1:0/v6.json", -o, "{tmp}/r.jsonl"]
  exit: 2
  error: "the port must be 1..65535"
  absent: ["{tmp}/r.jsonl", "{tmp}/r.jsonl.tmp"]
- name: record_port_not_a_number
  args: [trace, record, --leap, "ws://127.0.0.1:64x7/v6.json", -o, "{tmp}/r.jsonl"]
  exit: 2
  error: "bad Leap address 'ws://127.0.0.1:64x7/v6.json'"
  absent: ["{tmp}/r.jsonl", "{tmp}/r.jsonl.tmp"]
- name: record_no_host
  args: [trace, record, --leap, "ws://:6437/v6.json", -o, "{tmp}/r.jsonl"]
  exit: 2
  error: "no host"
  absent: ["{tmp}/r.jsonl", "{tmp}/r.jsonl.tmp"]
- name: record_into_proc
  args: [trace, record, --leap, "ws://127.0.0.1:1/v6.json", -o, "/proc/handjog-no/r.jsonl", --connect-wait, "1"]
  exit: 3
  error: "/proc/handjog-no"
- name: leap_serve_binary_recording
  args: [leap-serve, "{root}/tests/hostile/recording/binary_blob_line.jsonl", --port, "0"]
  exit: 2
  error: "binary byte 0x00 at byte 3"
- name: leap_serve_no_frame
  args: [leap-serve, "{root}/tests/hostile/recording/not_json.jsonl", --port, "0"]
  exit: 2
  error: "not_json.jsonl: no frame in the recording"
- name: run_leap_never_reached
  args: [run, --input, "leap:127.0.0.1:1", --duration, "1", --out, "{tmp}/run"]
  exit: 3
  error: "run: no Leap session: cannot connect to 127.0.0.1:1: connection refused"
  stdout: "report:"
