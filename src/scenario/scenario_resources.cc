#include "scenario/scenario_resources.h"

#include <filesystem>
#include <system_error>

#include "safety/safety_config_yaml.h"

namespace handjog::scenario {
namespace fs = std::filesystem;
namespace {

// the same file, however the two paths spell it
bool SameFile(const std::string& a, const std::string& b) {
  if (a == b) return true;
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

}  // namespace

ScenarioResources::ScenarioResources(const std::string& cell, const std::string& robot,
                                     const std::string& safety)
    : cell_path_(cell),
      robot_path_(robot),
      safety_path_(safety),
      model_(backend::LoadMjcf(cell)),
      robot_(kinematics::RobotModel::FromUrdfFile(robot)),
      safety_(safety::LoadSafetyConfig(safety)) {}

bool ScenarioResources::Serves(const ScenarioSpec& spec) const {
  return SameFile(spec.cell, cell_path_) && SameFile(spec.robot, robot_path_) &&
         SameFile(spec.safety, safety_path_);
}

}  // namespace handjog::scenario
