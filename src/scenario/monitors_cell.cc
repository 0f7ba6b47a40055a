// The robot against the cell and its objects: a point against a virtual wall,
// contacts with the cell and between robot geoms, an object carried and put down.
// Kinds and parameters: expectation_kinds.h.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "config/yaml_reader.h"
#include "core/errors.h"
#include "scenario/cell_ground_truth.h"
#include "scenario/expectation_kinds.h"
#include "scenario/monitor_util.h"

namespace handjog::scenario {
namespace internal {
namespace {

std::string GeomNameOf(const mjModel* m, int g) {
  const char* n = mj_id2name(m, mjOBJ_GEOM, g);
  return n ? n : "geom " + std::to_string(g);
}

class WallStop final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    std::string wall, point = "tcp";
    double max_penetration_mm = 0.0, rest_within_mm = 50.0;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"wall", "point", "max_penetration_mm", "rest_within_mm"});
    Spec s;
    s.line = e.line;
    s.wall = r.Name(f.Require("wall"), "wall");
    if (const YAML::Node* n = f.Find("point")) s.point = r.Name(*n, "point");
    if (const YAML::Node* n = f.Find("max_penetration_mm"))
      s.max_penetration_mm = r.NonNegative(*n, "max_penetration_mm");
    if (const YAML::Node* n = f.Find("rest_within_mm")) s.rest_within_mm = r.NonNegative(*n, "rest_within_mm");
    return s;
  }
  WallStop(const Spec& e, const MonitorContext& c) : spec_(e) {
    const CellGroundTruth cell(c.sim);
    const CellGroundTruth::Wall* wall = cell.FindWall(e.wall);
    if (wall == nullptr)
      throw InputError(c.file, e.line, "the cell has no wall geom '" +
                                           std::string(CellGroundTruth::kWallPrefix) + e.wall + "'");
    point_ = wall->point;
    normal_ = wall->normal;
    site_ = RequireSite(c.sim.model(), e.point, c.file, e.line);
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const double d = normal_.dot(SitePos(sim.data(), site_) - point_);
    min_distance_ = std::min(min_distance_, d);
    Judge(sim.time(), -d * 1e3 > spec_.max_penetration_mm);
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    const double final_d = normal_.dot(SitePos(sim.data(), site_) - point_);
    const double speed = SiteLinearVelocity(sim.model(), sim.data(), site_).norm();
    // the measured figure is the penetration
    ExpectationResult r = Result("wall_stop(" + spec_.wall + ")", "mm",
                                 std::max(0.0, -min_distance_) * 1e3, spec_.max_penetration_mm);
    const bool rest = speed < kRestSpeed;
    const bool near = final_d * 1e3 <= spec_.rest_within_mm;
    r.passed = r.measured <= r.limit && rest && near;
    r.figures = {{"penetration_mm", r.measured},
                 {"min_distance_mm", min_distance_ * 1e3},
                 {"final_distance_mm", final_d * 1e3},
                 {"final_speed_mm_s", speed * 1e3},
                 {"rest_within_mm", spec_.rest_within_mm}};
    r.detail = spec_.point + " penetration " + Fmt(r.measured) + " mm, ends " +
               Fmt(final_d * 1e3) + " mm from the wall at " + Fmt(speed * 1e3) + " mm/s" +
               (near ? "" : " (not within " + Fmt(spec_.rest_within_mm, 1) + " mm)") +
               (rest ? "" : " (not at rest)");
    return r;
  }

 private:
  Spec spec_;
  Vector3d point_, normal_;
  int site_ = -1;
  double min_distance_ = kInf;
};

class NoContact final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    std::vector<std::string> geoms;
    GeomPairs allow;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"with", "allow"});
    Spec s;
    s.line = e.line;
    if (const YAML::Node* w = f.Find("with")) {
      if (!w->IsSequence()) r.Fail(*w, "no_contact 'with' must be a list of geom names");
      for (const auto& g : *w) s.geoms.push_back(r.Name(g, "geom name"));
    }
    s.allow = ReadAllowPairs(r, f, "no_contact");
    return s;
  }
  NoContact(const Spec& e, const MonitorContext& c) : watched_(c.sim.model()->ngeom, 0) {
    const mjModel* m = c.sim.model();
    if (e.geoms.empty()) {
      for (int g = 0; g < m->ngeom; ++g) watched_[g] = !c.sim.IsRobotGeom(g);
    } else {
      for (const auto& name : e.geoms) {
        const int g = mj_name2id(m, mjOBJ_GEOM, name.c_str());
        if (g < 0) throw InputError(c.file, e.line, "the cell has no geom '" + name + "'");
        watched_[g] = 1;
      }
    }
    for (const auto& pair : e.allow) {
      const auto [a, b] = ResolveAllowPair(c, e.line, "no_contact", pair);
      if (c.sim.IsRobotGeom(b))
        throw InputError(c.file, e.line, "no_contact allow: '" + pair.second + "' is not a cell geom");
      allowed_.emplace_back(a, b);
    }
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const mjData* d = sim.data();
    bool touching = false;
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      const bool r1 = sim.IsRobotGeom(c.geom1), r2 = sim.IsRobotGeom(c.geom2);
      if ((r1 && !r2 && watched_[c.geom2]) || (r2 && !r1 && watched_[c.geom1])) {
        const int robot = r1 ? c.geom1 : c.geom2, other = r1 ? c.geom2 : c.geom1;
        if (std::find(allowed_.begin(), allowed_.end(), std::make_pair(robot, other)) !=
            allowed_.end())
          continue;
        touching = true;
        if (first_.empty()) {
          const char* rn = mj_id2name(sim.model(), mjOBJ_GEOM, robot);
          const char* on = mj_id2name(sim.model(), mjOBJ_GEOM, other);
          first_ = std::string(rn ? rn : "robot geom") + " touched " + (on ? on : "a geom") +
                   " at t = " + Fmt(NsToSeconds(sim.time()));
        }
        deepest_ = std::max(deepest_, -c.dist);
      }
    }
    if (touching) ++steps_;
    Judge(sim.time(), touching);
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r = Result("no_contact", "steps", static_cast<double>(steps_), 0);
    r.passed = steps_ == 0;
    r.figures = {{"contact_steps", r.measured}, {"deepest_mm", deepest_ * 1e3}};
    r.detail = steps_ == 0 ? "the robot touched nothing watched" : first_;
    return r;
  }

 private:
  std::vector<char> watched_;
  std::vector<std::pair<int, int>> allowed_;   // (robot geom, cell geom)
  long steps_ = 0;
  double deepest_ = 0.0;
  std::string first_;
};

