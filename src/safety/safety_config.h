#pragma once
// SafetyConfig: the cell's safety rules (models/cell_safety.yaml), immutable once
// loaded. Walls are planes with an inward normal: the safe side is n . (p - point) >= 0.

#include <string>
#include <vector>

#include "core/types.h"

namespace handjog::safety {

struct Wall {
  std::string name;
  Vector3d point = Vector3d::Zero();   // m, base frame, on the plane
  Vector3d normal = Vector3d::UnitZ(); // unit, pointing into the safe side
};

struct SafetyConfig {
  std::vector<Wall> walls;
  double wall_margin = 0.050;       // m: outward speed ramps to zero across this band
  double wall_stop = 0.002;         // m: the ramp reaches zero this far inside the wall
  double joint_margin = 0.10;       // rad: outward joint speed ramps to zero across this
  double joint_stop = 0.01;         // rad: ...reaching zero this far inside the limit
  double cartesian_speed = 0.250;   // m/s TCP speed cap (ISO 10218-1 T1)
  double angular_speed = 1.0;       // rad/s tool rotation cap
  double joint_speed_scale = 1.0;   // fraction of each joint's URDF velocity limit
  double joint_accel = 8.0;         // rad/s^2 per joint: smooth starts and stops
  double singularity_sigma = 0.04;  // DLS damping starts below this smallest singular value
  double singularity_lambda = 0.05; // DLS damping at a singularity
};

// Loads the YAML config; throws InputError("FILE:LINE: what") on bad content.
SafetyConfig LoadSafetyConfig(const std::string& path);
// Same from text; `origin` names the source in messages.
SafetyConfig ParseSafetyConfig(const std::string& yaml, const std::string& origin);

}  // namespace handjog::safety
