#pragma once
// The closed loop shared by scenarios, `actions play`, the fuzz command and
// benchmarks: one simulated clock drives the hand source, the control stack and the
// twin's physics in lockstep, deterministically. Observers see every control cycle
// and every physics step (monitors, frame rendering, recorders) without the loop
// knowing what they do; they only observe. What must change the stack outside the
// cycle (the teaching mode's library host: saving, loading, planning) runs in the
// one between-cycles hook.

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

// Work between control cycles (file I/O, planning): the loop calls it once after
// every cycle, when the cycle's command is delivered and every observer has seen
// it, before any physics step or the next cycle. Unlike an observer it may change
// the stack (start a playback). Not real-time; runs on the loop's thread.
class BetweenCycles {
 public:
  virtual ~BetweenCycles() = default;
  // After the control cycle at `now` (ns, the loop's clock).
  virtual void AfterCycle(TimeNs now) = 0;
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
// step every twin timestep, `between` (if any) after every cycle. The stack must be
// configured and the twin reset; the stack is started from the twin's state.
LoopStats RunClosedLoop(stack::ControlStack& stack, hand::HandSource& source,
                        backend::SimBackend& twin, const LoopLink& link, TimeNs end,
                        TimeNs period, const std::vector<LoopObserver*>& observers,
                        BetweenCycles* between = nullptr);

}  // namespace handjog::scenario
