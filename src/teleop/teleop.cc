// Teleop's menu, the options it sets, engagement and tracking loss: one Update.
// The motion modes themselves and the requests they make are in teleop_modes.cc.

#include "teleop/teleop.h"

#include <stdexcept>
#include <string>

namespace handjog::teleop {
namespace {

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

}  // namespace handjog::teleop
