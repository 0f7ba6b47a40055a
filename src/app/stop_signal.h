#pragma once
// Ctrl-C (SIGINT) and SIGTERM for the long-running commands (run, leap-serve, trace
// record): the first one asks the command to stop cleanly; a second one while it is
// stopping ends the process at once. The flag is the only global state, as a signal
// handler can reach nothing else.

namespace handjog::app {

// Installs the handlers and clears the flag.
void InstallStopSignal();

// Whether a stop was asked for since InstallStopSignal. Async-signal-safe to set,
// lock-free to read.
bool StopRequested();

}  // namespace handjog::app
