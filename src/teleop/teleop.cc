#include "teleop/teleop.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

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

MenuId MenuOfMode(TeleopMode mode) {
  switch (mode) {
    case TeleopMode::kLinear: return MenuId::kLinear;
    case TeleopMode::kJoint: return MenuId::kJointJog;
    case TeleopMode::kImitation: return MenuId::kImitation;
    case TeleopMode::kIdle: break;
  }
  return MenuId::kMain;
}

}  // namespace

TeleopMode ModeOfMenu(MenuId id) noexcept {
  switch (id) {
    case MenuId::kLinear: return TeleopMode::kLinear;
    case MenuId::kJointJog: return TeleopMode::kJoint;
    case MenuId::kImitation: return TeleopMode::kImitation;
    default: return TeleopMode::kIdle;
  }
}

const char* NoticeText(Notice n) noexcept {
  switch (n) {
    case Notice::kNone: return "";
    case Notice::kEnterMotionMode: return "enter a motion mode to start (clap ignored)";
    case Notice::kDisengagedByLoss: return "hands lost too long: clap to start again";
    case Notice::kNoGripperInJointMode: return "no gripper in joint mode: motion stopped";
  }
  return "";
}

bool ItemActive(const MenuItem& item, const TeleopConfig& c, int selected_joint) noexcept {
  switch (item.action) {
    case ItemAction::kSelectJoint: return item.arg == selected_joint;
    case ItemAction::kToggleModulation: return c.sphere_modulation;
    case ItemAction::kSetSpeed: return item.arg == static_cast<int>(c.speed);
    case ItemAction::kSetScaling: return item.arg == static_cast<int>(c.scaling);
    case ItemAction::kToggleDimension:
      return item.arg >= 0 && item.arg < 6 && c.dimension_enabled[item.arg];
    case ItemAction::kToggleSingleLock: return c.single_dimension_lock;
    case ItemAction::kTogglePlane: return c.plane_control;
    case ItemAction::kToggleThumbs: return c.thumb_gestures;
    default: return false;
  }
}

void Teleop::Configure(const TeleopConfig& config, TeleopMode mode, int joint) {
  ValidateTeleopConfig(config);
  if (joint < 0 || joint >= kNumJoints) {
    throw std::invalid_argument("Teleop joint must be 0..5, got " + std::to_string(joint));
  }
  if (static_cast<int>(mode) > static_cast<int>(TeleopMode::kIdle)) {
    throw std::invalid_argument("Teleop mode must be kLinear, kJoint, kImitation or kIdle, got " +
                                std::to_string(static_cast<int>(mode)));
  }
  config_ = config;
  loss_limit_ns_ = SecondsToNs(config.disengage_after_loss_s);
  mode_ = mode;
  menu_.Reset(MenuOfMode(mode));
  joint_ = joint;
  Disengage();
  has_fresh_ = false;
  has_last_now_ = false;
  notice_ = Notice::kNone;
  teach_ = TeachRequest{};
}

void Teleop::Disengage() noexcept {
  engaged_ = false;
  losing_ = false;
  lost_since_ = 0;
  speed_scale_ = 0.0;
  RestartImitation();
}

void Teleop::RestartImitation() noexcept {
  has_prev_ = false;
  v_raw_.setZero();
  v_filtered_.setZero();
}

void Teleop::Engage(const Gestures& g) noexcept {
  engaged_ = true;
  losing_ = false;
  origin_center_ = g.sphere.center;
  origin_rotation_ = g.sphere.rotation;
  origin_right_pitch_ = g.hand_rotation[1].x();
  RestartImitation();
  if (notice_ == Notice::kDisengagedByLoss) notice_ = Notice::kNone;
}

void Teleop::ApplyTap(int finger) noexcept {
  const MenuEvent e = menu_.Tap(finger);
  teach_ = e.teach;
  // options change at once
  const auto arg = e.arg;
  switch (e.action) {
    case ItemAction::kSelectJoint:
      if (arg >= 0 && arg < kNumJoints) joint_ = arg;
      break;
    case ItemAction::kToggleModulation: config_.sphere_modulation = !config_.sphere_modulation; break;
    case ItemAction::kSetSpeed: config_.speed = static_cast<SpeedOption>(arg); break;
    case ItemAction::kSetScaling: config_.scaling = static_cast<ImitationScaling>(arg); break;
    case ItemAction::kToggleDimension:
      if (arg >= 0 && arg < 6) config_.dimension_enabled[arg] = !config_.dimension_enabled[arg];
      break;
    case ItemAction::kToggleSingleLock:
      config_.single_dimension_lock = !config_.single_dimension_lock;
      break;
    case ItemAction::kTogglePlane: config_.plane_control = !config_.plane_control; break;
    case ItemAction::kToggleThumbs: config_.thumb_gestures = !config_.thumb_gestures; break;
    default: break;
  }
  // entering or leaving a motion mode stops motion
  const TeleopMode mode = ModeOfMenu(menu_.current());
  if (mode != mode_) {
    mode_ = mode;
    Disengage();
    if (mode != TeleopMode::kIdle && notice_ == Notice::kEnterMotionMode) notice_ = Notice::kNone;
  }
}

MotionRequest Teleop::Update(const Gestures& g, TimeNs now, bool input_stale) noexcept {
  teach_ = TeachRequest{};
  const double dt_s = has_last_now_ ? NsToSeconds(now - last_now_) : 0.0;
  has_last_now_ = true;
  last_now_ = now;

  // taps drive the menu
  if (g.tap >= 0) ApplyTap(g.tap);

  // hands are tracked only with both hands in a recent frame: a silent sensor (the
  // watchdog's stale input) is a loss even though the last frame had both hands
  if (g.frame_fresh) has_fresh_ = true;
  const bool tracking = g.tracking && has_fresh_ && !input_stale;

  // a clap toggles engagement in a motion mode; engaging captures the origin
  if (g.clap) {
    if (mode_ == TeleopMode::kIdle) {
      notice_ = Notice::kEnterMotionMode;
    } else if (engaged_) {
      Disengage();
    } else if (tracking && g.sphere.valid) {
      Engage(g);
    }
  }

  // tracking loss holds at once and disengages when it lasts too long
  if (!tracking) {
    if (engaged_) {
      if (!losing_) {
        losing_ = true;
        lost_since_ = now;
      }
      if (now - lost_since_ > loss_limit_ns_) {
        Disengage();
        notice_ = Notice::kDisengagedByLoss;
      }
    }
    // imitation re-references when the hands come back
    RestartImitation();
    clutched_ = false;
    speed_scale_ = 0.0;
    return Hold();
  }
  losing_ = false;
  if (notice_ == Notice::kNoGripperInJointMode && !g.left_fist) notice_ = Notice::kNone;

  if (!engaged_ || !g.sphere.valid || mode_ == TeleopMode::kIdle) {
    clutched_ = false;
    speed_scale_ = 0.0;
    return Hold();
  }
  // the left fist stops motion (engagement kept); it drives the gripper outside joint mode
  if (g.left_fist) {
    clutched_ = false;
    speed_scale_ = 0.0;
    RestartImitation();
    if (mode_ == TeleopMode::kJoint) {
      notice_ = Notice::kNoGripperInJointMode;
      return Hold();
    }
    return Gripper(g);
  }
  switch (mode_) {
    case TeleopMode::kJoint: return Joint(g);
    case TeleopMode::kImitation: return Imitation(g, dt_s);
    default: return Linear(g);
  }
}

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
