#pragma once
// Monitors judge a scenario from the simulator's ground truth — MuJoCo's qpos,
// site positions and velocities, contacts — never from the controller's own
// kinematics, so a bug in the stack cannot hide itself.
//
// Kinds and units (ExpectationSpec fields):
//   wall_stop        the point never crosses plane vwall_<wall> by more than `limit` mm
//                    and ends at rest (< 1 mm/s) within `limit2` mm of it
//   no_contact       no contact between a robot geom and `geoms` (all others if empty)
//   joint_range      every joint stays inside its MJCF range (excess <= `limit` deg)
//   joint_limit_stop joint `joint` ends at rest within `limit` deg inside its `side`
//                    limit (default: the safety config's joint margin) and never beyond
//   tcp_speed_max    the TCP's speed never exceeds `limit` mm/s
//   moved            the point ends at least `limit` mm from where it started
//   physics_ok       (always added) no MuJoCo warning, every qpos finite

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "backend/sim/sim_backend.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {

struct ExpectationResult {
  std::string name;       // kind plus its subject, e.g. "wall_stop(front)"
  bool passed = false;
  double measured = 0.0;
  double limit = 0.0;
  std::string unit;
  std::string detail;     // one line: what was seen
  std::vector<std::pair<std::string, double>> figures;  // more measured numbers
};

class Monitor {
 public:
  virtual ~Monitor() = default;
  // Called after every physics step with the backend's ground truth.
  virtual void Observe(const backend::SimBackend& sim) = 0;
  // Called once at the end (state made consistent with mj_forward).
  virtual ExpectationResult Finish(const backend::SimBackend& sim) = 0;
};

// Builds the monitor for one expectation; throws InputError naming the scenario
// file and line when the expectation names something the model lacks.
// `joint_margin_rad` is the safety config's, the default for joint_limit_stop.
std::unique_ptr<Monitor> MakeMonitor(const ExpectationSpec& spec, const std::string& file,
                                     const backend::SimBackend& sim, double joint_margin_rad);

// The monitor every scenario has: physics warnings and finite state.
std::unique_ptr<Monitor> MakePhysicsMonitor();

}  // namespace handjog::scenario
