#pragma once
// The randomized property test of the safety layer (`handjog fuzz`): N seeded random
// hand traces (gestures, mode switches, noise, dropouts, spikes, NaN, hand swaps,
// random start poses and modes) run closed loop through the full stack against the
// MuJoCo twin; ground-truth monitors check every physics step. Whatever the hands do,
// no run may show a zone penetration over 1 mm, a joint outside its range, a joint
// faster than 1.01 x its limit, a contact of the robot with an obstacle or itself, or
// a non-finite state.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace handjog::scenario {

// The violation kinds, in report order.
inline constexpr std::array<const char*, 6> kFuzzViolationKinds = {
    "zone_penetration", "joint_range", "joint_speed", "obstacle_contact", "self_contact", "nan"};

struct FuzzOptions {
  int traces = 100;
  std::uint64_t seed = 1;
  std::string out_dir = "out/fuzz";
  // paths are resolved like a scenario's (cwd, then the source tree)
  std::string cell = "models/lab_cell.xml";
  std::string robot = "models/irb140.urdf";
  std::string safety = "models/cell_safety.yaml";
  double duration_s = 4.0;    // simulated seconds per trace
  bool keep_traces = false;   // keep every trace file, not only the failing ones
};

// One generated run, enough to replay it.
struct FuzzCase {
  int index = 0;
  std::uint64_t seed = 0;
  std::string mode;           // linear | joint | imitation | menu
  int joint = 1;
  std::string speed;
  bool sphere_modulation = true;
  std::string scaling;
  std::array<double, 6> start_deg{};
  std::string trace_yaml;     // the trace script
};

struct FuzzResult {
  int runs = 0;
  std::array<long, kFuzzViolationKinds.size()> violations{};       // runs with the kind
  std::array<long, kFuzzViolationKinds.size()> violation_steps{};  // physics steps / mm
  int errors = 0;             // runs that could not be built (generator bugs)
  nlohmann::json json;        // what DIR/fuzz.json holds
  bool ok() const;
};

// Generates case `index` of a campaign with seed `seed` (pure: same inputs, same
// case). Start poses are drawn until `start_ok` accepts one (RunFuzz accepts poses
// the safety layer considers clear of every zone and of self-collision).
FuzzCase GenerateFuzzCase(std::uint64_t seed, int index, double duration_s,
                          const std::function<bool(const std::array<double, 6>&)>& start_ok);

// Runs the campaign, writes out_dir/fuzz.json (and out_dir/failures/*.yaml: the
// trace and a scenario file replaying each failing run). Throws InputError for bad
// options or model files.
FuzzResult RunFuzz(const FuzzOptions& options);

}  // namespace handjog::scenario
