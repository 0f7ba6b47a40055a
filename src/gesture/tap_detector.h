#pragma once
// Finger taps (control guide, "Menu"): a non-thumb finger goes from extended to not
// extended and back within a time window while its hand is not a fist. The event fires
// on release, once per tap.

#include <array>
#include <cstdint>

#include "core/hand_frame.h"
#include "core/types.h"

namespace handjog::gesture {

// Tap fingers, 0..7: left index, middle, ring, pinky, then right index .. pinky.
inline constexpr int kNumTapFingers = 8;
inline constexpr int kTapFingersPerHand = 4;

// Tap number (0..7) of a non-thumb finger; -1 for the thumb.
constexpr std::int8_t TapFingerNumber(HandSide side, FingerType finger) {
  if (finger == FingerType::kThumb) return -1;
  return static_cast<std::int8_t>(static_cast<int>(side) * kTapFingersPerHand +
                                  static_cast<int>(finger) - 1);
}

// Accepted press durations (s): from the first frame the finger is seen bent to the
// first frame it is seen extended again, inclusive bounds.
struct TapConfig {
  double min_press_s = 0.05;  // shorter: sensor flicker
  double max_press_s = 0.4;   // longer: a held finger, not a tap
};

// Throws std::invalid_argument unless 0 <= min_press_s < max_press_s (finite).
void ValidateTapConfig(const TapConfig& config);

// Watches the 8 tapping fingers of both hands.
class TapDetector {
 public:
  // Default window (TapConfig{}).
  TapDetector() = default;

  // Sets the window and forgets every finger's history. Throws std::invalid_argument
  // (ValidateTapConfig). Not real-time.
  void Configure(const TapConfig& config);

  // Advances with one accepted frame and the hands' fist states of that same frame.
  // Returns the tapped finger 0..7, or -1. If several fingers release a valid tap in
  // the same frame the lowest number wins (the others are dropped). A press during
  // which its hand was a fist or disappeared never becomes a tap; a finger first seen
  // bent has no press to time. Real-time safe.
  std::int8_t Update(const HandFrame& frame, bool left_fist, bool right_fist) noexcept;

  // Forgets every finger's history. Real-time safe.
  void Reset() noexcept;

 private:
  // one finger's press tracking
  struct FingerTrack {
    bool known = false;      // extended state seen at least once
    bool extended = true;    // last seen extended state
    bool pressing = false;   // a timed press is in progress
    bool spoiled = false;    // the press cannot become a tap (fist)
    TimeNs pressed_at = 0;   // first frame seen bent
  };

  TapConfig config_{};
  TimeNs min_ns_ = SecondsToNs(TapConfig{}.min_press_s);
  TimeNs max_ns_ = SecondsToNs(TapConfig{}.max_press_s);
  std::array<FingerTrack, kNumTapFingers> tracks_{};
};

}  // namespace handjog::gesture
