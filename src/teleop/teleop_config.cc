#include "teleop/teleop_config.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace handjog::teleop {
namespace {

void Require(bool ok, const std::string& name, const char* what, double value) {
  if (!ok) {
    throw std::invalid_argument("TeleopConfig." + name + " must be " + what + ", got " +
                                std::to_string(value));
  }
}

void RequirePositive(double v, const std::string& name) {
  Require(std::isfinite(v) && v > 0.0, name, "a positive finite number", v);
}

void RequireNonNegative(double v, const std::string& name) {
  Require(std::isfinite(v) && v >= 0.0, name, "a non-negative finite number", v);
}

int Index(SpeedOption s) { return static_cast<int>(s); }

}  // namespace

void ValidateTeleopConfig(const TeleopConfig& c) {
  RequireNonNegative(c.dead_band_translation_m, "dead_band_translation_m");
  RequireNonNegative(c.dead_band_rotation_rad, "dead_band_rotation_rad");
  RequireNonNegative(c.joint_tilt_threshold_rad, "joint_tilt_threshold_rad");
  RequireNonNegative(c.base_linear_speed_mps, "base_linear_speed_mps");
  RequireNonNegative(c.base_angular_speed_radps, "base_angular_speed_radps");
  RequireNonNegative(c.base_joint_speed_radps, "base_joint_speed_radps");
  Require(Index(c.speed) >= 0 && Index(c.speed) <= 2, "speed", "kSlow, kMedium or kFast",
          Index(c.speed));
  for (int i = 0; i < 3; ++i) {
    RequireNonNegative(c.cartesian_speed_factors[i],
                       "cartesian_speed_factors[" + std::to_string(i) + "]");
    RequireNonNegative(c.joint_speed_factors[i], "joint_speed_factors[" + std::to_string(i) + "]");
  }
  // the enum is unsigned: only the upper bound can be broken (by a cast)
  Require(static_cast<int>(c.scaling) <= 2, "scaling",
          "kPrecise, kNormal or kBig", static_cast<int>(c.scaling));
  for (int i = 0; i < 3; ++i)
    RequireNonNegative(c.imitation_scaling_factors[i],
                       "imitation_scaling_factors[" + std::to_string(i) + "]");
  RequirePositive(c.imitation_cutoff_hz, "imitation_cutoff_hz");
  RequireNonNegative(c.gripper_tilt_threshold_rad, "gripper_tilt_threshold_rad");
  RequirePositive(c.modulation_reference_m, "modulation_reference_m");
  RequireNonNegative(c.disengage_after_loss_s, "disengage_after_loss_s");
}

double CartesianSpeedFactor(const TeleopConfig& config) noexcept {
  return config.cartesian_speed_factors[Index(config.speed)];
}

double JointSpeedFactor(const TeleopConfig& config) noexcept {
  return config.joint_speed_factors[Index(config.speed)];
}

double ImitationScalingFactor(const TeleopConfig& config) noexcept {
  return config.imitation_scaling_factors[static_cast<int>(config.scaling)];
}

}  // namespace handjog::teleop
