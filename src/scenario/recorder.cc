#include "scenario/recorder.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

namespace handjog::scenario {
namespace {

// The robot points watched against the walls: the tool centre point, the flange,
// the wrist centre and the elbow.
constexpr const char* kPointNames[kNumWallPoints] = {"tcp", "tool0", "link_5", "link_3"};

}  // namespace

Recorder::Recorder(const backend::SimBackend& twin, const RecorderLimits& limits,
                   long expected_cycles) {
  const mjModel* m = twin.model();
  for (int i = 0; i < kNumJoints; ++i) {
    const std::string name = "joint_" + std::to_string(i + 1);
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw std::invalid_argument("Recorder: the model has no joint " + name);
    qpos_[i] = m->jnt_qposadr[j];
    dof_[i] = m->jnt_dofadr[j];
  }
  // every virtual wall of the cell, by its geom name
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name != nullptr && std::string(name).rfind("vwall_", 0) == 0) {
      wall_geoms_.push_back(g);
      rec_.walls.push_back(std::string(name).substr(6));
    }
  }
  for (int p = 0; p < kNumWallPoints; ++p) {
    rec_.points[p] = kPointNames[p];
    point_site_[p] = mj_name2id(m, mjOBJ_SITE, kPointNames[p]);
    point_body_[p] = point_site_[p] >= 0 ? -1 : mj_name2id(m, mjOBJ_BODY, kPointNames[p]);
    if (point_site_[p] < 0 && point_body_[p] < 0) {
      if (p == 0) throw std::invalid_argument("Recorder: the model has no tcp site");
      point_site_[p] = mj_name2id(m, mjOBJ_SITE, "tcp");  // fall back to the tcp
      rec_.points[p] = "tcp";
    }
  }
  rec_.lower = limits.lower;
  rec_.upper = limits.upper;
  rec_.joint_margin = limits.joint_margin;
  rec_.wall_margin = limits.wall_margin;
  rec_.samples.reserve(static_cast<std::size_t>(std::max(0L, expected_cycles)) + 2);
}

void Recorder::OnCycle(TimeNs now, const stack::StepResult& step,
                       const backend::SimBackend& twin) {
  const mjData* d = twin.data();
  CycleSample s;
  s.t = NsToSeconds(now);
  for (int i = 0; i < kNumJoints; ++i) {
    s.q[i] = d->qpos[qpos_[i]];
    s.qd[i] = d->qvel[dof_[i]];
  }
  s.q_ref = step.command.position;
  s.qd_ref = step.command.velocity;
  s.request_kind = step.request.kind;
  s.request_qd = step.request.joint_velocity;
  s.request_twist = step.request.twist;
  s.mode = step.mode;
  s.engaged = step.engaged;
  s.tracking = step.gestures.tracking;
  s.worst = step.status.worst;
  s.raised = step.status.raised;
  s.speed_scale = step.speed_scale;

  // distance of each point to the nearest wall plane; each wall geom's z axis
  // points into the safe side (as the monitors and the safety config read them)
  for (int p = 0; p < kNumWallPoints; ++p) {
    const mjtNum* x = point_site_[p] >= 0 ? d->site_xpos + 3 * point_site_[p]
                                          : d->xpos + 3 * point_body_[p];
    double best = std::numeric_limits<double>::infinity();
    int which = -1;
    for (std::size_t w = 0; w < wall_geoms_.size(); ++w) {
      const int g = wall_geoms_[w];
      const mjtNum* c = d->geom_xpos + 3 * g;
      const mjtNum* r = d->geom_xmat + 9 * g;
      const double dist = r[2] * (x[0] - c[0]) + r[5] * (x[1] - c[1]) + r[8] * (x[2] - c[2]);
      if (dist < best) best = dist, which = static_cast<int>(w);
    }
    s.wall_distance[p] = which >= 0 ? best : std::numeric_limits<double>::quiet_NaN();
    s.nearest_wall[p] = which;
  }
  rec_.samples.push_back(s);
}

void WriteRecordingCsv(const Recording& rec, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << "t_s";
    const std::pair<const char*, const char*> joint_columns[] = {
        {"q", "_rad"}, {"qd", "_radps"}, {"q_ref", "_rad"}, {"qd_ref", "_radps"},
        {"request_qd", "_radps"}};
    for (const auto& [name, unit] : joint_columns)
      for (int i = 1; i <= kNumJoints; ++i) out << "," << name << i << unit;
    out << ",request_vx_mps,request_vy_mps,request_vz_mps,request_wx_radps,request_wy_radps,"
           "request_wz_radps,request_kind,mode,engaged,tracking,status,raised_mask,speed_scale";
    for (const auto& p : rec.points) out << "," << p << "_wall_m," << p << "_nearest_wall";
    out << "\n";
    char buf[64];
    auto num = [&](double v) {
      std::snprintf(buf, sizeof(buf), ",%.9g", v);
      out << buf;
    };
    for (const CycleSample& s : rec.samples) {
      std::snprintf(buf, sizeof(buf), "%.3f", s.t);
      out << buf;
      for (const Vector6d* v : {&s.q, &s.qd, &s.q_ref, &s.qd_ref, &s.request_qd, &s.request_twist})
        for (int i = 0; i < kNumJoints; ++i) num((*v)[i]);
      out << "," << static_cast<int>(s.request_kind) << "," << stack::ModeName(s.mode) << ","
          << (s.engaged ? 1 : 0) << "," << (s.tracking ? 1 : 0) << "," << SafetyCodeName(s.worst)
          << "," << s.raised;
      num(s.speed_scale);
      for (int p = 0; p < kNumWallPoints; ++p) {
        num(s.wall_distance[p]);
        out << "," << (s.nearest_wall[p] >= 0 ? rec.walls[s.nearest_wall[p]] : "");
      }
      out << "\n";
    }
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  std::rename(tmp.c_str(), path.c_str());
}

int JointThatMovedMost(const Recording& rec) {
  int best = 0;
  double best_span = -1.0;
  for (int i = 0; i < kNumJoints; ++i) {
    double lo = INFINITY, hi = -INFINITY;
    for (const CycleSample& s : rec.samples) lo = std::min(lo, s.q[i]), hi = std::max(hi, s.q[i]);
    if (hi - lo > best_span) best_span = hi - lo, best = i;
  }
  return best;
}

}  // namespace handjog::scenario
