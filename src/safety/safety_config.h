#pragma once
// SafetyConfig: the cell's safety rules (models/cell_safety.yaml), immutable once
// loaded (safety/safety_config_yaml.h reads it from YAML, in a target of its own so
// the real-time safety target has no YAML in it). Walls are planes with an inward normal: the safe side is n . (p - point) >= 0.

#include <string>
#include <vector>

#include "core/types.h"
#include "safety/geometry.h"

namespace handjog::safety {

// Fixed capacities, so the cycle never allocates (checked at load time).
inline constexpr std::size_t kMaxShapes = 32;
inline constexpr std::size_t kMaxZones = 24;   // walls + keep-out boxes

struct Wall {
  std::string name;
  Vector3d point = Vector3d::Zero();   // m, base frame, on the plane
  Vector3d normal = Vector3d::UnitZ(); // unit, pointing into the safe side
};

// A keep-out box around an obstacle: axis-aligned, base frame (m). The box is the
// obstacle itself; the zone margins keep the robot's shapes away from it.
struct KeepOutBox {
  std::string name;
  Vector3d min = Vector3d::Zero();
  Vector3d max = Vector3d::Zero();
  // An object to be gripped (the cube), not furniture: the open gripper may enclose
  // it. Shapes with a grip role (Shape::grip) treat it as GripRole says; every other
  // shape keeps out of it like from any obstacle. The filter knows the object at
  // this box, where the cell file puts it: it has no perception of where the object
  // is after it was carried away.
  bool graspable = false;
};

// A joint whose singular angle must be crossed, never rested in (control guide:
// the thesis' "singularity crosser" for joints 3 and 5).
struct CrossingJoint {
  int joint = 4;              // 0..5
  double angle = 0.0;         // rad, the singular angle
  double band = 0.05;         // rad, half-width of the band around it
  double speed = 0.8;         // rad/s, the least speed while inside the band
  int line = 0;               // where the config gives it (0: not from a file)
};

struct SafetyConfig {
  std::string origin;                // the file it was read from, for messages
  std::vector<Wall> walls;
  std::vector<KeepOutBox> boxes;
  // the robot's safety geometry, for zones and self-collision alike (geometry.h);
  // self-collision checks every pair of shapes on links at least two apart
  std::vector<Shape> shapes;
  bool zones_enabled = true;         // off only in test fixtures (proof checks can fail)
  double box_clearance = 0.010;      // m: shapes keep this much more from keep-out boxes
  bool self_collision_enabled = true;
  double self_margin = 0.030;        // m: approach speed ramps to zero across this band
  double self_stop = 0.005;          // m: ...reaching zero at this clearance
  double self_speed = 0.250;         // m/s: approach speed allowed at the band's edge
  std::vector<CrossingJoint> crossings;
  bool crossing_enabled = true;
  double wall_margin = 0.050;       // m: outward speed ramps to zero across this band
  double wall_stop = 0.002;         // m: the ramp reaches zero this far inside the wall
  double joint_margin = 0.10;       // rad: outward joint speed ramps to zero across this
  double joint_stop = 0.01;         // rad: ...reaching zero this far inside the limit
  double cartesian_speed = 0.250;   // m/s TCP and flange speed cap (ISO 10218-1 T1)
  double angular_speed = 1.0;       // rad/s tool rotation cap
  // fraction of both caps the filter keeps its commands under, for the drives'
  // tracking: an axis that lags while it accelerates makes up the position after,
  // a little faster than commanded (measured on the twin: +2.9 % at the joint
  // acceleration bound)
  double tracking_headroom = 0.03;
  double joint_speed_scale = 1.0;   // fraction of each joint's URDF velocity limit
  double joint_accel = 8.0;         // rad/s^2 per joint: smooth starts and stops
  double stop_accel = 25.0;         // rad/s^2 per joint: a hold's controlled stop
  double singularity_sigma = 0.04;  // DLS damping starts below this smallest singular value
  double singularity_lambda = 0.05; // DLS damping at a singularity
};

// The grip rules of GripRole: whether shape s is exempt from box b (the gripper
// commanded open, or closed holding the object of b), and the clearance beyond its
// surface it keeps from b otherwise.
inline bool ExemptFromBox(const Shape& s, const KeepOutBox& b, bool gripper_open,
                          bool holding) noexcept {
  return b.graspable && s.grip == GripRole::kBetween && (gripper_open || holding);
}
inline double BoxClearanceOf(const Shape& s, const KeepOutBox& b,
                             double box_clearance) noexcept {
  return b.graspable && s.grip == GripRole::kFinger ? 0.0 : box_clearance;
}
// The gripper reference (0 open .. 1 closed) counts as open below this.
inline constexpr double kGripperClosedAt = 0.5;

}  // namespace handjog::safety
