#pragma once
// Fist state of one hand with hysteresis on Leap's grab_strength.

#include "core/hand_frame.h"

namespace handjog::gesture {

// Hysteresis band on grab_strength (0 open .. 1 fist). Needs 0 <= off < on <= 1.
struct FistConfig {
  double on_above = 0.8;   // becomes a fist when grab_strength > on_above
  double off_below = 0.4;  // stops being a fist when grab_strength < off_below
};

// Throws std::invalid_argument unless 0 <= off_below < on_above <= 1 (finite).
void ValidateFistConfig(const FistConfig& config);

// One instance per hand.
class FistDetector {
 public:
  // Default band (FistConfig{}).
  FistDetector() = default;

  // Sets the band and clears the state. Throws std::invalid_argument (ValidateFistConfig).
  void Configure(const FistConfig& config);

  // Advances with this hand's sample; returns the state. An absent hand is not a fist
  // (and its hysteresis restarts). Real-time safe.
  bool Update(const Hand& hand) noexcept;

  void Reset() noexcept { fist_ = false; }
  bool fist() const { return fist_; }

 private:
  FistConfig config_{};
  bool fist_ = false;
};

}  // namespace handjog::gesture
