#pragma once
// One frame of hand tracking, in the sensor's frame and in SI units.
// Sensor frame (Leap): origin at the top centre of the device, y up, z toward the
// user, x along the long edge. Millimetres exist only at the input boundary
// (trace files, Leap JSON); a HandFrame is in metres, m/s and radians.

#include <array>
#include <cstdint>

#include "core/types.h"

namespace handjog {

enum class HandSide : std::uint8_t { kLeft = 0, kRight = 1 };

// Finger index within a hand, Leap's order.
enum class FingerType : std::uint8_t { kThumb = 0, kIndex, kMiddle, kRing, kPinky };

inline constexpr int kFingersPerHand = 5;

struct Finger {
  Vector3d tip_position = Vector3d::Zero();  // m, sensor frame
  Vector3d direction = Vector3d::UnitZ() * -1.0;  // unit, sensor frame
  bool extended = true;
};

struct Hand {
  bool present = false;
  std::int32_t id = 0;                         // tracker's id for this hand
  Vector3d palm_position = Vector3d::Zero();   // m
  Vector3d palm_velocity = Vector3d::Zero();   // m/s
  Vector3d palm_normal = -Vector3d::UnitY();   // unit, points out of the palm
  Vector3d direction = -Vector3d::UnitZ();     // unit, palm toward fingers
  double grab_strength = 0.0;                  // 0 open .. 1 fist
  double pinch_strength = 0.0;                 // 0 .. 1
  double confidence = 1.0;                     // 0 .. 1 (not reliable, see facts)
  std::array<Finger, kFingersPerHand> fingers{};
};

// A frame holds at most one left and one right hand, indexed by HandSide.
struct HandFrame {
  std::int64_t id = 0;
  TimeNs timestamp = 0;      // the sensor's own clock
  std::array<Hand, 2> hands{};

  Hand& left() { return hands[0]; }
  Hand& right() { return hands[1]; }
  const Hand& left() const { return hands[0]; }
  const Hand& right() const { return hands[1]; }
  bool both_present() const { return hands[0].present && hands[1].present; }
};

}  // namespace handjog
