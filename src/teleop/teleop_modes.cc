// The motion modes of Teleop (teleop.h): linear commandment, joint jogging and
// specular imitation, the gripper, the options on a twist, and the hold and stop
// requests. Real-time safe: no allocation, no exception.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "teleop/teleop.h"

namespace handjog::teleop {
namespace {

constexpr double kPi = std::numbers::pi;

// angle wrapped to (-pi, pi]
double WrapAngle(double a) {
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

// sensor-frame translation and rotation -> robot twist order (control guide mapping)
Vector6d MapToRobot(const Vector3d& d, const Vector3d& a) {
  Vector6d out;
  out << d.z(), d.x(), d.y(), a.z(), a.x(), -a.y();
  return out;
}

}  // namespace

MotionRequest Teleop::Hold() const noexcept {
  MotionRequest r;
  r.kind = MotionKind::kHold;
  return r;
}

MotionRequest Teleop::Stop() const noexcept {
  MotionRequest r;
  r.kind = MotionKind::kTwist;
  return r;
}

MotionRequest Teleop::Gripper(const Gestures& g) noexcept {
  // motion stops; the right hand's tilt relative to the origin grabs or releases
  MotionRequest r = Stop();
  const double pitch = WrapAngle(g.hand_rotation[1].x() - origin_right_pitch_);
  if (pitch > config_.gripper_tilt_threshold_rad) r.gripper = GripperCommand::kGrab;
  if (pitch < -config_.gripper_tilt_threshold_rad) r.gripper = GripperCommand::kRelease;
  return r;
}

double Teleop::Modulation(const Gestures& g) const noexcept {
  return config_.sphere_modulation ? g.sphere.size / config_.modulation_reference_m : 1.0;
}

void Teleop::ApplyTwistOptions(const Gestures& g, const Vector6d& strength_in,
                               Vector6d* twist) const noexcept {
  Vector6d& t = *twist;
  Vector6d strength = strength_in;
  // dimension neglect
  for (int i = 0; i < 6; ++i) {
    if (!config_.dimension_enabled[i] || t[i] == 0.0) {
      t[i] = 0.0;
      strength[i] = 0.0;
    }
  }
  // plane control: no rotation, and the weakest translation goes
  if (config_.plane_control && config_.thumb_gestures && g.left_thumb_shift) {
    int weakest = 0;
    for (int i = 1; i < 3; ++i)
      if (strength[i] < strength[weakest]) weakest = i;
    t[weakest] = 0.0;
    strength[weakest] = 0.0;
    for (int i = 3; i < 6; ++i) {
      t[i] = 0.0;
      strength[i] = 0.0;
    }
  }
  // single-dimension lock: only the strongest component survives
  if (config_.single_dimension_lock && config_.thumb_gestures && g.right_thumb_shift) {
    int strongest = 0;
    for (int i = 1; i < 6; ++i)
      if (strength[i] > strength[strongest]) strongest = i;
    for (int i = 0; i < 6; ++i)
      if (i != strongest) t[i] = 0.0;
  }
}

MotionRequest Teleop::Linear(const Gestures& g) noexcept {
  const double scale = CartesianSpeedFactor(config_) * Modulation(g);
  speed_scale_ = scale;
  const double v = config_.base_linear_speed_mps * scale;
  const double w = config_.base_angular_speed_radps * scale;

  // sphere offsets from the origin, mapped into the robot base frame
  Vector3d a;
  for (int i = 0; i < 3; ++i) a[i] = WrapAngle(g.sphere.rotation[i] - origin_rotation_[i]);
  const Vector6d offset = MapToRobot(g.sphere.center - origin_center_, a);

  // each axis past its band moves at the constant jog speed
  MotionRequest r;
  r.kind = MotionKind::kTwist;
  Vector6d strength;
  for (int i = 0; i < 6; ++i) {
    const bool rot = i >= 3;
    const double half_band =
        rot ? config_.dead_band_rotation_rad : config_.dead_band_translation_m;
    r.twist[i] = JogAxis(offset[i], half_band, rot ? w : v);
    strength[i] = std::abs(offset[i]) / std::max(half_band, 1e-9);
  }
  ApplyTwistOptions(g, strength, &r.twist);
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
  return r;
}

MotionRequest Teleop::Imitation(const Gestures& g, double dt_s) noexcept {
  MotionRequest r = Stop();
  // the right fist is the clutch: frozen while closed, re-referenced on opening
  if (g.right_fist) {
    clutched_ = true;
    speed_scale_ = 0.0;
    RestartImitation();
    return r;
  }
  clutched_ = false;
  const double scaling = ImitationScalingFactor(config_);
  const double gain = scaling * Modulation(g);
  speed_scale_ = gain;

  // the pose change since the last frame used, over this cycle, is the raw velocity:
  // a cycle without a new frame adds no motion, so the commanded displacement sums to
  // the hands' displacement exactly whatever the frame and cycle rates
  v_raw_.setZero();
  if (g.frame_fresh) {
    if (has_prev_ && dt_s > 0.0) {
      Vector3d da;
      for (int i = 0; i < 3; ++i) da[i] = WrapAngle(g.sphere.rotation[i] - prev_rotation_[i]);
      const Vector6d d = MapToRobot(g.sphere.center - prev_center_, da);
      v_raw_.head<3>() = d.head<3>() * (gain / dt_s);
      v_raw_.tail<3>() = d.tail<3>() * (scaling / dt_s);
    }
    has_prev_ = true;
    prev_center_ = g.sphere.center;
    prev_rotation_ = g.sphere.rotation;
  }

  // first-order low-pass, one step per control cycle
  const double alpha = 1.0 - std::exp(-2.0 * kPi * config_.imitation_cutoff_hz * dt_s);
  v_filtered_ += alpha * (v_raw_ - v_filtered_);

  r.twist = v_filtered_;
  Vector6d strength;
  for (int i = 0; i < 6; ++i) {
    const double base =
        i < 3 ? config_.base_linear_speed_mps : config_.base_angular_speed_radps;
    strength[i] = std::abs(r.twist[i]) / std::max(base, 1e-9);
  }
  ApplyTwistOptions(g, strength, &r.twist);
  return r;
}

}  // namespace handjog::teleop
