#pragma once
// Options of the teleoperation modes (control guide, "Linear commandment",
// "Joint-by-joint jogging", "Advanced options", "Hands surveillance"). SI units.

#include <array>
#include <cstdint>

namespace handjog::teleop {

// Base speed option ("Advanced options"): a factor on every jog speed.
enum class SpeedOption : std::uint8_t { kSlow = 0, kMedium, kFast };

// Scaling of specular imitation ("Advanced options"): a factor on the mirrored motion.
enum class ImitationScaling : std::uint8_t { kPrecise = 0, kNormal, kBig };

// Robot-frame dimensions, in twist order [vx vy vz wx wy wz].
enum class Dimension : std::uint8_t { kTransX = 0, kTransY, kTransZ, kRotX, kRotY, kRotZ };

// Everything the jog modes need. Defaults are the thesis' numbers.
struct TeleopConfig {
  // dead band half-widths around the origin: translation (m), rotation (rad)
  double dead_band_translation_m = 0.100;
  double dead_band_rotation_rad = 0.5;
  // joint mode: sphere pitch relative to the origin beyond +-this jogs the joint (rad)
  double joint_tilt_threshold_rad = 0.5;
  // base speeds before any factor: m/s, rad/s (Cartesian), rad/s (joint)
  double base_linear_speed_mps = 0.040;
  double base_angular_speed_radps = 0.1;
  double base_joint_speed_radps = 0.2;
  // speed option and its factors, indexed by SpeedOption (Slow, Medium, Fast)
  SpeedOption speed = SpeedOption::kMedium;
  std::array<double, 3> cartesian_speed_factors{0.5, 1.0, 3.0};
  std::array<double, 3> joint_speed_factors{0.5, 1.0, 1.5};
  // sphere modulation: speed factor = sphere size / modulation_reference_m
  bool sphere_modulation = true;
  double modulation_reference_m = 0.150;
  // tracking lost for longer than this disengages: a new clap is needed (s)
  double disengage_after_loss_s = 2.5;
  // dimension neglect, indexed by Dimension; false = permanently 0
  std::array<bool, 6> dimension_enabled{true, true, true, true, true, true};
  // specular imitation: scaling option and its factors (Precise, Normal, Big), and the
  // cutoff of the first-order low-pass filter on the mirrored velocity (Hz)
  ImitationScaling scaling = ImitationScaling::kNormal;
  std::array<double, 3> imitation_scaling_factors{0.5, 1.0, 1.3};
  double imitation_cutoff_hz = 2.0;
  // while the right thumb is shifted only the strongest commanded dimension survives
  bool single_dimension_lock = false;
  // while the left thumb is shifted rotations and the weakest translation are dropped
  bool plane_control = false;
  // thumb gestures can misfire in some lighting: false ignores both thumbs
  bool thumb_gestures = true;
  // gripper: with the left fist closed, the right hand's pitch relative to the origin
  // beyond +this grabs, beyond -this releases (rad)
  double gripper_tilt_threshold_rad = 0.5;
};

// Throws std::invalid_argument naming the field: every number must be finite and
// non-negative; modulation_reference_m must be positive;
// speed and scaling must be one of the three options; imitation_cutoff_hz positive.
void ValidateTeleopConfig(const TeleopConfig& config);

// The Cartesian factor of config.speed. Real-time safe.
double CartesianSpeedFactor(const TeleopConfig& config) noexcept;

// The joint factor of config.speed. Real-time safe.
double JointSpeedFactor(const TeleopConfig& config) noexcept;

// The imitation factor of config.scaling. Real-time safe.
double ImitationScalingFactor(const TeleopConfig& config) noexcept;

}  // namespace handjog::teleop
