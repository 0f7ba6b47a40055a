#include "scenario/series_recorder.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

namespace handjog::scenario {

SeriesRecorder::SeriesRecorder(const backend::SimBackend& twin, const SeriesLimits& limits,
                   long expected_cycles)
    : truth_(twin) {
  // every virtual wall of the cell, by its geom name, and the geoms judged
  if (truth_.num_walls() > kMaxWalls)
    throw std::invalid_argument("SeriesRecorder: the cell has " + std::to_string(truth_.num_walls()) +
                                " walls, at most " + std::to_string(kMaxWalls) + " are recorded");
  for (int w = 0; w < truth_.num_walls(); ++w) rec_.walls.push_back(truth_.zones()[w].name);
  for (int g : truth_.judged()) rec_.geoms.push_back(truth_.GeomName(g));
  for (const SafetyGroundTruth::Zone& z : truth_.zones())
    rec_.outlines.push_back({z.name, z.wall, z.moves, z.shape});
  rec_.lower = limits.lower;
  rec_.upper = limits.upper;
  rec_.joint_margin = limits.joint_margin;
  rec_.wall_margin = limits.wall_margin;
  rec_.samples.reserve(static_cast<std::size_t>(std::max(0L, expected_cycles)) + 2);
}

void SeriesRecorder::OnCycle(TimeNs now, const stack::StepResult& step,
                       const backend::SimBackend& twin) {
  const mjData* d = twin.data();
  CycleSample s;
  s.t = NsToSeconds(now);
  s.q = truth_.cell().Positions(d);
  s.qd = truth_.cell().Velocities(d);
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
  // each wall's nearest robot geom, whole body (NaN: no geom to judge)
  truth_.WallClearances(d, s.wall_distance.data(), s.wall_geom.data());
  for (int w = 0; w < truth_.num_walls(); ++w)
    if (s.wall_geom[w] < 0) s.wall_distance[w] = std::numeric_limits<double>::quiet_NaN();
  // the paths: the TCP, and the robot's point nearest to the nearest wall
  const int site = twin.tcp_site();
  s.tcp = Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
  for (int w = 0; w < truth_.num_walls(); ++w)
    if (s.wall_geom[w] >= 0 && (s.nearest_wall < 0 || s.wall_distance[w] < s.wall_distance[s.nearest_wall]))
      s.nearest_wall = w;
  if (s.nearest_wall >= 0) {
    const GeomShape geom = truth_.ShapeOf(d, truth_.judged()[s.wall_geom[s.nearest_wall]]);
    s.nearest_point = SupportPoint(geom, -truth_.zones()[s.nearest_wall].shape.rot.col(2));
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
           "request_wz_radps,request_kind,mode,engaged,tracking,status,raised_mask,speed_scale,"
           "tcp_x_m,tcp_y_m,tcp_z_m,nearest_x_m,nearest_y_m,nearest_z_m,nearest_wall";
    for (const auto& w : rec.walls) out << "," << w << "_wall_m," << w << "_nearest_geom";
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
      for (const Vector3d* v : {&s.tcp, &s.nearest_point})
        for (int i = 0; i < 3; ++i) num((*v)[i]);
      out << "," << (s.nearest_wall >= 0 ? rec.walls[s.nearest_wall] : "");
      for (std::size_t w = 0; w < rec.walls.size(); ++w) {
        num(s.wall_distance[w]);
        out << "," << (s.wall_geom[w] >= 0 ? rec.geoms[s.wall_geom[w]] : "");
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
