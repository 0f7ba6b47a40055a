#include "scenario/monitors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "config/yaml_reader.h"
#include "core/errors.h"
#include "scenario/monitor_util.h"
#include "scenario/monitors_motion.h"
#include "scenario/monitors_safety.h"
#include "scenario/monitors_teach.h"

namespace handjog::scenario {
namespace {

using config::YamlFields;
using config::YamlReader;
using monitor_util::Fmt;
using monitor_util::Params;
using monitor_util::kRadToDeg;
using monitor_util::RequireSite;
using monitor_util::SitePos;
using monitor_util::SiteLinearVelocity;
using monitor_util::kRestSpeed;

constexpr double kRestJointSpeed = 1e-3;  // rad/s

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
    const mjModel* m = c.sim.model();
    const std::string geom = "vwall_" + e.wall;
    const int g = mj_name2id(m, mjOBJ_GEOM, geom.c_str());
    if (g < 0) throw InputError(c.file, e.line, "the cell has no wall geom '" + geom + "'");
    const mjData* d = c.sim.data();
    point_ = {d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]};
    // the geom's local z axis points into the safe side
    normal_ = {d->geom_xmat[9 * g + 2], d->geom_xmat[9 * g + 5], d->geom_xmat[9 * g + 8]};
    site_ = RequireSite(m, e.point, c.file, e.line);
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    min_distance_ = std::min(min_distance_, normal_.dot(SitePos(sim.data(), site_) - point_));
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    const double final_d = normal_.dot(SitePos(sim.data(), site_) - point_);
    const double speed = SiteLinearVelocity(sim.model(), sim.data(), site_).norm();
    ExpectationResult r;
    r.name = "wall_stop(" + spec_.wall + ")";
    r.unit = "mm";
    r.measured = std::max(0.0, -min_distance_) * 1e3;  // penetration
    r.limit = spec_.max_penetration_mm;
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
  double min_distance_ = std::numeric_limits<double>::infinity();
};

class NoContact final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    std::vector<std::string> geoms;
    // [robot geom, other geom] pairs whose contact is a grasp, not a collision
    std::vector<std::pair<std::string, std::string>> allow;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"with", "allow"});
    Spec s;
    s.line = e.line;
    if (const YAML::Node* w = f.Find("with")) {
      if (!w->IsSequence()) r.Fail(*w, "no_contact 'with' must be a list of geom names");
      for (const auto& g : *w) s.geoms.push_back(r.Name(g, "geom name"));
    }
    if (const YAML::Node* a = f.Find("allow")) {
      if (!a->IsSequence()) r.Fail(*a, "no_contact 'allow' must be a list of [robot geom, geom] pairs");
      for (const auto& p : *a) {
        if (!p.IsSequence() || p.size() != 2)
          r.Fail(p, "no_contact 'allow' entries are [robot geom, geom] pairs, not " + config::Quote(p));
        s.allow.emplace_back(r.Name(p[0], "robot geom name"), r.Name(p[1], "geom name"));
      }
    }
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
    for (const auto& [robot, other] : e.allow) {
      const int a = mj_name2id(m, mjOBJ_GEOM, robot.c_str());
      const int b = mj_name2id(m, mjOBJ_GEOM, other.c_str());
      if (a < 0 || b < 0)
        throw InputError(c.file, e.line, "the cell has no geom '" + (a < 0 ? robot : other) + "'");
      if (!c.sim.IsRobotGeom(a))
        throw InputError(c.file, e.line, "no_contact allow: '" + robot + "' is not a robot geom");
      if (c.sim.IsRobotGeom(b))
        throw InputError(c.file, e.line, "no_contact allow: '" + other + "' is not a cell geom");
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
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r;
    r.name = "no_contact";
    r.unit = "steps";
    r.measured = static_cast<double>(steps_);
    r.limit = 0;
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

// joint ids and ranges of joint_1..joint_6
struct JointTable {
  explicit JointTable(const mjModel* m) {
    for (int i = 0; i < kNumJoints; ++i) {
      const std::string n = "joint_" + std::to_string(i + 1);
      const int j = mj_name2id(m, mjOBJ_JOINT, n.c_str());
      qpos[i] = m->jnt_qposadr[j];
      dof[i] = m->jnt_dofadr[j];
      lower[i] = m->jnt_range[2 * j];
      upper[i] = m->jnt_range[2 * j + 1];
    }
  }
  int qpos[kNumJoints];
  int dof[kNumJoints];
  double lower[kNumJoints];
  double upper[kNumJoints];
};

class JointRange final : public Monitor {
 public:
  struct Spec {
    double max_excess_deg = 0.0;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"max_excess_deg"});
    Spec s;
    if (const YAML::Node* n = f.Find("max_excess_deg")) s.max_excess_deg = r.NonNegative(*n, "max_excess_deg");
    return s;
  }
  JointRange(const Spec& e, const MonitorContext& c) : spec_(e), joints_(c.sim.model()) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    for (int i = 0; i < kNumJoints; ++i) {
      const double q = sim.data()->qpos[joints_.qpos[i]];
      const double excess = std::max({0.0, q - joints_.upper[i], joints_.lower[i] - q});
      if (excess > worst_) {
        worst_ = excess;
        worst_joint_ = i + 1;
      }
    }
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r;
    r.name = "joint_range";
    r.unit = "deg";
    r.measured = worst_ * kRadToDeg;
    r.limit = spec_.max_excess_deg;
    r.passed = r.measured <= r.limit;
    r.detail = worst_joint_ == 0 ? "every joint stayed inside its range"
                                 : "joint_" + std::to_string(worst_joint_) + " left its range by " +
                                       Fmt(r.measured, 4) + " deg";
    return r;
  }

 private:
  Spec spec_;
  JointTable joints_;
  double worst_ = 0.0;
  int worst_joint_ = 0;
};

