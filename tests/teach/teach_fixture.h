#pragma once
// Shared pieces of the teach tests: the real robot and cell, a scratch library
// directory per test, and a deterministic synthetic pick-and-place demonstration.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/files.h"
#include "kinematics/robot_model.h"
#include "safety/safety_config.h"
#include "safety/safety_config_yaml.h"
#include "teach/action.h"
#include "teach/trajectory.h"

namespace handjog::teach::testing {

inline const std::string kSrc = ::handjog::testing::kRoot;

inline const kinematics::RobotModel& Robot() {
  static const kinematics::RobotModel m =
      kinematics::RobotModel::FromUrdfFile(kSrc + "/models/irb140.urdf");
  return m;
}

inline const safety::SafetyConfig& Cell() {
  static const safety::SafetyConfig c = safety::LoadSafetyConfig(kSrc + "/models/cell_safety.yaml");
  return c;
}

// A fresh, empty directory named after the running test.
inline std::string ScratchDir() {
  return ::handjog::testing::TempDir("").string();
}

inline Vector6d Deg(double a, double b, double c, double d, double e, double f) {
  Vector6d q;
  q << a, b, c, d, e, f;
  return q * (3.14159265358979323846 / 180.0);
}

// Home pose of the scenarios: wrist down, well inside the walls.
inline Vector6d Home() { return Deg(0, 0, 0, 0, 90, 0); }

// A pick-and-place with known pauses: approach (move to the part), grasp (pause,
// gripper closes), carry, release (pause, gripper opens), retreat. Each pause lasts
// `pause_s`; the gripper switches in its middle. Returns the action and, in
// *pauses, [start, end] of each pause (s).
inline Action PickAndPlace(double period_s, std::vector<std::pair<double, double>>* pauses,
                           double pause_s = 0.8) {
  const MotionLimits lim = PlanningLimits(Robot(), Cell());
  const Vector6d pick = Deg(25, 10, 5, 0, 65, 25);
  const Vector6d place = Deg(-30, 5, 10, 0, 65, -30);
  Action a;
  a.name = "pick_and_place";
  a.created = "2026-12-13T07:00:00";
  a.source = "synthetic";
  a.robot_hash = Robot().hash();
  a.cell = "lab_cell";
  a.period_s = period_s;
  auto add = [&a, period_s](const std::vector<ActionSample>& piece) {
    const std::size_t from = a.samples.empty() ? 0 : 1;
    for (std::size_t k = from; k < piece.size(); ++k) {
      ActionSample s = piece[k];
      s.t = static_cast<double>(a.samples.size()) * period_s;
      a.samples.push_back(s);
    }
  };
  auto hold = [&](double seconds, double g0, double g1) {
    const double t0 = static_cast<double>(a.samples.size() - 1) * period_s;
    if (pauses) pauses->push_back({t0, t0 + seconds});
    const long n = std::lround(seconds / period_s);
    std::vector<ActionSample> piece(static_cast<std::size_t>(n) + 1, a.samples.back());
    for (long k = 0; k <= n; ++k) {
      piece[static_cast<std::size_t>(k)].qd.setZero();
      piece[static_cast<std::size_t>(k)].gripper = k < n / 2 ? g0 : g1;
    }
    add(piece);
  };
  add(JointBlend(Robot(), Home(), pick, 0.0, lim, period_s));
  hold(pause_s, 0.0, 1.0);
  add(JointBlend(Robot(), pick, place, 1.0, lim, period_s));
  hold(pause_s, 1.0, 0.0);
  add(JointBlend(Robot(), place, Home(), 0.0, lim, period_s));
  return a;
}

}  // namespace handjog::teach::testing
