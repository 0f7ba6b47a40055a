#pragma once
// Scripted hand traces (traces/*.yaml) and their expansion into HandFrames.
// A trace is keyframes of each hand's palm pose and hand state over time plus
// gesture primitives (clap, fist, ...) and seeded sensor artefacts; expansion at a
// fixed rate is deterministic: the same file and seed give the same frames.
// traces/README.md is the format's reference (units, geometry, errors). Loading
// allocates and throws: configure time only.

#include <cstdint>
#include <string>
#include <vector>

#include "core/hand_frame.h"

namespace handjog::hand {

// The longest trace, scripted (duration_s) or recorded (first to last accepted
// frame), in seconds: an hour, the longest scenario. Checked before anything is
// sized by a trace's length.
inline constexpr double kMaxTraceDurationS = 3600.0;

// A message that exists only on the wire: a frame a HandFrame cannot hold (three
// hands, a cut-off line). It is sent before frames[before] (frames.size(): at the end).
struct WireLine {
  std::size_t before = 0;
  std::string text;  // one Leap v6 message, no newline
};

// An expanded trace: frames in send order at `rate_hz`, timestamps from 0 (in time
// order except where a reorder/duplicate artefact says otherwise), plus the messages
// only the JSON form carries.
struct Trace {
  std::string source;           // file it came from
  double rate_hz = 200.0;
  double duration_s = 0.0;
  std::vector<HandFrame> frames;
  std::vector<WireLine> wire_only;  // sorted by `before`
};

// Loads a trace file: a scripted trace (YAML, expanded at `rate_hz`; <= 0 uses the
// file's own rate, default 200 Hz) or, for a name ending in .jsonl, a recording
// (leap_recording.h: frames the parser drops are left out, timestamps start at 0,
// `rate_hz` is ignored). Throws InputError("FILE:LINE: what is wrong") on any
// malformed content (a recording: only when it holds no frame at all).
Trace LoadTraceFile(const std::string& path, double rate_hz = 0.0);

// Same, from YAML text; `origin` names the source in error messages.
Trace LoadTraceString(const std::string& yaml, const std::string& origin,
                      double rate_hz = 0.0);

}  // namespace handjog::hand
