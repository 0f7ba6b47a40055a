# `labcomm dump FILE` on hostile bytes, every LabComm version (make_bytes.py writes
# the .bin files): one line on stderr naming the byte offset, exit 2; the two streams
# that are valid must decode (exit 0) and show what they carry.
- name: cut_2014
  args: [labcomm, dump, "{here}/cut_2014.bin"]
  exit: 2
  error: "byte 57: the stream ends inside sample 0x40 'leap2extctrl' (42 bytes of it)"
- name: cut_2013
  args: [labcomm, dump, "{here}/cut_2013.bin"]
  exit: 2
  error: "byte 50: the stream ends inside sample 0x40 'leap2extctrl' (41 bytes of it)"
- name: cut_2006
  args: [labcomm, dump, "{here}/cut_2006.bin"]
  exit: 2
  error: "byte 0: the stream ends inside a declaration (64 bytes of it)"
- name: cut_2014pre_header
  args: [labcomm, dump, "{here}/cut_2014pre_header.bin"]
  exit: 2
  error: "byte 0: the stream ends inside the version header (9 bytes of it)"
- name: version_2014_v9
  args: [labcomm, dump, "{here}/version_2014_v9.bin"]
  exit: 2
  error: "byte 0: unknown LabComm version \"LabComm2014.v9\""
- name: version_2012
  args: [labcomm, dump, "{here}/version_2012.bin"]
  exit: 2
  error: "byte 0: not a LabComm stream (bad LabComm2013 header)"
- name: unknown_tag_2013
  args: [labcomm, dump, "{here}/unknown_tag_2013.bin"]
  exit: 2
  error: "byte 50: unknown tag 0x07 (LabComm 2013 cannot skip it)"
- name: unknown_tag_2006
  args: [labcomm, dump, "{here}/unknown_tag_2006.bin"]
  exit: 2
  error: "byte 74: unknown tag 0x07 (LabComm 2006 cannot skip it)"
- name: length_2pow31_2014
  args: [labcomm, dump, "{here}/length_2pow31_2014.bin"]
  exit: 2
  error: "byte 17: packet of 2147483648 bytes exceeds the cap of 65536"
- name: length_2pow31_2006
  args: [labcomm, dump, "{here}/length_2pow31_2006.bin"]
  exit: 2
  error: "byte 0: string of 2147483648 bytes exceeds the cap of 4096"
- name: length_2pow31_2013
  args: [labcomm, dump, "{here}/length_2pow31_2013.bin"]
  exit: 2
  error: "byte 20: array of 2147483648+ elements exceeds the packet cap"
- name: sample_first_2014
  args: [labcomm, dump, "{here}/sample_first_2014.bin"]
  exit: 2
  error: "byte 17: sample with unknown index 0x40 (never declared)"
- name: sample_first_2006
  args: [labcomm, dump, "{here}/sample_first_2006.bin"]
  exit: 2
  error: "byte 0: not a LabComm stream (starts 00 but is no 2006 declaration)"
- name: self_ref_typedef_2013
  args: [labcomm, dump, "{here}/self_ref_typedef_2013.bin"]
  exit: 2
  error: "byte 12: unknown type code 0x40 in a signature"
- name: self_ref_2014
  args: [labcomm, dump, "{here}/self_ref_2014.bin"]
  exit: 2
  error: "byte 17: unknown type code 0x40 in a signature"
- name: deep_2014
  args: [labcomm, dump, "{here}/deep_2014.bin"]
  exit: 2
  error: "byte 17: signature nested deeper than 16"
- name: deep_2006
  args: [labcomm, dump, "{here}/deep_2006.bin"]
  exit: 2
  error: "byte 0: signature nested deeper than 16"
- name: typedef_2013
  args: [labcomm, dump, "{here}/typedef_2013.bin"]
  exit: 0
  stdout: "0x41 state {p: [1, 2, 3], n: 255}"
- name: typedef_2013_declares
  args: [labcomm, dump, "{here}/typedef_2013.bin"]
  exit: 0
  stdout: "declare 0x40 typedef double pose[3];"
- name: byte_255_2014
  args: [labcomm, dump, "{here}/byte_255_2014.bin"]
  exit: 0
  stdout: "0x40 b 255"
- name: trailing_2014
  args: [labcomm, dump, "{here}/trailing_2014.bin"]
  exit: 2
  error: "byte 57: sample 'leap2extctrl' has 1 trailing bytes"
- name: http
  args: [labcomm, dump, "{here}/http.bin"]
  exit: 2
  error: "byte 0: not a LabComm stream (first byte 0x47)"
- name: empty_file
  args: [labcomm, dump, "{here}/empty.bin"]
  exit: 2
  error: "empty.bin: byte 0: no bytes"
- name: directory
  args: [labcomm, dump, "{here}"]
  exit: 2
  error: "is a directory, not a file holding a LabComm stream"
- name: missing_file
  args: [labcomm, dump, "{tmp}/nothing.bin"]
  exit: 2
  error: "nothing.bin: cannot open the file"
