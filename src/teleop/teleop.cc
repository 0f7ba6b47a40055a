#include "teleop/teleop.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace handjog::teleop {
namespace {

// angle wrapped to (-pi, pi]
double WrapAngle(double a) {
  constexpr double kPi = std::numbers::pi;
  if (a > -kPi && a <= kPi) return a;
  a = std::remainder(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// one axis of the jog: full speed in the direction of the offset once past the band
double JogAxis(double offset, double half_band, double speed) {
  if (offset > half_band) return speed;
  if (offset < -half_band) return -speed;
  return 0.0;
}

}  // namespace

void Teleop::Configure(const TeleopConfig& config, TeleopMode mode, int joint) {
  ValidateTeleopConfig(config);
  if (joint < 0 || joint >= kNumJoints) {
    throw std::invalid_argument("Teleop joint must be 0..5, got " + std::to_string(joint));
  }
  if (mode != TeleopMode::kLinear && mode != TeleopMode::kJoint) {
    throw std::invalid_argument("Teleop mode must be kLinear or kJoint, got " +
                                std::to_string(static_cast<int>(mode)));
  }
  config_ = config;
  loss_limit_ns_ = SecondsToNs(config.disengage_after_loss_s);
  stale_ns_ = SecondsToNs(config.stale_frame_timeout_s);
  mode_ = mode;
  joint_ = joint;
  Disengage();
  has_fresh_ = false;
  last_fresh_ = 0;
}

void Teleop::Disengage() noexcept {
  engaged_ = false;
  losing_ = false;
  lost_since_ = 0;
  speed_scale_ = 0.0;
}

MotionRequest Teleop::Update(const Gestures& g, TimeNs now) noexcept {
  // hands are tracked only with both hands in a recent frame
  if (g.frame_fresh) {
    has_fresh_ = true;
    last_fresh_ = now;
  }
  const bool tracking = g.tracking && has_fresh_ && now - last_fresh_ <= stale_ns_;

  // a clap toggles engagement; engaging captures the origin
  if (g.clap) {
    if (engaged_) {
      Disengage();
    } else if (tracking && g.sphere.valid) {
      engaged_ = true;
      losing_ = false;
      origin_center_ = g.sphere.center;
      origin_rotation_ = g.sphere.rotation;
    }
  }

  // tracking loss holds at once and disengages when it lasts too long
  if (!tracking) {
    if (engaged_) {
      if (!losing_) {
        losing_ = true;
        lost_since_ = now;
      }
      if (now - lost_since_ > loss_limit_ns_) Disengage();
    }
    speed_scale_ = 0.0;
    return Hold();
  }
  losing_ = false;

  // not engaged, or the left fist stops motion (engagement kept)
  if (!engaged_ || g.left_fist || !g.sphere.valid) {
    speed_scale_ = 0.0;
    return Hold();
  }
  return mode_ == TeleopMode::kJoint ? Joint(g) : Linear(g);
}

MotionRequest Teleop::Hold() const noexcept {
  MotionRequest r;
  r.kind = MotionKind::kHold;
  r.legacy_jogbyjoint = mode_ == TeleopMode::kJoint ? joint_ + 1 : 0;
  return r;
}

double Teleop::Modulation(const Gestures& g) const noexcept {
  return config_.sphere_modulation ? g.sphere.size / config_.modulation_reference_m : 1.0;
}

MotionRequest Teleop::Linear(const Gestures& g) noexcept {
  const double scale = CartesianSpeedFactor(config_) * Modulation(g);
  speed_scale_ = scale;
  const double v = config_.base_linear_speed_mps * scale;
  const double w = config_.base_angular_speed_radps * scale;

  // sphere offsets from the origin, mapped into the robot base frame
  const Vector3d d = g.sphere.center - origin_center_;
  Vector3d a;
  for (int i = 0; i < 3; ++i) a[i] = WrapAngle(g.sphere.rotation[i] - origin_rotation_[i]);
  Vector6d offset;
  offset << d.z(), d.x(), d.y(), a.z(), a.x(), -a.y();

  // each axis past its band moves at the constant jog speed
  MotionRequest r;
  r.kind = MotionKind::kTwist;
  for (int i = 0; i < 6; ++i) {
    const bool rot = i >= 3;
    const double half_band =
        rot ? config_.dead_band_rotation_rad : config_.dead_band_translation_m;
    const double axis = JogAxis(offset[i], half_band, rot ? w : v);
    r.twist[i] = config_.dimension_enabled[i] ? axis : 0.0;
    r.legacy_data[i] = r.twist[i];
  }
  r.legacy_jogbyjoint = 0;
  return r;
}

MotionRequest Teleop::Joint(const Gestures& g) noexcept {
  const double scale = JointSpeedFactor(config_) * Modulation(g);
  speed_scale_ = scale;

  // tilting both hands up or down past the threshold jogs the selected joint
  const double pitch = WrapAngle(g.sphere.rotation.x() - origin_rotation_.x());
  const double qd =
      JogAxis(pitch, config_.joint_tilt_threshold_rad, config_.base_joint_speed_radps * scale);
  MotionRequest r;
  r.kind = MotionKind::kJointVelocity;
  r.joint_velocity[joint_] = qd;
  r.legacy_data[joint_] = qd;
  r.legacy_jogbyjoint = joint_ + 1;
  return r;
}

}  // namespace handjog::teleop
