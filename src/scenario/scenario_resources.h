#pragma once
// ScenarioResources: what many runs over one cell share, loaded once — the MJCF
// model (read-only, one mjData per run), the URDF and the safety config. `handjog
// fuzz` runs thousands of scenarios over the same three files, on several threads;
// RunScenario (runner.h) takes them through RunOptions::resources instead of
// loading the files again for every run.

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "backend/sim/sim_backend.h"
#include "kinematics/robot_model.h"
#include "safety/safety_config.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {

// Immutable once loaded; safe to share between threads (each run makes its own
// mjData over model()).
class ScenarioResources {
 public:
  // Loads the cell MJCF, the URDF and the safety config (paths as a scenario's,
  // already resolved). Throws InputError naming the file on any problem.
  ScenarioResources(const std::string& cell, const std::string& robot,
                    const std::string& safety);
  ScenarioResources(const ScenarioResources&) = delete;
  ScenarioResources& operator=(const ScenarioResources&) = delete;

  const std::string& cell_path() const { return cell_path_; }
  const std::string& robot_path() const { return robot_path_; }
  const std::string& safety_path() const { return safety_path_; }
  const mjModel* model() const { return model_.get(); }
  const kinematics::RobotModel& robot() const { return robot_; }
  const safety::SafetyConfig& safety() const { return safety_; }

  // True when the scenario names these very files (cell, robot and safety).
  bool Serves(const ScenarioSpec& spec) const;

 private:
  std::string cell_path_, robot_path_, safety_path_;
  backend::MjModelPtr model_;
  kinematics::RobotModel robot_;
  safety::SafetyConfig safety_;
};

}  // namespace handjog::scenario
