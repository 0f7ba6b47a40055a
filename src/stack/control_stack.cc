#include "stack/control_stack.h"

#include <algorithm>
#include <stdexcept>

namespace handjog::stack {

void ControlStack::Configure(const StackConfig& config) {
  if (!(config.period_s > 0.0)) throw std::invalid_argument("period_s must be positive");
  if (!(config.stale_input_s > 0.0)) throw std::invalid_argument("stale_input_s must be positive");
  if (!(config.softener_s >= 0.0)) throw std::invalid_argument("softener_s must not be negative");
  config_ = config;
  gestures_.Configure(config.gestures);
  teleop_.Configure(config.teleop, config.mode, config.joint);
  safety_.Configure(config.robot, config.safety, config.period_s);
  teach_.Configure(config.robot, config.safety, config.period_s, config.max_record_s);
  result_ = StepResult{};
}

void ControlStack::Start(const RobotState& state, TimeNs now) noexcept {
  safety_.Reset(state);
  last_fresh_ = now;
  ever_fresh_ = false;
  was_tracking_ = false;
  tracked_before_ = false;
  ramping_ = false;
  link_lost_ = !state.valid;
}

double ControlStack::Softener(TimeNs now, bool tracking) noexcept {
  // after a loss of tracking, ramp linearly from zero to full over softener_s
  if (tracking && !was_tracking_ && tracked_before_) {
    ramping_ = true;
    ramp_start_ = now;
  }
  if (tracking) tracked_before_ = true;
  was_tracking_ = tracking;
  if (!ramping_) return 1.0;
  const double t = NsToSeconds(now - ramp_start_);
  if (config_.softener_s <= 0.0 || t >= config_.softener_s) {
    ramping_ = false;
    return 1.0;
  }
  return t / config_.softener_s;
}

const StepResult& ControlStack::Step(TimeNs now, const HandFrame* fresh_frame,
                                     const RobotState& state) noexcept {
  StepResult& r = result_;
  r.status = StepStatus{};
  // the robot link came back: resynchronise the reference with where the robot is
  if (state.valid && link_lost_) safety_.Reset(state);
  link_lost_ = !state.valid;
  const Gestures& g = gestures_.Update(fresh_frame);
  r.gestures = g;
  if (g.frame_fresh) {
    last_fresh_ = now;
    ever_fresh_ = true;
  } else if (fresh_frame != nullptr) {
    r.status.Raise(SafetyCode::kHaltInvalidInput);
  }
  const bool stale = now - last_fresh_ > SecondsToNs(config_.stale_input_s);
  r.request = teleop_.Update(g, now);
  r.softener = Softener(now, g.tracking && !stale);
  MotionRequest request = r.request;
  // teaching mode: claps start/stop a recording; a playback supplies the request
  // (it runs without the hands, so neither stale input nor the softener holds it)
  const bool playing =
      teach_.BeforeFilter(teleop_.teach_request().action == teleop::TeachAction::kRecord, g.clap,
                          link_lost_, safety_.reference(), &request);
  if (playing) r.softener = 1.0;
  if (stale && !playing && request.kind != MotionKind::kHold) {
    request.kind = MotionKind::kHold;
  }
  if (stale && !playing) r.status.Raise(SafetyCode::kHaltStaleInput);
  // no robot state: hold and disengage, so motion resumes only after a fresh clap
  if (link_lost_) {
    teleop_.Disengage();
    request.kind = MotionKind::kHold;
    r.status.Raise(SafetyCode::kHaltLinkLost);
  }
  safety_.Filter(request, r.softener, now, &r.command, &r.status);
  teach_.AfterFilter(r.command);
  r.teach_status = teach_.status();
  r.engaged = teleop_.engaged();
  r.mode = teleop_.mode();
  r.speed_scale = teleop_.speed_scale();
  r.joint = teleop_.selected_joint();
  r.clutched = teleop_.clutched();
  r.notice = teleop_.notice();
  r.teach = teleop_.teach_request();
  r.options = teleop_.config();
  // the menu as the screen shows it
  const teleop::Menu& menu = teleop_.menu();
  r.menu.id = menu.current();
  for (int f = 0; f < teleop::kMenuFingers; ++f) {
    r.menu.items[f] = menu.item(f);
    r.menu.active[f] = teleop::ItemActive(r.menu.items[f], r.options, r.joint);
  }
  r.menu.page = menu.page();
  r.menu.page_count = menu.page_count();
  return r;
}

const char* ModeName(teleop::TeleopMode mode) noexcept {
  switch (mode) {
    case teleop::TeleopMode::kLinear: return "linear";
    case teleop::TeleopMode::kJoint: return "joint";
    case teleop::TeleopMode::kImitation: return "imitation";
    case teleop::TeleopMode::kIdle: return "menu";
  }
  return "unknown";
}

}  // namespace handjog::stack