class JointLimitStop final : public Monitor {
 public:
  struct Spec {
    int joint = 1;
    std::string side;
    double margin_deg = -1.0;  // < 0: the safety config's margin
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"joint", "side", "margin_deg"});
    Spec s;
    s.joint = r.Integer(f.Require("joint"), "joint", 1, kNumJoints);
    s.side = r.OneOf(f.Require("side"), "side", {"lower", "upper"});
    if (const YAML::Node* n = f.Find("margin_deg")) s.margin_deg = r.InRange(*n, "margin_deg", 0, 90);
    return s;
  }
  JointLimitStop(const Spec& e, const MonitorContext& c) : spec_(e), joints_(c.sim.model()) {
    margin_ = spec_.margin_deg >= 0 ? spec_.margin_deg / kRadToDeg : c.safety.joint_margin;
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    min_room_ = std::min(min_room_, Room(sim));
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    const int i = spec_.joint - 1;
    const double room = Room(sim);
    const double speed = std::abs(sim.data()->qvel[joints_.dof[i]]);
    ExpectationResult r;
    r.name = "joint_limit_stop(joint_" + std::to_string(spec_.joint) + "," + spec_.side + ")";
    r.unit = "deg";
    r.measured = room * kRadToDeg;  // where it came to rest, inside the limit
    r.limit = margin_ * kRadToDeg;
    const bool rest = speed < kRestJointSpeed;
    r.passed = min_room_ >= 0.0 && room <= margin_ && rest;
    r.figures = {{"final_room_deg", room * kRadToDeg},
                 {"min_room_deg", min_room_ * kRadToDeg},
                 {"final_speed_deg_s", speed * kRadToDeg},
                 {"margin_deg", margin_ * kRadToDeg}};
    r.detail = "joint_" + std::to_string(spec_.joint) + " ends " + Fmt(room * kRadToDeg) +
               " deg inside its " + spec_.side + " limit (closest " +
               Fmt(min_room_ * kRadToDeg) + " deg) at " + Fmt(speed * kRadToDeg) + " deg/s";
    return r;
  }

 private:
  double Room(const backend::SimBackend& sim) const {
    const int i = spec_.joint - 1;
    const double q = sim.data()->qpos[joints_.qpos[i]];
    return spec_.side == "upper" ? joints_.upper[i] - q : q - joints_.lower[i];
  }
  Spec spec_;
  JointTable joints_;
  double margin_ = 0.0;
  double min_room_ = std::numeric_limits<double>::infinity();
};

