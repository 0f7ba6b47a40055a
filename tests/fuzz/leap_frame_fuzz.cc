// libFuzzer target for the Leap v6 frame parser: any bytes, as one message and as
// lines fed to one parser (so the id/timestamp and velocity history is exercised).
// A finding is a crash, a sanitizer report, or an accepted frame that breaks what the
// parser promises (finite values, positions within 2 m, strengths in [0, 1],
// strictly increasing timestamps).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "hand/leap_frame_parser.h"

namespace {

using handjog::HandFrame;
using handjog::Vector3d;
using handjog::hand::LeapFrame;
using handjog::hand::LeapFrameParser;
using handjog::hand::LeapMessageKind;

void Require(bool ok) {
  if (!ok) __builtin_trap();
}

bool Finite(const Vector3d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

void CheckFrame(const LeapFrame& f) {
  for (const auto& h : f.frame.hands) {
    if (!h.present) continue;
    Require(Finite(h.palm_position) && h.palm_position.norm() <= 2.0 + 1e-12);
    Require(Finite(h.palm_velocity) && Finite(h.palm_normal) && Finite(h.direction));
    Require(h.grab_strength >= 0.0 && h.grab_strength <= 1.0);
    Require(h.pinch_strength >= 0.0 && h.pinch_strength <= 1.0);
    for (const auto& finger : h.fingers) {
      Require(Finite(finger.tip_position) && finger.tip_position.norm() <= 2.0 + 1e-12);
      Require(Finite(finger.direction));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  // the whole input as one message
  {
    LeapFrameParser parser;
    LeapFrame out;
    if (parser.Parse(text, &out).kind == LeapMessageKind::kFrame) CheckFrame(out);
  }

  // line by line through one parser: accepted timestamps strictly increase
  LeapFrameParser parser;
  LeapFrame out;
  bool have = false;
  handjog::TimeNs last = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    if (parser.Parse(text.substr(pos, end - pos), &out).kind == LeapMessageKind::kFrame) {
      CheckFrame(out);
      Require(!have || out.frame.timestamp > last);
      have = true;
      last = out.frame.timestamp;
    }
    pos = end + 1;
  }
  Require(parser.frames() + parser.dropped() >= 0);
  return 0;
}
