#pragma once
// "Shifted" (abducted) thumb of one hand: the angle between the thumb's direction and
// the hand's direction, with hysteresis. Neutral thumbs sit near 20 deg, shifted near 65.

#include <numbers>

#include "core/hand_frame.h"

namespace handjog::gesture {

// Hysteresis band on the thumb angle. Needs 0 <= off < on <= 180 deg.
struct ThumbShiftConfig {
  // the thesis notes thumb gestures misfire in some lighting: false turns them off
  bool enabled = true;
  double on_above_deg = 40.0;   // shifted when the angle exceeds this
  double off_below_deg = 30.0;  // no longer shifted when the angle falls below this
};

// Throws std::invalid_argument unless 0 <= off_below_deg < on_above_deg <= 180 (finite).
void ValidateThumbShiftConfig(const ThumbShiftConfig& config);

// Angle (rad, 0..pi) between the thumb's direction and the hand's direction; 0 if
// either vector is zero. Pure, real-time safe.
double ThumbAngle(const Hand& hand) noexcept;

// One instance per hand.
class ThumbShiftDetector {
 public:
  // Default band (ThumbShiftConfig{}).
  ThumbShiftDetector() = default;

  // Sets the band and clears the state. Throws std::invalid_argument
  // (ValidateThumbShiftConfig).
  void Configure(const ThumbShiftConfig& config);

  // Advances with this hand's sample; returns the state. An absent hand, or a disabled
  // detector, is never shifted. Real-time safe.
  bool Update(const Hand& hand) noexcept;

  void Reset() noexcept { shifted_ = false; }
  bool shifted() const { return shifted_; }

 private:
  ThumbShiftConfig config_{};
  double on_rad_ = ThumbShiftConfig{}.on_above_deg * std::numbers::pi / 180.0;
  double off_rad_ = ThumbShiftConfig{}.off_below_deg * std::numbers::pi / 180.0;
  bool shifted_ = false;
};

}  // namespace handjog::gesture
