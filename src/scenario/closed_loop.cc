#include "scenario/closed_loop.h"

namespace handjog::scenario {

LoopStats RunClosedLoop(stack::ControlStack& stack, hand::HandSource& source,
                        backend::SimBackend& twin, const LoopLink& link, TimeNs end,
                        TimeNs period, const std::vector<LoopObserver*>& observers,
                        BetweenCycles* between) {
  backend::RobotBackend& robot = link.controller ? *link.controller : twin;
  LoopStats stats;
  HandFrame frame;
  if (link.deliver_state) link.deliver_state();
  stack.Start(robot.ReadState(), 0);
  const TimeNs dt = twin.timestep();
  TimeNs next_control = 0;
  for (TimeNs now = 0; now <= end; now += dt) {
    if (now >= next_control) {
      // one control cycle: newest frame and state in, one command out
      const bool fresh = source.Poll(now, &frame);
      if (link.deliver_state && now > 0) link.deliver_state();
      const stack::StepResult& r = stack.Step(now, fresh ? &frame : nullptr, robot.ReadState());
      robot.WriteCommand(r.command);
      if (link.deliver_command) link.deliver_command();
      ++stats.cycles;
      if (r.engaged) ++stats.engaged_cycles;
      for (int c = 0; c < kNumSafetyCodes; ++c)
        if (r.status.Has(static_cast<SafetyCode>(c))) ++stats.code_cycles[c];
      for (LoopObserver* o : observers) o->OnCycle(now, r, twin);
      // between cycles: what may change the stack outside the cycle
      if (between != nullptr) between->AfterCycle(now);
      next_control += period;
    }
    if (now == end) break;
    twin.Step();
    for (LoopObserver* o : observers) o->OnPhysicsStep(twin);
  }
  // derived quantities consistent with the final state
  twin.Forward();
  return stats;
}

}  // namespace handjog::scenario
