#pragma once
// LeapFrameParser: one Leap v6 WebSocket message (facts/leap-websocket.md) -> a
// HandFrame in SI units, or a verdict why it was dropped. It never depends on the
// optional fields: palm and tip velocities are computed by differences against the
// last accepted frame when the message has none, timeVisible may be absent, in
// seconds (Ultraleap's bridge) or microseconds. Stateful per connection: ids and
// timestamps must strictly increase; Reset() when a new connection starts.
// Allocates (JSON parsing): the reader thread, recorders and loaders, never the
// control cycle. Never throws on any input.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/hand_frame.h"

namespace handjog::hand {

// Why a message was dropped. The first failing check names the reason.
enum class LeapDrop : std::uint8_t {
  kMalformedJson = 0,  // not one JSON value, or not an object
  kMissingField,       // a required field is absent (or a hand lacks a finger)
  kWrongType,          // a field of the wrong JSON type
  kNonFinite,          // NaN/Inf: a NaN/Infinity token, an overflowing number, or null
                       // where a number belongs (what JavaScript writes for NaN)
  kAbsurd,             // a position beyond 2 m of the device, a strength outside [0, 1]
  kRepeated,           // id or timestamp equal to the last accepted frame's
  kOutOfOrder,         // id or timestamp lower than the last accepted frame's
  kTooManyHands,       // more than two hands
  kInconsistent,       // two hands of one type, an unknown hand type, a pointable of
                       // no listed hand, a finger type twice
};
inline constexpr int kNumLeapDrops = 9;

// "malformed_json", "missing_field", ... (snake_case, stable: reports use them).
const char* LeapDropName(LeapDrop reason);

enum class LeapMessageKind : std::uint8_t { kFrame, kVersion, kEvent, kDropped };

struct LeapParseResult {
  LeapMessageKind kind = LeapMessageKind::kDropped;
  LeapDrop drop = LeapDrop::kMalformedJson;  // meaningful for kDropped
  std::string detail;                        // for kDropped: what and where
  int version = 0;                           // for kVersion
  std::string service_version;               // for kVersion (may be empty)
};

// What a frame message carries beyond a HandFrame, for recorders and summaries.
struct LeapFrame {
  HandFrame frame;                        // SI; timestamp = the message's us * 1000
  double frame_rate_hz = 0.0;             // currentFrameRate, 0 when absent
  // per HandSide: tip velocities (m/s), given or by differences (zero for a hand
  // seen for the first time), and timeVisible in seconds (-1 when absent). (Zeroed
  // here: `{}` leaves an Eigen vector uninitialised.)
  std::array<std::array<Vector3d, kFingersPerHand>, 2> tip_velocity = [] {
    std::array<std::array<Vector3d, kFingersPerHand>, 2> z;
    for (auto& hand : z) hand.fill(Vector3d::Zero());
    return z;
  }();
  std::array<double, 2> time_visible_s{-1.0, -1.0};
  std::array<bool, 2> palm_velocity_given{};  // false: computed by differences
};

// The largest Leap message accepted, on the wire and as a recording's line. Leap
// frames are a few kB (two hands with every bone about 10 kB); a longer message is
// not a frame, and the cap keeps a hostile length header from allocating.
inline constexpr std::size_t kMaxLeapMessageBytes = std::size_t{1} << 20;  // 1 MiB

// Largest distance of a palm or fingertip from the device origin (mm) that is not absurd.
inline constexpr double kLeapMaxDistanceMm = 2000.0;

class LeapFrameParser {
 public:
  // Parses one message. kFrame fills *out (and becomes the last accepted frame);
  // kVersion, kEvent and kDropped leave *out alone. Counts every drop by reason.
  LeapParseResult Parse(std::string_view message, LeapFrame* out);

  // Forgets the last accepted frame (ids, timestamps, velocity history, the
  // timeVisible unit); the drop counters stay.
  void Reset();

  const std::array<long, kNumLeapDrops>& drops() const { return drops_; }
  long dropped() const;
  long frames() const { return frames_; }

 private:
  bool has_last_ = false;
  std::int64_t last_id_ = 0;
  std::int64_t last_timestamp_us_ = 0;
  LeapFrame last_;
  // timeVisible unit: 0 unknown (read as seconds), 1 seconds, 2 microseconds
  int time_visible_unit_ = 0;
  std::array<long, kNumLeapDrops> drops_{};
  long frames_ = 0;
};

}  // namespace handjog::hand
