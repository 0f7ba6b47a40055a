#pragma once
// Hand-built frames for the gesture tests: open, neutral hands at chosen palm
// positions, 200 Hz timestamps.

#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/hand_frame.h"
#include "core/types.h"

namespace handjog::gesture::testing {

// 200 Hz frame period (ns)
inline constexpr TimeNs kFramePeriodNs = 5'000'000;

inline constexpr double DegToRad(double deg) { return deg * std::numbers::pi / 180.0; }

// thumb direction at `deg` from the neutral hand direction (0,0,-1), turned toward +x
inline Vector3d ThumbDirection(double deg) {
  const double a = DegToRad(deg);
  return Vector3d(std::sin(a), 0.0, -std::cos(a));
}

// a present, open, neutral hand with its palm at `palm` (m)
inline Hand OpenHand(const Vector3d& palm, std::int32_t id = 1) {
  Hand h;
  h.present = true;
  h.id = id;
  h.palm_position = palm;
  for (int i = 0; i < kFingersPerHand; ++i) {
    h.fingers[i].tip_position = palm + Vector3d(0.02 * (i - 2), 0.0, -0.08);
    h.fingers[i].direction = Vector3d(0.0, 0.0, -1.0);
    h.fingers[i].extended = true;
  }
  h.fingers[0].direction = ThumbDirection(20.0);
  return h;
}

// both hands open at x = -/+ half_distance, y = 0.2 m, z = 0, at time t
inline HandFrame TwoHands(TimeNs t, double half_distance = 0.1) {
  HandFrame f;
  f.timestamp = t;
  f.left() = OpenHand(Vector3d(-half_distance, 0.2, 0.0), 1);
  f.right() = OpenHand(Vector3d(half_distance, 0.2, 0.0), 2);
  return f;
}

}  // namespace handjog::gesture::testing
