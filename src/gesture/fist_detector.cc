#include "gesture/fist_detector.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace handjog::gesture {

void ValidateFistConfig(const FistConfig& c) {
  if (!(std::isfinite(c.on_above) && std::isfinite(c.off_below) && c.off_below >= 0.0 &&
        c.off_below < c.on_above && c.on_above <= 1.0)) {
    throw std::invalid_argument("FistConfig needs 0 <= off_below < on_above <= 1, got off_below " +
                                std::to_string(c.off_below) + ", on_above " +
                                std::to_string(c.on_above));
  }
}

void FistDetector::Configure(const FistConfig& config) {
  ValidateFistConfig(config);
  config_ = config;
  fist_ = false;
}

bool FistDetector::Update(const Hand& hand) noexcept {
  if (!hand.present) {
    fist_ = false;
    return fist_;
  }
  // hysteresis: on above the upper threshold, off below the lower one
  if (!fist_ && hand.grab_strength > config_.on_above) fist_ = true;
  if (fist_ && hand.grab_strength < config_.off_below) fist_ = false;
  return fist_;
}

}  // namespace handjog::gesture
