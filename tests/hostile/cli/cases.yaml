# The command line: every subcommand refuses a bad flag in one line, exit 2.
- name: unknown_command
  args: [scenarioo, scenarios/demo.yaml]
  exit: 2
  error: "unknown command 'scenarioo'"
