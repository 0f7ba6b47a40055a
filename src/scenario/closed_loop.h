#pragma once
// The closed loop shared by scenarios, the fuzz command and benchmarks: one
// simulated clock drives the hand source, the control stack and the twin's
// physics in lockstep, deterministically. Observers see every control cycle and
// every physics step (monitors, frame rendering, recorders) without the loop
// knowing what they do.

#include <array>
#include <functional>
#include <vector>

#include "backend/robot_backend.h"
#include "backend/sim/sim_backend.h"
#include "core/status.h"
#include "hand/hand_source.h"
#include "stack/control_stack.h"

namespace handjog::scenario {

class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  // After the control cycle at `now` and its command's delivery.
  virtual void OnCycle(TimeNs now, const stack::StepResult& step,
                       const backend::SimBackend& twin) {
    (void)now, (void)step, (void)twin;
  }
  // After every physics step (the twin's clock has advanced).
  virtual void OnPhysicsStep(const backend::SimBackend& twin) { (void)twin; }
};

// How the controller reaches the twin. Default: in-process, the twin is the
// controller's backend. A link (LabComm) sets `controller` to its own backend and
// the two hooks that move one command and one state sample across the wire.
struct LoopLink {
  backend::RobotBackend* controller = nullptr;  // null: the twin itself
  std::function<void()> deliver_command;        // after the controller wrote its command
  std::function<void()> deliver_state;          // before the controller reads the state
};

struct LoopStats {
  long cycles = 0;
  long engaged_cycles = 0;
  std::array<long, kNumSafetyCodes> code_cycles{};  // cycles each code was raised in
};

// Runs from t = 0 to `end` inclusive: a control cycle every `period`, a physics
// step every twin timestep. The stack must be configured and the twin reset; the
// stack is started from the twin's state.
LoopStats RunClosedLoop(stack::ControlStack& stack, hand::HandSource& source,
                        backend::SimBackend& twin, const LoopLink& link, TimeNs end,
                        TimeNs period, const std::vector<LoopObserver*>& observers);

}  // namespace handjog::scenario