class TcpSpeedMax final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    double max_mm_s = 0.0;
    std::vector<std::string> sites = {"tcp"};
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"max_mm_s", "sites"});
    Spec s;
    s.line = e.line;
    s.max_mm_s = r.NonNegative(f.Require("max_mm_s"), "max_mm_s");
    if (const YAML::Node* n = f.Find("sites")) {
      if (!n->IsSequence() || n->size() == 0)
        r.Fail(*n, "tcp_speed_max 'sites' must be a non-empty list of site names, not " +
                       config::Quote(*n));
      s.sites.clear();
      for (const auto& site : *n) s.sites.push_back(r.Name(site, "site name"));
    }
    return s;
  }
  TcpSpeedMax(const Spec& e, const MonitorContext& c) : spec_(e), peak_(e.sites.size(), 0.0) {
    for (const std::string& name : e.sites) sites_.push_back(RequireSite(c.sim.model(), name, c.file, e.line));
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    for (std::size_t i = 0; i < sites_.size(); ++i) {
      const double v = SiteLinearVelocity(sim.model(), sim.data(), sites_[i]).norm();
      peak_[i] = std::max(peak_[i], v);
      if (v > max_) max_ = v, max_site_ = static_cast<int>(i), max_time_ = sim.time();
    }
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r;
    r.name = "tcp_speed_max";
    r.unit = "mm/s";
    r.measured = max_ * 1e3;
    r.limit = spec_.max_mm_s;
    r.passed = r.measured <= r.limit;
    r.detail = "peak speed " + Fmt(r.measured, 1) + " mm/s of " + spec_.sites[max_site_] +
               " at t = " + Fmt(NsToSeconds(max_time_));
    for (std::size_t i = 0; i < sites_.size(); ++i) {
      r.figures.emplace_back("peak_" + spec_.sites[i] + "_mm_s", peak_[i] * 1e3);
      if (sites_.size() > 1 && static_cast<int>(i) != max_site_)
        r.detail += ", " + spec_.sites[i] + " " + Fmt(peak_[i] * 1e3, 1);
    }
    r.figures.emplace_back("peak_t_s", NsToSeconds(max_time_));
    r.labels = {{"peak_site", spec_.sites[max_site_]}};
    return r;
  }

 private:
  Spec spec_;
  std::vector<int> sites_;
  std::vector<double> peak_;   // m/s, per site
  double max_ = 0.0;
  int max_site_ = 0;
  TimeNs max_time_ = 0;
};

class Moved final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    std::string point = "tcp";
    double min_mm = 0.0;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"point", "min_mm"});
    Spec s;
    s.line = e.line;
    if (const YAML::Node* n = f.Find("point")) s.point = r.Name(*n, "point");
    s.min_mm = r.NonNegative(f.Require("min_mm"), "min_mm");
    return s;
  }
  Moved(const Spec& e, const MonitorContext& c)
      : spec_(e), site_(RequireSite(c.sim.model(), e.point, c.file, e.line)) {
    start_ = SitePos(c.sim.data(), site_);
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    farthest_ = std::max(farthest_, (SitePos(sim.data(), site_) - start_).norm());
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    const double d = (SitePos(sim.data(), site_) - start_).norm();
    ExpectationResult r;
    r.name = "moved(" + spec_.point + ")";
    r.unit = "mm";
    r.measured = d * 1e3;
    r.limit = spec_.min_mm;
    r.passed = r.measured >= r.limit;
    r.figures = {{"farthest_mm", farthest_ * 1e3}};
    r.detail = spec_.point + " ends " + Fmt(r.measured, 1) + " mm from its start";
    return r;
  }

 private:
  Spec spec_;
  int site_;
  Vector3d start_;
  double farthest_ = 0.0;
};

