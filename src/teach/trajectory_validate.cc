// Validating an action against the robot's limits and the cell's safety config
// (trajectory.h), sample by sample.

#include "teach/trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "kinematics/kinematics.h"
#include "safety/limits.h"

namespace handjog::teach {

std::vector<std::string> ValidateAction(const Action& action, const kinematics::RobotModel& model,
                                        const safety::SafetyConfig& safety, Validation scope) {
  std::vector<std::string> problems;
  enum { kLimit, kSpeed, kTcpSpeed, kWall, kBox, kSelf, kGripper, kKinds };
  bool seen[kKinds] = {};
  char buf[256];
  auto report = [&](int kind, std::size_t k, const char* fmt, const std::string& what, double v) {
    if (seen[kind]) return;
    seen[kind] = true;
    std::snprintf(buf, sizeof buf, fmt, what.c_str(), v);
    problems.push_back("sample " + std::to_string(k + 1) + " (t=" +
                       std::to_string(action.samples[k].t).substr(0, 7) + " s): " + buf);
  };
  const Vector6d lo = model.lower().array() + safety.joint_stop * 0.5;
  const Vector6d hi = model.upper().array() - safety.joint_stop * 0.5;
  const Vector6d vmax = model.max_velocity() * safety.joint_speed_scale * 1.01;
  const double dt = action.period_s;
  kinematics::ChainFrames f;
  Vector3d prev_tcp = Vector3d::Zero();
  std::array<bool, safety::kMaxZones> holding{};
  bool was_open = true;
  for (std::size_t k = 0; k < action.samples.size(); ++k) {
    const ActionSample& s = action.samples[k];
    for (int j = 0; j < kNumJoints; ++j) {
      const std::string jn = "joint " + std::to_string(j + 1);
      if (s.q[j] < lo[j] || s.q[j] > hi[j])
        report(kLimit, k, "%s at %.6g rad is outside its limits", jn, s.q[j]);
      const double fd = k + 1 < action.samples.size()
                            ? std::abs(action.samples[k + 1].q[j] - s.q[j]) / dt : 0.0;
      const double v = std::max(std::abs(s.qd[j]), fd);
      if (v > vmax[j]) report(kSpeed, k, "%s speed %.6g rad/s is over its limit", jn, v);
    }
    if (s.gripper < 0.0 || s.gripper > 1.0)
      report(kGripper, k, "gripper%s %.3f is outside 0..1", "", s.gripper);
    kinematics::ComputeFrames(model, s.q, &f);
    const Vector3d tcp = f.tcp.translation();
    if (k > 0) {
      const double v = (tcp - prev_tcp).norm() / dt;
      if (v > safety.cartesian_speed * 1.05)
        report(kTcpSpeed, k, "TCP speed%s %.6g m/s is over the Cartesian cap", "", v);
    }
    prev_tcp = tcp;
    if (scope == Validation::kMotion) continue;
    for (const safety::Wall& w : safety.walls) {
      const double d = w.normal.dot(tcp - w.point);
      if (d < 0.0) report(kWall, k, "the TCP is %.1f mm beyond wall %s", w.name, -d * 1e3);
    }
    // the grip rules of the live filter: an open gripper may enclose an object to be
    // gripped, and holds it once it closes around it (safety::GripRole)
    const bool open = s.gripper < safety::kGripperClosedAt;
    if (k == 0 || open != was_open)
      for (std::size_t bi = 0; bi < safety.boxes.size(); ++bi)
        holding[bi] = !open && safety::ClosesOn(safety, safety.boxes[bi], f);
    was_open = open;
    // every shape of the robot against every zone, and the shapes against each other
    const safety::ZoneReach reach = safety::MeasureReach(safety, f, open, holding.data());
    if (reach.zone < 0.0) {
      const std::string& shape = safety.shapes[static_cast<std::size_t>(reach.zone_shape)].name;
      if (reach.wall >= 0)
        report(kWall, k, "shape %s %.1f mm",
               shape + " crosses wall " + safety.walls[static_cast<std::size_t>(reach.wall)].name + " by",
               -reach.zone * 1e3);
      else
        report(kBox, k, "shape %s %.1f mm",
               shape + " enters keep-out box " + safety.boxes[static_cast<std::size_t>(reach.box)].name + " by",
               -reach.zone * 1e3);
    }
    if (reach.self < 0.0)
      report(kSelf, k, "shapes %s by %.1f mm",
             safety.shapes[static_cast<std::size_t>(reach.self_a)].name + " and " +
                 safety.shapes[static_cast<std::size_t>(reach.self_b)].name + " overlap",
             -reach.self * 1e3);
  }
  return problems;
}

}  // namespace handjog::teach
