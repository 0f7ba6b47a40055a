#pragma once
// The stale-input limit's default. There is one configured value: the stack's
// InputWatchdog (StackConfig::watchdog.stale_input_s, safety/input_watchdog.h), whose
// verdict teleop's tracking takes. A live run hands the same value to the Leap
// client (LeapSourceOptions::stale_after_ns, its STALE flag); the hand module cannot
// see the stack's config, so its option starts from this default.

namespace handjog {

// s: no fresh hand frame for longer than this and the input is stale
inline constexpr double kDefaultStaleInputS = 0.100;

}  // namespace handjog
