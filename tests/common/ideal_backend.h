#pragma once
// IdealBackend: the stack tests' robot (ros2_control's mock hardware): a
// RobotBackend whose state follows every command ideally. After WriteCommand the
// state is where the command's reference reaches after one control period,
//   position = command.position + command.velocity * period,
// moving at the commanded velocity, with the commanded gripper and the command's
// stamp. No dynamics, no limits, no delay: what a stack test sees is the stack's
// own doing. Real-time safe, like any backend. Self-contained (header only).
//
// DriveIdeal runs the stack in lockstep against it: a control cycle every period
// from t = 0 to `end` inclusive, the source's newest frame in, the command out,
// f(now, result) after each cycle.

#include "backend/robot_backend.h"
#include "core/motion.h"
#include "core/types.h"
#include "hand/hand_source.h"
#include "stack/control_stack.h"

namespace handjog::testing {

class IdealBackend final : public backend::RobotBackend {
 public:
  // Starts at joint positions `q` (rad), at rest, gripper open; `period_s` is the
  // control period the commands are integrated over.
  IdealBackend(const Vector6d& q, double period_s) : period_s_(period_s) {
    state_.position = q;
    state_.valid = true;
  }

  RobotState ReadState() noexcept override { return state_; }

  void WriteCommand(const JointCommand& command) noexcept override {
    state_.position = command.position + command.velocity * period_s_;
    state_.velocity = command.velocity;
    state_.gripper = command.gripper;
    state_.stamp = command.stamp;
  }

  // A link that drops (false) and comes back (true): ReadState's validity.
  void set_valid(bool valid) noexcept { state_.valid = valid; }
  const RobotState& state() const { return state_; }

 private:
  RobotState state_;
  double period_s_;
};

template <class F>
void DriveIdeal(stack::ControlStack& stack, hand::HandSource& source, IdealBackend& robot,
                TimeNs end, TimeNs period, F f) {
  HandFrame frame;
  stack.Start(robot.ReadState(), 0);
  for (TimeNs now = 0; now <= end; now += period) {
    const bool fresh = source.Poll(now, &frame);
    const stack::StepResult& r = stack.Step(now, fresh ? &frame : nullptr, robot.ReadState());
    robot.WriteCommand(r.command);
    f(now, r);
  }
}

}  // namespace handjog::testing
