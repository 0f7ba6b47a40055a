#include "teach/teach_cycle.h"

namespace handjog::teach {

void TeachCycle::Configure(const kinematics::RobotModel& model,
                           const safety::SafetyConfig& safety, double period_s,
                           double max_record_s) {
  recorder_.Configure(period_s, max_record_s);
  player_.Configure(model, safety, period_s);
  status_ = TeachStatus{};
  q_ref_.setZero();
  gripper_ = 0.0;
}

void TeachCycle::SetReference(const Vector6d& q_ref, double gripper) noexcept {
  q_ref_ = q_ref;
  gripper_ = gripper;
}

void TeachCycle::StartPlayback(const Action& action) { StartPlayback(action, q_ref_, gripper_); }

void TeachCycle::StartPlayback(const Action& action, const Vector6d& q_from, double gripper) {
  player_.Start(action, q_from, gripper);
  status_.playing = true;
}

bool TeachCycle::BeforeFilter(const TeachRequest& ask, bool clap, bool link_lost,
                              const Vector6d& q_ref, MotionRequest* request) noexcept {
  TeachStatus& s = status_;
  s.request = ask;
  s.recorded = false;
  s.play_done = false;
  s.play_stopped = false;
  s.play_sample = -1;
  // Record arms; the next clap starts, the following one ends
  if (ask.action == TeachAction::kRecord && !recorder_.recording()) s.armed = true;
  if (clap) {
    if (recorder_.recording()) {
      recorder_.Stop();
      s.recorded = true;
    } else if (s.armed) {
      s.armed = false;
      recorder_.Start();
    }
  }
  // a clap or a lost link stops a playback
  if (player_.active() && (clap || link_lost)) {
    player_.Stop();
    s.play_done = true;
    s.play_stopped = true;
  }
  bool played = false;
  if (player_.active()) {
    const MotionRequest next = player_.Next(q_ref);
    if (next.kind == MotionKind::kHold) {
      s.play_done = true;   // past the last sample: the filter holds the final pose
    } else {
      *request = next;
      played = true;
      const long i = static_cast<long>(player_.index()) - 1 -
                     static_cast<long>(player_.approach_samples());
      s.play_sample = i >= 0 ? i : -1;
    }
  }
  s.playing = played;
  return played;
}

void TeachCycle::AfterFilter(const JointCommand& command, const Vector6d& q_ref_next) noexcept {
  TeachStatus& s = status_;
  if (recorder_.recording()) {
    recorder_.Append(command);
    if (!recorder_.recording()) s.recorded = true;   // the buffer filled up
  }
  s.recording = recorder_.recording();
  s.record_samples = static_cast<long>(recorder_.size());
  SetReference(q_ref_next, command.gripper);
}

}  // namespace handjog::teach