class PhysicsOk final : public Monitor {
 public:
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const mjData* d = sim.data();
    for (int i = 0; i < sim.model()->nq; ++i)
      if (!std::isfinite(d->qpos[i])) finite_ = false;
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r;
    r.name = "physics_ok";
    r.unit = "warnings";
    r.measured = sim.warning_count();
    r.limit = 0;
    r.passed = finite_ && sim.warning_count() == 0;
    r.detail = !finite_ ? "the state became non-finite"
                        : (sim.warning_count() == 0 ? "no MuJoCo warning"
                                                    : std::to_string(sim.warning_count()) +
                                                          " MuJoCo warnings" +
                                                          (sim.warnings().size() > 0
                                                               ? ": " + sim.warnings().Joined()
                                                               : ""));
    return r;
  }

 private:
  bool finite_ = true;
};

template <class M>
void Validate(const ExpectationSpec& e, const std::string& file) {
  (void)M::Parse(YamlReader(file), e);
}

template <class M>
std::unique_ptr<Monitor> Make(const ExpectationSpec& e, const MonitorContext& c) {
  return std::make_unique<M>(M::Parse(YamlReader(c.file), e), c);
}

// every expectation kind: add a monitor here
struct Kind {
  const char* name;
  void (*validate)(const ExpectationSpec&, const std::string&);
  std::unique_ptr<Monitor> (*make)(const ExpectationSpec&, const MonitorContext&);
};
const Kind kKinds[] = {
    {"wall_stop", Validate<WallStop>, Make<WallStop>},
    {"no_contact", Validate<NoContact>, Make<NoContact>},
    {"joint_range", Validate<JointRange>, Make<JointRange>},
    {"joint_limit_stop", Validate<JointLimitStop>, Make<JointLimitStop>},
    {"tcp_speed_max", Validate<TcpSpeedMax>, Make<TcpSpeedMax>},
    {"moved", Validate<Moved>, Make<Moved>},
    {"tcp_twist", ValidateTcpTwist, MakeTcpTwist},
    {"tcp_still", ValidateTcpStill, MakeTcpStill},
    {"tcp_circle", ValidateTcpCircle, MakeTcpCircle},
    {"joint_jog", ValidateJointJog, MakeJointJog},
    {"pick_and_place", ValidatePickAndPlace, MakePickAndPlace},
    {"softener_no_peak", ValidateSoftenerNoPeak, MakeSoftenerNoPeak},
    {"engaged", ValidateEngaged, MakeEngaged},
    {"menu_sequence", ValidateMenuSequence, MakeMenuSequence},
    {"teach_replay", ValidateTeachReplay, MakeTeachReplay},
    {"teach_play_complete", ValidateTeachPlayComplete, MakeTeachPlayComplete},
    {"zone_clearance", ValidateZoneClearance, MakeZoneClearance},
    {"no_self_contact", ValidateNoSelfContact, MakeNoSelfContact},
    {"singularity_crossing", ValidateSingularityCrossing, MakeSingularityCrossing},
    {"joint_speed_max", ValidateJointSpeedMax, MakeJointSpeedMax},
    {"angular_speed_max", ValidateAngularSpeedMax, MakeAngularSpeedMax},
    {"standstill", ValidateStandstill, MakeStandstill},
};

const Kind& FindKind(const ExpectationSpec& e, const std::string& file) {
  for (const Kind& k : kKinds)
    if (e.kind == k.name) return k;
  std::string known;
  for (const Kind& k : kKinds) known += (known.empty() ? "" : ", ") + std::string(k.name);
  throw InputError(file, e.line, "unknown expectation '" + e.kind + "' (known: " + known + ")");
}

}  // namespace

void ValidateExpectation(const ExpectationSpec& e, const std::string& file) {
  FindKind(e, file).validate(e, file);
}

std::unique_ptr<Monitor> MakeMonitor(const ExpectationSpec& e, const MonitorContext& c) {
  return FindKind(e, c.file).make(e, c);
}

std::unique_ptr<Monitor> MakePhysicsMonitor() { return std::make_unique<PhysicsOk>(); }

}  // namespace handjog::scenario
