#pragma once
// RobotBackend: what the control cycle talks to, the MuJoCo twin or a real robot
// behind a link. Both calls are real-time safe: no blocking, no allocation.

#include "core/motion.h"

namespace handjog::backend {

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  // The latest measured state (joint positions, velocities, gripper).
  virtual RobotState ReadState() noexcept = 0;
  // The command for the coming control cycle.
  virtual void WriteCommand(const JointCommand& command) noexcept = 0;
};

}  // namespace handjog::backend
