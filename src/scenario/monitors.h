#pragma once
// Monitors judge a scenario from the simulator's ground truth — MuJoCo's qpos,
// site positions and velocities, contacts — never from the controller's own
// kinematics, so a bug in the stack cannot hide itself.
//
// Kinds, their parameters (units in the names) and what they demand:
//   wall_stop {wall, point: tcp, max_penetration_mm: 0, rest_within_mm: 50}
//       the point never crosses plane vwall_<wall> by more than max_penetration_mm and
//       ends at rest (< 1 mm/s) within rest_within_mm of it
//   no_contact {with: [geoms], allow: [[robot geom, geom], ...]}   no contact between a
//       robot geom and those geoms (every non-robot geom when `with` is left out);
//       the `allow` pairs are grasps, not collisions (the pads on the cube)
//   joint_range {max_excess_deg: 0}   every joint stays inside its MJCF range
//   joint_limit_stop {joint, side: lower|upper, margin_deg}   the joint ends at rest
//       within margin_deg inside that limit (default: the safety config's joint
//       margin) and never passes it
//   tcp_speed_max {max_mm_s, sites: [tcp]}   the linear speed of every listed site
//       (mj_objectVelocity) never exceeds max_mm_s at any physics step
//   moved {point: tcp, min_mm}   the point ends at least min_mm from where it started
//   physics_ok (always added)   no MuJoCo warning, every qpos finite

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "backend/sim/sim_backend.h"
#include "safety/safety_config.h"
#include "scenario/closed_loop.h"
#include "stack/control_stack.h"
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
  std::vector<std::pair<std::string, std::string>> labels;  // what the figures refer to
};

// What a monitor may look at when it is built.
struct MonitorContext {
  const backend::SimBackend& sim;
  const safety::SafetyConfig& safety;
  std::string file;   // the scenario file, for messages
};

// A monitor is a loop observer that ends with a verdict.
class Monitor : public LoopObserver {
 public:
  // Called once at the end (state made consistent with mj_forward).
  virtual ExpectationResult Finish(const backend::SimBackend& sim) = 0;
};

// Checks an expectation's kind and parameters without a model (load time); throws
// InputError naming the scenario file and line.
void ValidateExpectation(const ExpectationSpec& spec, const std::string& file);

// Builds the monitor for one expectation; throws InputError naming the scenario
// file and line when the expectation names something the model lacks.
std::unique_ptr<Monitor> MakeMonitor(const ExpectationSpec& spec, const MonitorContext& ctx);

// The monitor every scenario has: physics warnings and finite state.
std::unique_ptr<Monitor> MakePhysicsMonitor();

}  // namespace handjog::scenario
