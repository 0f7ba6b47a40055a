#include "stack/control_stack.h"

#include <stdexcept>

namespace handjog::stack {

void ControlStack::Configure(const StackConfig& config) {
  if (!(config.period_s > 0.0)) throw std::invalid_argument("period_s must be positive");
  watchdog_.Configure(config.watchdog);
  config_ = config;
  gestures_.Configure(config_.gestures);
  teleop_.Configure(config_.teleop, config_.mode, config_.joint);
  safety_.Configure(config_.robot, config_.safety, config_.period_s);
  state_check_.Configure(config_.robot.max_velocity(), config_.period_s, config_.state_check);
  teach_.Configure(config_.robot, config_.safety, config_.period_s, config_.max_record_s);
  result_ = StepResult{};
}

void ControlStack::Start(const RobotState& state, TimeNs now) noexcept {
  safety_.Reset(state);
  watchdog_.Start(now, state.valid);
  state_check_.Start(state, now);
  teach_.SetReference(safety_.reference(), result_.command.gripper);
}

const StepResult& ControlStack::Step(TimeNs now, const HandFrame* fresh_frame,
                                     const RobotState& state) noexcept {
  StepResult& r = result_;
  r.status = StepStatus{};
  const Gestures& g = gestures_.Update(fresh_frame);
  r.gestures = g;
  if (!g.frame_fresh && fresh_frame != nullptr) r.status.Raise(SafetyCode::kHaltInvalidInput);
  // supervision: stale input, the softener, the robot link
  const safety::InputVerdict& w = watchdog_.Update(now, g.frame_fresh, g.tracking, state.valid);
  // the measured state against the last one: a jump is a fault of the robot side
  const safety::StateVerdict& sv = state_check_.Update(now, state);
  // the robot link came back, or its state is consistent again after a jump:
  // resynchronise the reference with where the robot is
  if (w.link_back || sv.resync) safety_.Reset(state);
  // teleop counts stale input as tracking lost: the watchdog's one limit
  r.request = teleop_.Update(g, now, w.stale);
  r.softener = w.softener;
  MotionRequest request = r.request;
  // teaching mode: claps start/stop a recording; a playback supplies the request
  // (it runs without the hands, so neither stale input nor the softener holds it)
  const bool playing = teach_.BeforeFilter(teleop_.teach_request(), g.clap, w.link_lost || sv.inconsistent,
                                           safety_.reference(), &request);
  if (playing) r.softener = 1.0;
  if (w.stale && !playing) {
    request.kind = MotionKind::kHold;
    r.status.Raise(SafetyCode::kHaltStaleInput);
  }
  // no robot state: hold and disengage, so motion resumes only after a fresh clap
  if (w.link_lost) {
    teleop_.Disengage();
    request.kind = MotionKind::kHold;
    r.status.Raise(SafetyCode::kHaltLinkLost);
  }
  // a state that jumped: hold at the reference and disengage, so motion resumes only
  // after the state is consistent again and a fresh clap
  if (sv.inconsistent) {
    teleop_.Disengage();
    request.kind = MotionKind::kHold;
    r.status.Raise(SafetyCode::kHaltInconsistentState);
  }
  safety_.Filter(request, r.softener, now, &r.command, &r.status);
  teach_.AfterFilter(r.command, safety_.reference());
  r.teach_status = teach_.status();
  r.engaged = teleop_.engaged();
  r.mode = teleop_.mode();
  r.speed_scale = teleop_.speed_scale();
  r.joint = teleop_.selected_joint();
  r.clutched = teleop_.clutched();
  r.notice = teleop_.notice();
  r.menu = teleop_.menu();
  r.options = teleop_.config();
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
