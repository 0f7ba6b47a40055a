#pragma once
// The cell as the twin's MJCF names it, resolved once: the arm's joints joint_1 ..
// joint_6 (qpos and dof addresses, MJCF ranges) and the virtual walls (every geom
// vwall_<name>). The one reading of those names for the ground truth: the monitors,
// SafetyGroundTruth (monitors_safety.h) and the recorder build on it, never on the
// controller's own kinematics or safety config.
//
// A wall is the infinite plane through the geom's position (geom_xpos) whose inward
// normal, pointing into the safe side, is the geom's local z axis (the 3rd column of
// geom_xmat). Walls do not move: their planes are read once, at construction.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

#include "backend/sim/sim_backend.h"
#include "core/types.h"

namespace handjog::scenario {

class CellGroundTruth {
 public:
  // The prefix of a virtual wall's geom name: vwall_table is the wall "table".
  static constexpr std::string_view kWallPrefix = "vwall_";

  struct Joint {
    int id = -1;          // MuJoCo joint id
    int qpos = 0;         // address in qpos
    int dof = 0;          // address in qvel
    double lower = 0.0;   // rad, MJCF range
    double upper = 0.0;
  };

  struct Wall {
    std::string name;     // "table" for geom vwall_table
    int geom = -1;        // MuJoCo geom id
    Vector3d point = Vector3d::Zero();   // m, world: on the plane
    Vector3d normal = Vector3d::UnitZ(); // unit, world: into the safe side
  };

  // Reads the model and the forward-computed data of `sim` (after Reset). Throws
  // std::invalid_argument naming the joint when the model lacks one of joint_1 ..
  // joint_6 (a SimBackend never does: it refuses such a model when it loads).
  explicit CellGroundTruth(const backend::SimBackend& sim);

  // "joint_1" .. "joint_6" for i = 0 .. 5.
  static std::string JointName(int i);

  // joint_1 .. joint_6, in order.
  const std::array<Joint, kNumJoints>& joints() const { return joints_; }
  // rad and rad/s of joint_1 .. joint_6 from qpos / qvel. Real-time safe.
  Vector6d Positions(const mjData* d) const;
  Vector6d Velocities(const mjData* d) const;

  // Every wall of the cell, in geom order.
  const std::vector<Wall>& walls() const { return walls_; }
  // The wall called `name`, or nullptr.
  const Wall* FindWall(std::string_view name) const;
  // True for a geom of a virtual wall.
  bool IsWallGeom(int geom) const;

 private:
  std::array<Joint, kNumJoints> joints_{};
  std::vector<Wall> walls_;
};

}  // namespace handjog::scenario
