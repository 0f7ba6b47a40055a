#pragma once
// SafetyFilter: every limit between a MotionRequest and the JointCommand sent to the
// robot, as a chain of small stages (each pure, each raising its status code):
//   input check -> softener -> Cartesian speed cap -> walls (TCP, with one-cycle
//   prediction) -> damped least squares IK -> joint position limits -> common joint
//   speed scale -> acceleration bound -> final Cartesian re-check (walls win over
//   smoothness) -> integration to a position reference.
// The filter always produces a command, "hold" when nothing else is safe.
// Configure may allocate and throw; Filter is noexcept and allocation-free.

#include "core/motion.h"
#include "core/status.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "safety/safety_config.h"

namespace handjog::safety {

class SafetyFilter {
 public:
  // The model and config are copied. `period_s` is the control period.
  void Configure(const kinematics::RobotModel& model, const SafetyConfig& config,
                 double period_s);

  // Starts integrating from the measured state (call before the first Filter and
  // whenever the reference must be re-synchronised, e.g. on engage).
  void Reset(const RobotState& state) noexcept;

  // One cycle. `softener` in [0, 1] scales the request (tracking ramp-in).
  // Writes the command for this cycle and raises status codes into *status.
  void Filter(const MotionRequest& request, double softener, TimeNs now,
              JointCommand* command, StepStatus* status) noexcept;

  const SafetyConfig& config() const { return config_; }
  const kinematics::RobotModel& model() const { return model_; }
  // The reference the filter integrates (rad).
  const Vector6d& reference() const { return q_ref_; }
  // The TCP position of the reference (m, base frame), from the last cycle.
  Vector3d tcp_position() const { return frames_.tcp.translation(); }
  bool configured() const { return configured_; }

 private:
  // Joint-space stages shared by twist and joint requests.
  void LimitJoints(Vector6d* qd, StepStatus* status) const noexcept;
  void RecheckCartesian(Vector6d* qd, StepStatus* status) const noexcept;

  kinematics::RobotModel model_;
  SafetyConfig config_;
  double period_s_ = 0.004;
  Vector6d joint_speed_limit_ = Vector6d::Zero();
  Vector6d q_ref_ = Vector6d::Zero();
  Vector6d qd_prev_ = Vector6d::Zero();   // the last cycle's commanded velocity
  double gripper_ref_ = 0.0;
  kinematics::ChainFrames frames_{};
  bool configured_ = false;
};

}  // namespace handjog::safety
