#include "scenario/live_loop.h"

#include <algorithm>
#include <thread>

namespace handjog::scenario {

LiveStats RunLiveLoop(stack::ControlStack& stack, hand::HandSource& source,
                      backend::SimBackend& twin, const LiveOptions& options,
                      const std::vector<LoopObserver*>& observers,
                      backend::RobotBackend* link) {
  using Clock = std::chrono::steady_clock;
  const auto wall = [&options]() -> TimeNs {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - options.origin)
        .count();
  };
  LiveStats stats;
  LiveStatus& st = stats.last;
  HandFrame frame;

  // the twin's clock runs from the first deadline on
  const TimeNs start = std::max<TimeNs>(wall(), 0);
  const TimeNs twin_offset = start - twin.time();
  backend::RobotBackend& robot = link != nullptr ? *link : twin;
  stack.Start(robot.ReadState(), start);
  const TimeNs dt = twin.timestep();
  const int tcp = twin.tcp_site();
  TimeNs deadline = start;
  TimeNs next_status = start + kNsPerSecond;

  for (;;) {
    // wait for the deadline (absolute: no drift), then catch the physics up to it
    std::this_thread::sleep_until(options.origin + std::chrono::nanoseconds(deadline));
    const TimeNs late = wall() - deadline;
    st.max_lateness = std::max(st.max_lateness, late);
    if (late >= options.period) ++st.late_cycles;
    while (link == nullptr && twin.time() + twin_offset + dt <= deadline) {
      twin.Step();
      ++stats.physics_steps;
      for (LoopObserver* o : observers) o->OnPhysicsStep(twin);
    }

    // one control cycle at the deadline
    const bool fresh = source.Poll(deadline, &frame);
    const RobotState state = robot.ReadState();
    if (link != nullptr && state.valid) twin.Reset(state.position, state.gripper);  // the mirror
    const stack::StepResult& r = stack.Step(deadline, fresh ? &frame : nullptr, state);
    robot.WriteCommand(r.command);
    ++st.cycles;
    if (fresh) ++st.fresh_frames;
    for (int c = 0; c < kNumSafetyCodes; ++c)
      if (r.status.Has(static_cast<SafetyCode>(c))) ++stats.code_cycles[c];
    for (LoopObserver* o : observers) o->OnCycle(deadline, r, twin);
    // between cycles: what may change the stack outside the cycle
    if (options.between != nullptr) {
      const TimeNs before = wall();
      options.between->AfterCycle(deadline);
      st.max_between = std::max(st.max_between, wall() - before);
    }
    st.now = deadline;
    st.engaged = r.engaged;
    st.status = r.status;

    // once a second: the status
    const bool over = (options.duration > 0 && deadline - start >= options.duration) ||
                      (options.stop != nullptr && options.stop());
    if (options.on_status != nullptr && (deadline >= next_status || over)) {
      const mjData* d = twin.data();
      st.tcp = Vector3d(d->site_xpos[3 * tcp], d->site_xpos[3 * tcp + 1], d->site_xpos[3 * tcp + 2]);
      options.on_status(st, options.user);
      next_status += kNsPerSecond;
    }
    if (over) break;

    // the next deadline; whole periods already past are skipped
    deadline += options.period;
    const TimeNs now = wall();
    if (now > deadline + options.period) {
      const TimeNs missed = (now - deadline) / options.period;
      st.overruns += missed;
      deadline += missed * options.period;
    }
  }
  twin.Forward();
  return stats;
}

}  // namespace handjog::scenario
