#include "gesture/tap_detector.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace handjog::gesture {

void ValidateTapConfig(const TapConfig& c) {
  if (!(std::isfinite(c.min_press_s) && std::isfinite(c.max_press_s) && c.min_press_s >= 0.0 &&
        c.min_press_s < c.max_press_s)) {
    throw std::invalid_argument("TapConfig needs 0 <= min_press_s < max_press_s, got min_press_s " +
                                std::to_string(c.min_press_s) + ", max_press_s " +
                                std::to_string(c.max_press_s));
  }
}

void TapDetector::Configure(const TapConfig& config) {
  ValidateTapConfig(config);
  config_ = config;
  min_ns_ = SecondsToNs(config.min_press_s);
  max_ns_ = SecondsToNs(config.max_press_s);
  Reset();
}

void TapDetector::Reset() noexcept {
  for (FingerTrack& t : tracks_) t = FingerTrack{};
}

std::int8_t TapDetector::Update(const HandFrame& frame, bool left_fist,
                                bool right_fist) noexcept {
  std::int8_t tapped = -1;
  const TimeNs now = frame.timestamp;
  for (int side = 0; side < 2; ++side) {
    const Hand& hand = frame.hands[side];
    const bool fist = side == 0 ? left_fist : right_fist;
    for (int k = 0; k < kTapFingersPerHand; ++k) {
      FingerTrack& t = tracks_[side * kTapFingersPerHand + k];
      // a vanished hand loses its history
      if (!hand.present) {
        t = FingerTrack{};
        continue;
      }
      const bool extended = hand.fingers[k + 1].extended;
      // bending after being seen extended starts a timed press
      if (t.known && t.extended && !extended) {
        t.pressing = true;
        t.spoiled = false;
        t.pressed_at = now;
      }
      // a fist at any moment of the press spoils it
      if (t.pressing && fist) t.spoiled = true;
      // extending again ends the press: a tap if clean and of tap length
      if (t.known && !t.extended && extended && t.pressing) {
        const TimeNs held = now - t.pressed_at;
        if (!t.spoiled && held >= min_ns_ && held <= max_ns_ && tapped < 0) {
          tapped = static_cast<std::int8_t>(side * kTapFingersPerHand + k);
        }
        t.pressing = false;
      }
      t.known = true;
      t.extended = extended;
    }
  }
  return tapped;
}

}  // namespace handjog::gesture
