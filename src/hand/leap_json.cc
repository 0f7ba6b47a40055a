#include "hand/leap_json.h"

#include <nlohmann/json.hpp>

#include "hand/hand_geometry.h"

namespace handjog::hand {

namespace {

using Json = nlohmann::json;

// a JSON [x, y, z]; adding 0.0 writes -0.0 as 0.0 and leaves every other value as is
Json Triple(const Vector3d& v) { return Json::array({v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}); }

// m -> mm (or m/s -> mm/s)
Json Millimetres(const Vector3d& v) { return Triple(v * 1000.0); }

Json Unit(const Vector3d& v) { return Triple(v); }

// ns -> us, rounded to the nearest microsecond (half away from zero)
std::int64_t Microseconds(TimeNs t) { return t >= 0 ? (t + 500) / 1000 : -((-t + 500) / 1000); }

}  // namespace

std::string FrameToLeapJson(const HandFrame& frame, double frame_rate_hz) {
  return FrameToLeapJson(frame, frame_rate_hz, {0.0, 0.0});
}

std::string FrameToLeapJson(const HandFrame& frame, double frame_rate_hz,
                            const std::array<double, 2>& time_visible_s) {
  Json hands = Json::array();
  Json pointables = Json::array();
  for (int s = 0; s < 2; ++s) {
    const Hand& h = frame.hands[s];
    if (!h.present) continue;

    // the hand
    hands.push_back({
        {"id", h.id},
        {"type", s == static_cast<int>(HandSide::kLeft) ? "left" : "right"},
        {"palmPosition", Millimetres(h.palm_position)},
        {"palmVelocity", Millimetres(h.palm_velocity)},
        {"palmNormal", Unit(h.palm_normal)},
        {"direction", Unit(h.direction)},
        {"grabStrength", h.grab_strength},
        {"pinchStrength", h.pinch_strength},
        {"confidence", h.confidence},
        {"timeVisible", time_visible_s[s]},
    });

    // its five fingers, id = hand id * 10 + finger type
    for (int f = 0; f < kFingersPerHand; ++f) {
      const Finger& finger = h.fingers[f];
      pointables.push_back({
          {"id", h.id * 10 + f},
          {"handId", h.id},
          {"type", f},
          {"extended", finger.extended},
          {"tipPosition", Millimetres(finger.tip_position)},
          {"direction", Unit(finger.direction)},
          {"length", kFingerLengthMm[f]},
          {"width", kFingerWidthMm[f]},
      });
    }
  }
  const Json j = {
      {"id", frame.id},
      {"timestamp", Microseconds(frame.timestamp)},
      {"currentFrameRate", frame_rate_hz},
      {"hands", std::move(hands)},
      {"pointables", std::move(pointables)},
  };
  return j.dump();
}

void WriteTraceJsonl(const Trace& trace, std::ostream& out) {
  // timeVisible restarts whenever a hand reappears
  std::array<bool, 2> visible{};
  std::array<TimeNs, 2> since{};
  std::size_t wire = 0;
  for (std::size_t k = 0; k < trace.frames.size(); ++k) {
    const HandFrame& frame = trace.frames[k];
    // the messages only the wire carries, in their place
    for (; wire < trace.wire_only.size() && trace.wire_only[wire].before <= k; ++wire)
      out << trace.wire_only[wire].text << '\n';
    std::array<double, 2> time_visible{};
    for (int s = 0; s < 2; ++s) {
      if (!frame.hands[s].present) {
        visible[s] = false;
        continue;
      }
      if (!visible[s]) {
        visible[s] = true;
        since[s] = frame.timestamp;
      }
      time_visible[s] = NsToSeconds(frame.timestamp - since[s]);
    }
    out << FrameToLeapJson(frame, trace.rate_hz, time_visible) << '\n';
  }
  for (; wire < trace.wire_only.size(); ++wire) out << trace.wire_only[wire].text << '\n';
}

}  // namespace handjog::hand
