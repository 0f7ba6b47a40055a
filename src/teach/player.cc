#include "teach/player.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace handjog::teach {

void Player::Configure(const kinematics::RobotModel& model, const safety::SafetyConfig& safety,
                       double period_s, double gain_per_s) {
  model_ = model;
  limits_ = PlanningLimits(model, safety);
  speed_limit_ = model.max_velocity() * safety.joint_speed_scale;
  period_s_ = period_s;
  gain_ = gain_per_s;
  active_ = false;
}

void Player::Start(const Action& action, const Vector6d& q_now, double gripper_now) {
  if (action.samples.empty()) throw InputError("action \"" + action.name + "\" has no samples");
  if (std::abs(action.period_s - period_s_) > 1e-12)
    throw InputError("action \"" + action.name + "\" was taught at period " +
                     std::to_string(action.period_s) + " s, the control period is " +
                     std::to_string(period_s_) + " s");
  // the approach: a smooth, speed-limited joint interpolation to the first sample
  plan_ = JointBlend(model_, q_now, action.samples.front().q, gripper_now, limits_, period_s_);
  approach_ = plan_.size() - 1;
  plan_.pop_back();
  plan_.insert(plan_.end(), action.samples.begin(), action.samples.end());
  for (std::size_t k = 0; k < plan_.size(); ++k) plan_[k].t = static_cast<double>(k) * period_s_;
  index_ = 0;
  active_ = true;
}

MotionRequest Player::Next(const Vector6d& q_ref) noexcept {
  MotionRequest r;
  if (!active_) return r;
  if (index_ + 1 >= plan_.size()) {
    active_ = false;
    return r;
  }
  const ActionSample& now = plan_[index_];
  const ActionSample& next = plan_[index_ + 1];
  // feed-forward from the samples' own difference (what the filter integrates)
  // plus a proportional pull back onto the path when a limit held the reference back
  Vector6d qd = (next.q - now.q) / period_s_ + gain_ * (now.q - q_ref);
  for (int j = 0; j < kNumJoints; ++j) qd[j] = std::clamp(qd[j], -speed_limit_[j], speed_limit_[j]);
  r.kind = MotionKind::kJointVelocity;
  r.joint_velocity = qd;
  r.gripper = now.gripper >= 0.5 ? GripperCommand::kGrab : GripperCommand::kRelease;
  ++index_;
  return r;
}

}  // namespace handjog::teach
