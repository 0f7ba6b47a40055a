#include "gesture/thumb_shift_detector.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace handjog::gesture {
namespace {

constexpr double DegToRad(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace

void ValidateThumbShiftConfig(const ThumbShiftConfig& c) {
  if (!(std::isfinite(c.on_above_deg) && std::isfinite(c.off_below_deg) &&
        c.off_below_deg >= 0.0 && c.off_below_deg < c.on_above_deg && c.on_above_deg <= 180.0)) {
    throw std::invalid_argument(
        "ThumbShiftConfig needs 0 <= off_below_deg < on_above_deg <= 180, got off_below_deg " +
        std::to_string(c.off_below_deg) + ", on_above_deg " + std::to_string(c.on_above_deg));
  }
}

double ThumbAngle(const Hand& hand) noexcept {
  const Vector3d& t = hand.fingers[static_cast<int>(FingerType::kThumb)].direction;
  const Vector3d& d = hand.direction;
  const double norms = t.norm() * d.norm();
  if (norms <= 0.0) return 0.0;
  return std::acos(std::clamp(t.dot(d) / norms, -1.0, 1.0));
}

void ThumbShiftDetector::Configure(const ThumbShiftConfig& config) {
  ValidateThumbShiftConfig(config);
  config_ = config;
  on_rad_ = DegToRad(config.on_above_deg);
  off_rad_ = DegToRad(config.off_below_deg);
  shifted_ = false;
}

bool ThumbShiftDetector::Update(const Hand& hand) noexcept {
  if (!config_.enabled || !hand.present) {
    shifted_ = false;
    return shifted_;
  }
  // hysteresis on the thumb-to-hand angle
  const double angle = ThumbAngle(hand);
  if (!shifted_ && angle > on_rad_) shifted_ = true;
  if (shifted_ && angle < off_rad_) shifted_ = false;
  return shifted_;
}

}  // namespace handjog::gesture
