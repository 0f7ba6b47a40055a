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

// An expanded trace: frames in time order at `rate_hz`, timestamps from 0.
struct Trace {
  std::string source;           // file it came from
  double rate_hz = 200.0;
  double duration_s = 0.0;
  std::vector<HandFrame> frames;
};

// Loads and expands a trace file. `rate_hz` <= 0 uses the file's own rate (default
// 200 Hz). Throws InputError("FILE:LINE: what is wrong") on any malformed content.
Trace LoadTraceFile(const std::string& path, double rate_hz = 0.0);

// Same, from YAML text; `origin` names the source in error messages.
Trace LoadTraceString(const std::string& yaml, const std::string& origin,
                      double rate_hz = 0.0);

}  // namespace handjog::hand
