#pragma once
// What the gesture recognisers read from the recent frames, for one control cycle.

#include <array>
#include <cstdint>

#include "core/types.h"

namespace handjog {

// The virtual sphere held between both palms (control guide, "Hand model").
struct Sphere {
  bool valid = false;             // both hands present
  Vector3d center = Vector3d::Zero();  // m, sensor frame: midpoint of the palms
  double size = 0.0;              // m: palm-to-palm distance
  // mean hand rotation as angles about the sensor axes (rad), from the palm
  // normal and direction of both hands: x = pitch (tilt up/down), y = yaw, z = roll
  Vector3d rotation = Vector3d::Zero();
};

// Events are true for exactly one cycle; states hold while the gesture lasts.
struct Gestures {
  bool frame_fresh = false;   // a new, sane frame arrived this cycle
  TimeNs frame_timestamp = 0; // sensor timestamp of the last accepted frame (ns)
  bool tracking = false;      // both hands tracked in the latest sane frame
  bool clap = false;          // event
  bool left_fist = false;     // state
  bool right_fist = false;    // state
  std::int8_t tap = -1;       // event: finger 0..7 tapped (4 per hand, no thumbs), else -1
  bool left_thumb_shift = false;   // state
  bool right_thumb_shift = false;  // state
  Sphere sphere;
  // each hand's angles about the sensor axes (rad, as Sphere::rotation), indexed by
  // HandSide; zero for an absent hand
  std::array<Vector3d, 2> hand_rotation{Vector3d::Zero(), Vector3d::Zero()};
};

}  // namespace handjog
