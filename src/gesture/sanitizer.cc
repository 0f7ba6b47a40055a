#include "gesture/sanitizer.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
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

// The largest non-negative double s with pred(s), for a predicate true at 0, false at
// +inf and monotone between (true, then false): bisection over the bit patterns, whose
// order is the doubles' order for non-negative values.
template <typename Pred>
double LastTrue(Pred pred) {
  std::uint64_t lo = 0;  // pred true
  std::uint64_t hi = std::bit_cast<std::uint64_t>(std::numeric_limits<double>::infinity());
  while (hi - lo > 1) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    if (pred(std::bit_cast<double>(mid))) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return std::bit_cast<double>(lo);
}

bool InSquared(double s, double lo, double hi) { return s >= lo && s <= hi; }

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

namespace internal {

SquaredLimits SquareLimits(const SanitizerConfig& c) noexcept {
  SquaredLimits l;
  l.distance_sq = LastTrue([&](double s) { return std::sqrt(s) <= c.max_distance_m; });
  l.speed_sq = LastTrue([&](double s) { return std::sqrt(s) <= c.max_palm_speed_mps; });
  l.unit_hi_sq = LastTrue([&](double s) { return std::sqrt(s) - 1.0 <= c.unit_tolerance; });
  // the lower end: just above the last s whose norm falls short of 1 - tolerance
  const auto too_short = [&](double s) { return !(std::sqrt(s) - 1.0 >= -c.unit_tolerance); };
  l.unit_lo_sq = too_short(0.0)
                     ? std::bit_cast<double>(std::bit_cast<std::uint64_t>(LastTrue(too_short)) + 1)
                     : 0.0;
  return l;
}

bool QuickSaneHand(const Hand& h, const SquaredLimits& l) noexcept {
  // a finite squared norm within a bound needs finite components, so these cover
  // HandFinite too, but for the confidence, which nothing else bounds
  bool ok = h.palm_position.squaredNorm() <= l.distance_sq;
  ok &= h.palm_velocity.squaredNorm() <= l.speed_sq;
  ok &= InSquared(h.palm_normal.squaredNorm(), l.unit_lo_sq, l.unit_hi_sq);
  ok &= InSquared(h.direction.squaredNorm(), l.unit_lo_sq, l.unit_hi_sq);
  for (const Finger& f : h.fingers) {
    ok &= f.tip_position.squaredNorm() <= l.distance_sq;
    ok &= InSquared(f.direction.squaredNorm(), l.unit_lo_sq, l.unit_hi_sq);
  }
  ok &= InUnitInterval(h.grab_strength) & InUnitInterval(h.pinch_strength);
  ok &= std::isfinite(h.confidence);
  return ok;
}

}  // namespace internal

void Sanitizer::Configure(const SanitizerConfig& config) {
  ValidateSanitizerConfig(config);
  config_ = config;
  limits_ = internal::SquareLimits(config);
  has_last_ = false;
  last_timestamp_ = 0;
}

FrameVerdict Sanitizer::Check(const HandFrame& frame) noexcept {
  // hands the quick pass clears are sane; any other frame gets the full checks
  for (const Hand& h : frame.hands) {
    if (h.present && !internal::QuickSaneHand(h, limits_)) {
      const FrameVerdict contents = CheckFrameContents(frame, config_);
      if (contents != FrameVerdict::kOk) return contents;
      break;
    }
  }
  // time only moves forward
  if (has_last_ && frame.timestamp <= last_timestamp_) return FrameVerdict::kNotMonotonic;
  has_last_ = true;
  last_timestamp_ = frame.timestamp;
  return FrameVerdict::kOk;
}

}  // namespace handjog::gesture
