#pragma once
// Recorder: a loop observer that keeps one sample per control cycle for plots,
// reports and tests: the twin's ground truth (joint positions and velocities from
// qpos/qvel, distances of robot points to the nearest virtual wall from the cell's
// vwall_* geoms) beside what the stack asked for and said.

#include <array>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "scenario/closed_loop.h"

namespace handjog::scenario {

// The robot points whose wall distance is recorded: MuJoCo sites or bodies.
inline constexpr int kNumWallPoints = 4;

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
  // m, signed distance of each wall point to its nearest wall (> 0 on the safe
  // side), and that wall's index in Recording::walls (-1: the cell has none)
  std::array<double, kNumWallPoints> wall_distance{};
  std::array<int, kNumWallPoints> nearest_wall{};
};

// Everything recorded in one run, and what is needed to read it.
struct Recording {
  std::vector<CycleSample> samples;
  std::vector<std::string> walls;   // wall names (geom vwall_<name> -> <name>)
  std::array<std::string, kNumWallPoints> points;  // wall point names
  Vector6d lower = Vector6d::Zero();   // rad, joint limits (from the URDF)
  Vector6d upper = Vector6d::Zero();
  double joint_margin = 0.0;        // rad, safety config
  double wall_margin = 0.0;         // m, safety config
};

struct RecorderLimits {
  Vector6d lower = Vector6d::Zero();
  Vector6d upper = Vector6d::Zero();
  double joint_margin = 0.0;
  double wall_margin = 0.0;
};

class Recorder final : public LoopObserver {
 public:
  // Resolves the joints, wall geoms and points in the twin's model; reserves room
  // for `expected_cycles` samples. Throws std::invalid_argument if the model lacks
  // joint_1..joint_6 or the tcp site.
  Recorder(const backend::SimBackend& twin, const RecorderLimits& limits, long expected_cycles);
  void OnCycle(TimeNs now, const stack::StepResult& step, const backend::SimBackend& twin) override;
  const Recording& recording() const { return rec_; }

 private:
  Recording rec_;
  std::array<int, kNumJoints> qpos_{};
  std::array<int, kNumJoints> dof_{};
  std::vector<int> wall_geoms_;
  // each point is a site (>= 0 in point_site_) or a body
  std::array<int, kNumWallPoints> point_site_{};
  std::array<int, kNumWallPoints> point_body_{};
};

// Writes the recording as CSV (one row per cycle, a header naming every column,
// SI units in the names). Throws std::runtime_error when the file cannot be written.
void WriteRecordingCsv(const Recording& rec, const std::string& path);

// The joint (0..5) whose ground-truth position spans the widest range.
int JointThatMovedMost(const Recording& rec);

}  // namespace handjog::scenario
