#pragma once
// SeriesRecorder: a loop observer that keeps one sample per control cycle for plots,
// reports and tests: the twin's ground truth (joint positions and velocities from
// qpos/qvel; for each of the cell's vwall_* walls the signed distance of the robot
// geom nearest to it, the whole body as SafetyGroundTruth judges it; the TCP site and
// the point of the robot nearest to a wall, for the path views) beside what the stack
// asked for and said. The cell's walls and obstacles are kept once, as outlines.

#include <array>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "scenario/closed_loop.h"
#include "scenario/monitors_safety.h"

namespace handjog::scenario {

// The most virtual walls a cell may have for the recorder (fixed-size samples).
inline constexpr int kMaxWalls = 16;

struct CycleSample {
  double t = 0.0;                 // s, sim time of the cycle
  Vector6d q = Vector6d::Zero();  // rad, twin's joint positions (qpos)
  Vector6d qd = Vector6d::Zero(); // rad/s, twin's joint velocities (qvel)
  Vector6d q_ref = Vector6d::Zero();   // rad, command after safety
  Vector6d qd_ref = Vector6d::Zero();  // rad/s, command after safety
  Vector6d request_qd = Vector6d::Zero();  // rad/s, teleop's joint request (kJointVelocity)
  Vector6d request_twist = Vector6d::Zero();  // m/s, rad/s, teleop's twist (kTwist)
  MotionKind request_kind = MotionKind::kHold;
  teleop::TeleopMode mode = teleop::TeleopMode::kLinear;
  bool engaged = false;
  bool tracking = false;
  SafetyCode worst = SafetyCode::kOk;
  std::uint32_t raised = 0;       // StepStatus::raised
  double speed_scale = 0.0;
  // per wall of Recording::walls: m, the signed distance of the robot geom nearest
  // to it (> 0 on the safe side), and that geom's index in Recording::geoms
  std::array<double, kMaxWalls> wall_distance{};
  std::array<int, kMaxWalls> wall_geom{};
  Vector3d tcp = Vector3d::Zero();   // m, world: the twin's TCP site
  // m, world: on the robot geom nearest to the nearest wall, its point deepest along
  // that wall's normal (a face's centre when the face lies flat to it), and that
  // wall's index in Recording::walls (-1: no wall or no geom, point unset)
  Vector3d nearest_point = Vector3d::Zero();
  int nearest_wall = -1;
};

// A wall or an obstacle of the cell where it was when the recording began (the
// cube may move later): the zones SafetyGroundTruth judges, for the path views.
struct CellOutline {
  std::string name;     // wall: "table" (of vwall_table); obstacle: its geom name
  bool wall = false;    // a virtual wall: a plane, its normal rot.col(2) into the safe side
  bool moves = false;   // on a body not welded to the world
  GeomShape shape;      // world; box or plane
};

// Everything recorded in one run, and what is needed to read it.
struct Recording {
  std::vector<CycleSample> samples;
  std::vector<std::string> walls;   // wall names (geom vwall_<name> -> <name>)
  std::vector<std::string> geoms;   // the judged robot geoms' names
  std::vector<CellOutline> outlines;   // walls first, then obstacles
  Vector6d lower = Vector6d::Zero();   // rad, joint limits (from the URDF)
  Vector6d upper = Vector6d::Zero();
  double joint_margin = 0.0;        // rad, safety config
  double wall_margin = 0.0;         // m, safety config
};

struct SeriesLimits {
  Vector6d lower = Vector6d::Zero();
  Vector6d upper = Vector6d::Zero();
  double joint_margin = 0.0;
  double wall_margin = 0.0;
};

class SeriesRecorder final : public LoopObserver {
 public:
  // Resolves the joints, the walls and the robot geoms in the twin's model; reserves
  // room for `expected_cycles` samples. Throws std::invalid_argument if the model
  // lacks joint_1..joint_6 or has more than kMaxWalls walls, InputError if the
  // ground truth cannot judge its geoms.
  SeriesRecorder(const backend::SimBackend& twin, const SeriesLimits& limits, long expected_cycles);
  void OnCycle(TimeNs now, const stack::StepResult& step, const backend::SimBackend& twin) override;
  const Recording& recording() const { return rec_; }

 private:
  Recording rec_;
  SafetyGroundTruth truth_;   // the joints and walls too (truth_.cell())
};

// Writes the recording as CSV (one row per cycle, a header naming every column,
// SI units in the names). Throws std::runtime_error when the file cannot be written.
void WriteRecordingCsv(const Recording& rec, const std::string& path);

// The joint (0..5) whose ground-truth position spans the widest range.
int JointThatMovedMost(const Recording& rec);

}  // namespace handjog::scenario
