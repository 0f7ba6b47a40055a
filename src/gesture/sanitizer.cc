#include "gesture/sanitizer.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace handjog::gesture {
namespace {

bool Finite(const Vector3d& v) { return v.allFinite(); }

bool HandFinite(const Hand& h) {
  if (!Finite(h.palm_position) || !Finite(h.palm_velocity) || !Finite(h.palm_normal) ||
      !Finite(h.direction)) {
    return false;
  }
  if (!std::isfinite(h.grab_strength) || !std::isfinite(h.pinch_strength) ||
      !std::isfinite(h.confidence)) {
    return false;
  }
  for (const Finger& f : h.fingers) {
    if (!Finite(f.tip_position) || !Finite(f.direction)) return false;
  }
  return true;
}

bool NearUnit(const Vector3d& v, double tolerance) {
  return std::abs(v.norm() - 1.0) <= tolerance;
}

bool InUnitInterval(double x) { return x >= 0.0 && x <= 1.0; }

bool HandPlausible(const Hand& h, const SanitizerConfig& c) {
  // positions inside the sensor's reach
  if (h.palm_position.norm() > c.max_distance_m) return false;
  for (const Finger& f : h.fingers) {
    if (f.tip_position.norm() > c.max_distance_m) return false;
  }
  // no superhuman palm speed
  if (h.palm_velocity.norm() > c.max_palm_speed_mps) return false;
  // unit vectors are unit
  if (!NearUnit(h.palm_normal, c.unit_tolerance) || !NearUnit(h.direction, c.unit_tolerance)) {
    return false;
  }
  for (const Finger& f : h.fingers) {
    if (!NearUnit(f.direction, c.unit_tolerance)) return false;
  }
  // strengths are fractions
  return InUnitInterval(h.grab_strength) && InUnitInterval(h.pinch_strength);
}

void RequirePositive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string("SanitizerConfig.") + name +
                                " must be a positive finite number, got " +
                                std::to_string(value));
  }
}

}  // namespace

void ValidateSanitizerConfig(const SanitizerConfig& config) {
  RequirePositive(config.max_distance_m, "max_distance_m");
  RequirePositive(config.max_palm_speed_mps, "max_palm_speed_mps");
  RequirePositive(config.unit_tolerance, "unit_tolerance");
}

FrameVerdict CheckFrameContents(const HandFrame& frame, const SanitizerConfig& config) noexcept {
  // non-finite anywhere in a present hand outranks every other finding
  for (const Hand& h : frame.hands) {
    if (h.present && !HandFinite(h)) return FrameVerdict::kNonFinite;
  }
  for (const Hand& h : frame.hands) {
    if (h.present && !HandPlausible(h, config)) return FrameVerdict::kAbsurd;
  }
  return FrameVerdict::kOk;
}

void Sanitizer::Configure(const SanitizerConfig& config) {
  ValidateSanitizerConfig(config);
  config_ = config;
  has_last_ = false;
  last_timestamp_ = 0;
}

FrameVerdict Sanitizer::Check(const HandFrame& frame) noexcept {
  const FrameVerdict contents = CheckFrameContents(frame, config_);
  if (contents != FrameVerdict::kOk) return contents;
  // time only moves forward
  if (has_last_ && frame.timestamp <= last_timestamp_) return FrameVerdict::kNotMonotonic;
  has_last_ = true;
  last_timestamp_ = frame.timestamp;
  return FrameVerdict::kOk;
}

}  // namespace handjog::gesture
