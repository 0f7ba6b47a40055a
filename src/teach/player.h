#pragma once
// Player: replays an action as a position trajectory through the cell's
// SafetyFilter. Start plans the safe joint-space approach from the current pose to
// the action's first sample (JointBlend) and appends the action; each Next turns
// the next target into a joint velocity request that follows it,
//   qd = (q[k+1] - q[k]) / period + gain * (q[k] - q_ref),
// clamped to the joint speed limits, with the gripper target as grab/release. The
// request goes through SafetyFilter::Filter like any other, so the walls, zones,
// limits and acceleration bound of the cell hold whatever the file says: a replayed
// action can slow or stop, never breach.
// Start allocates (configure time); Next is noexcept and allocation-free.

#include <vector>

#include "core/motion.h"
#include "kinematics/robot_model.h"
#include "safety/safety_config.h"
#include "teach/action.h"
#include "teach/trajectory.h"

namespace handjog::teach {

class Player {
 public:
  void Configure(const kinematics::RobotModel& model, const safety::SafetyConfig& safety,
                 double period_s, double gain_per_s = 20.0);
  // Plans approach + action (throws InputError when the action's period differs from
  // the control period). `action` is played as is (TimeScaled first for a scale).
  void Start(const Action& action, const Vector6d& q_now, double gripper_now);
  void Stop() noexcept { active_ = false; }

  // The request for this cycle from the filter's reference `q_ref`; kHold once done.
  MotionRequest Next(const Vector6d& q_ref) noexcept;

  bool active() const { return active_; }
  // Index of the next target, the approach's sample count, total samples.
  std::size_t index() const { return index_; }
  std::size_t approach_samples() const { return approach_; }
  const std::vector<ActionSample>& plan() const { return plan_; }

 private:
  kinematics::RobotModel model_;
  MotionLimits limits_{};
  Vector6d speed_limit_ = Vector6d::Zero();
  double period_s_ = 0.004;
  double gain_ = 20.0;
  std::vector<ActionSample> plan_;
  std::size_t index_ = 0;
  std::size_t approach_ = 0;
  bool active_ = false;
};

}  // namespace handjog::teach