class NoSelfContact final : public Monitor {
 public:
  struct Spec {};
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    (void)Params(r, e, {});
    return {};
  }
  NoSelfContact(const Spec&, const MonitorContext&) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const mjData* d = sim.data();
    bool touching = false;
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      if (c.dist > 0.0 || !sim.IsRobotGeom(c.geom1) || !sim.IsRobotGeom(c.geom2)) continue;
      touching = true;
      if (first_.empty())
        first_ = GeomNameOf(sim.model(), c.geom1) + " touched " + GeomNameOf(sim.model(), c.geom2) +
                 " at t = " + Fmt(NsToSeconds(sim.time()));
    }
    if (touching) ++steps_;
    Judge(sim.time(), touching);
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r = Result("no_self_contact", "steps", static_cast<double>(steps_), 0);
    r.passed = steps_ == 0;
    r.detail = steps_ == 0 ? "no two robot geoms touched" : first_;
    return r;
  }

 private:
  long steps_ = 0;
  std::string first_;
};

class PickAndPlace final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    std::string body = "box";
    double lift_mm = 0.0, rest_tolerance_mm = 2.0;
    Window held;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"body", "lift_mm", "held_from_s", "held_to_s",
                                       "rest_tolerance_mm"});
    Spec s;
    s.line = e.line;
    if (const YAML::Node* n = f.Find("body")) s.body = r.Name(*n, "body");
    s.lift_mm = r.Positive(f.Require("lift_mm"), "lift_mm");
    s.held = ReadWindow(r, f, "held_from_s", "held_to_s", true);
    if (const YAML::Node* n = f.Find("rest_tolerance_mm"))
      s.rest_tolerance_mm = r.NonNegative(*n, "rest_tolerance_mm");
    return s;
  }
  PickAndPlace(const Spec& s, const MonitorContext& c) : spec_(s) {
    body_ = mj_name2id(c.sim.model(), mjOBJ_BODY, s.body.c_str());
    if (body_ < 0) throw InputError(c.file, s.line, "the cell has no body '" + s.body + "'");
    z0_ = c.sim.data()->xpos[3 * body_ + 2];
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    if (!spec_.held.Contains(sim.time())) {
      Judge(sim.time(), false);
      return;
    }
    const double z = sim.data()->xpos[3 * body_ + 2];
    min_held_ = std::min(min_held_, z - z0_);
    max_held_ = std::max(max_held_, z - z0_);
    ++n_;
    Judge(sim.time(), (z - z0_) * 1e3 < spec_.lift_mm);
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    mjtNum v[6];
    mj_objectVelocity(sim.model(), sim.data(), mjOBJ_BODY, body_, v, 0);
    const double speed = Vector3d(v[3], v[4], v[5]).norm();
    const double z_end = sim.data()->xpos[3 * body_ + 2] - z0_;
    const bool lifted = n_ > 0 && min_held_ * 1e3 >= spec_.lift_mm;
    const bool rest = speed < kRestSpeed && std::abs(z_end) * 1e3 <= spec_.rest_tolerance_mm;
    ExpectationResult r =
        Result("pick_and_place(" + spec_.body + ")", "mm", n_ ? min_held_ * 1e3 : 0.0, spec_.lift_mm);
    r.passed = lifted && rest;
    const double* p = sim.data()->xpos + 3 * body_;
    r.figures = {{"min_lift_while_held_mm", r.measured},
                 {"max_lift_while_held_mm", n_ ? max_held_ * 1e3 : 0.0},
                 {"final_height_change_mm", z_end * 1e3},
                 {"final_speed_mm_s", speed * 1e3},
                 {"final_x_mm", p[0] * 1e3},
                 {"final_y_mm", p[1] * 1e3}};
    r.detail = spec_.body + " lifted at least " + Fmt(r.measured, 1) + " mm while held " +
               spec_.held.Text() + ", ends " + Fmt(z_end * 1e3, 2) + " mm from its start height at " +
               Fmt(speed * 1e3, 3) + " mm/s";
    return r;
  }

 private:
  Spec spec_;
  int body_ = -1;
  double z0_ = 0.0, min_held_ = kInf, max_held_ = -kInf;
  long n_ = 0;
};

}  // namespace
}  // namespace internal

constinit const MonitorFactory kWallStopMonitor = internal::FactoryOf<internal::WallStop>();
constinit const MonitorFactory kNoContactMonitor = internal::FactoryOf<internal::NoContact>();
constinit const MonitorFactory kNoSelfContactMonitor =
    internal::FactoryOf<internal::NoSelfContact>();
constinit const MonitorFactory kPickAndPlaceMonitor = internal::FactoryOf<internal::PickAndPlace>();

}  // namespace handjog::scenario
