#pragma once
// A trace file, parsed and checked but not yet expanded into frames: the palm
// keyframes of each hand and the gesture events, in the file's units (mm, degrees,
// seconds). trace.cc expands it; traces/README.md is the format's reference.

#include "config/yaml_reader.h"
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/hand_frame.h"
#include "core/types.h"

namespace handjog::hand {

// How a keyframe segment is traversed: linear or smoothstep (3u^2 - 2u^3).
enum class Ease : std::uint8_t { kLinear, kSmooth };

struct PoseKey {
  double t_s = 0.0;
  Vector3d palm_mm = Vector3d::Zero();
  Vector3d rpy_deg = Vector3d::Zero();  // (rx, ry, rz), R = Rz * Ry * Rx
  Ease ease = Ease::kLinear;            // for the segment that ends at this key
};

// One hand's palm path: keys[0] is the start pose at t = 0; times strictly increase.
struct HandScript {
  bool listed = false;  // a hand not in the file is absent all the time
  std::vector<PoseKey> keys;
};

// A palm pose at one instant on a hand's keyframed path (no clap, no noise).
struct PalmSample {
  Vector3d palm_mm = Vector3d::Zero();
  Vector3d velocity_mm_s = Vector3d::Zero();  // exact derivative (right-sided at keys)
  Vector3d rpy_deg = Vector3d::Zero();
};

// Both palms move toward their midpoint until they are gap_mm apart at t_s.
struct Clap {
  double t_s = 0.0;
  double approach_s = 0.12;
  double gap_mm = 30.0;
  int line = 0;
};

// Hand states (fist .. lost) and seeded sensor artefacts (jitter .. malformed); see
// traces/README.md. kExtraHand and kMalformed cannot be held by a HandFrame: they
// exist only on the wire (Trace::wire_only, the JSONL form).
enum class EventKind : std::uint8_t {
  kFist, kTap, kThumbShift, kPinch, kLost,
  kJitter, kSpikes, kGhostFinger, kNan, kAbsurd, kSwapHands,
  kDuplicate, kReorder, kExtraHand, kMalformed,
};

// A hand state or artefact held on [start_ns, end_ns) of the trace clock. Frame
// artefacts given at an instant (duplicate, reorder, malformed, and nan/absurd
// without until) hold for the one frame at or after start_ns: end_ns = start_ns.
struct StateEvent {
  EventKind kind = EventKind::kFist;
  std::array<bool, 2> hands{};  // indexed by HandSide
  FingerType finger = FingerType::kIndex;  // kTap, kGhostFinger
  TimeNs start_ns = 0;
  TimeNs end_ns = 0;
  double amount_mm = 0.0;       // kJitter: sigma; kSpikes: magnitude
  int count = 0;                // kSpikes: spikes per hand
  Vector3d point_mm = Vector3d::Zero();  // kGhostFinger: tip; kExtraHand: palm
  int line = 0;
};

struct TraceScript {
  std::string origin;
  double rate_hz = 200.0;
  double duration_s = 0.0;
  int duration_line = 0;
  std::uint64_t seed = 1;
  double noise_position_mm = 0.0;  // gaussian sigma per coordinate, palms and tips
  std::array<HandScript, 2> hands;  // indexed by HandSide
  std::vector<Clap> claps;          // sorted by time, windows disjoint
  std::vector<StateEvent> events;
};

// Parses and checks trace YAML. Throws InputError("origin:line: what") on any
// malformed content (see traces/README.md for the rules).
TraceScript ParseTraceScript(const std::string& yaml, const std::string& origin);

// A number for a message: "4.0" for whole values, the shortest exact form otherwise.
using config::FormatNumber;

// The hand's keyframed pose at time t_s (held after the last key).
PalmSample SamplePalm(const HandScript& hand, double t_s);

}  // namespace handjog::hand
