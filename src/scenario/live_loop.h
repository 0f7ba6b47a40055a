#pragma once
// The live loop: the same control stack as a scenario, paced by the wall clock. A
// control cycle falls due every `period` at absolute deadlines (origin + k period,
// never "sleep for a period", so delays do not accumulate); before each cycle the
// twin's physics is stepped until its clock reaches the deadline, so the twin keeps
// up with real time. A cycle that is late by a whole period or more skips the
// deadlines it missed (counted as overruns) instead of bunching up. Observers see
// every cycle and physics step exactly as in RunClosedLoop (closed_loop.h), so a
// viewer or recorder works in both, and so does the between-cycles hook: it runs
// after each cycle's command is written and its observers told, outside the timed
// cycle (the lateness of a cycle is measured at its start; a hook that takes long
// makes the next cycle late, counted like any other lateness).
//
// With a link (a LabComm LinkBackend to a robot side or the real arm), the robot is
// elsewhere: the controller reads the link's newest feedback and writes its command
// to the link, and `twin` is only a mirror, never stepped: each cycle it is posed
// at the measured joints so observers (the window, the status line) show what the
// robot reports.

#include <array>
#include <chrono>

#include "backend/sim/sim_backend.h"
#include "core/status.h"
#include "hand/hand_source.h"
#include "scenario/closed_loop.h"
#include "stack/control_stack.h"

namespace handjog::scenario {

struct LiveStatus {
  TimeNs now = 0;               // ns since origin (the loop's clock)
  long cycles = 0;
  long fresh_frames = 0;        // cycles that got a new frame, since the start
  long overruns = 0;            // deadlines skipped because a cycle was late
  long late_cycles = 0;         // cycles that started a period or more after their deadline
  TimeNs max_lateness = 0;      // worst start of a cycle after its deadline (ns)
  TimeNs max_between = 0;       // longest between-cycles hook (ns)
  bool engaged = false;
  StepStatus status;            // the last cycle's
  Vector3d tcp = Vector3d::Zero();  // the twin's TCP position (m, world)
};

struct LiveOptions {
  std::chrono::steady_clock::time_point origin = std::chrono::steady_clock::now();
  TimeNs period = 4'000'000;    // control period (ns)
  TimeNs duration = 0;          // stop at this loop time; 0: until stop() says so
  bool (*stop)() = nullptr;     // polled every cycle; true ends the loop
  // called about once a second (and at the end) from the loop's thread, between
  // cycles; may print
  void (*on_status)(const LiveStatus& status, void* user) = nullptr;
  void* user = nullptr;
  // after every cycle, outside its timing (closed_loop.h); null: none
  BetweenCycles* between = nullptr;
};

struct LiveStats {
  LiveStatus last;
  std::array<long, kNumSafetyCodes> code_cycles{};
  long physics_steps = 0;
};

// Runs until options.duration or options.stop(). The stack must be configured and
// the twin reset; the stack is started from the twin's state (with a link: from the
// link's state, which should be valid by then). The source's clock must be the
// loop's (ns since options.origin).
LiveStats RunLiveLoop(stack::ControlStack& stack, hand::HandSource& source,
                      backend::SimBackend& twin, const LiveOptions& options,
                      const std::vector<LoopObserver*>& observers,
                      backend::RobotBackend* link = nullptr);

}  // namespace handjog::scenario
