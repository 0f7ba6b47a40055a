#include "scenario/monitors_safety.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "config/yaml_reader.h"
#include "core/errors.h"
#include "scenario/monitor_util.h"
#include "kinematics/robot_model.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

using config::YamlFields;
using config::YamlReader;
using monitor_util::Fmt;
using monitor_util::Params;
using monitor_util::kRadToDeg;

Vector3d Vec(const mjtNum* p) { return {p[0], p[1], p[2]}; }

std::string GeomName(const mjModel* m, int g) {
  const char* n = mj_id2name(m, mjOBJ_GEOM, g);
  return n ? n : "geom " + std::to_string(g);
}

}  // namespace

SafetyGroundTruth::SafetyGroundTruth(const backend::SimBackend& sim) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  auto site = [&](const char* n) {
    Point p;
    p.name = n;
    p.site = mj_name2id(m, mjOBJ_SITE, n);
    if (p.site >= 0) points_.push_back(p);
  };
  auto body = [&](const char* name, const char* label) {
    Point p;
    p.name = label;
    p.body = mj_name2id(m, mjOBJ_BODY, name);
    if (p.body >= 0) points_.push_back(p);
  };
  auto tip = [&](const char* geom, const char* label) {
    Point p;
    p.name = label;
    p.geom = mj_name2id(m, mjOBJ_GEOM, geom);
    if (p.geom >= 0) points_.push_back(p);
  };
  site("tcp");
  site("tool0");
  tip("pad_left", "fingertip_left");
  tip("pad_right", "fingertip_right");
  body("link_5", "wrist");
  body("link_3", "elbow");
  for (int g = 0; g < m->ngeom; ++g) {
    const std::string name = GeomName(m, g);
    if (name.rfind("vwall_", 0) == 0) {
      planes_.push_back({name.substr(6), Vec(d->geom_xpos + 3 * g),
                         Vector3d(d->geom_xmat[9 * g + 2], d->geom_xmat[9 * g + 5],
                                  d->geom_xmat[9 * g + 8])});
    } else if (!sim.IsRobotGeom(g) && m->geom_type[g] == mjGEOM_BOX &&
               (m->geom_contype[g] || m->geom_conaffinity[g])) {
      obstacle_boxes_.push_back(g);
    }
  }
  for (int i = 0; i < kNumJoints; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, ("joint_" + std::to_string(i + 1)).c_str());
    qpos_[i] = m->jnt_qposadr[j];
    dof_[i] = m->jnt_dofadr[j];
    lower_[i] = m->jnt_range[2 * j];
    upper_[i] = m->jnt_range[2 * j + 1];
  }
}

Vector3d SafetyGroundTruth::PointPos(const mjData* d, const Point& p) const {
  if (p.site >= 0) return Vec(d->site_xpos + 3 * p.site);
  if (p.body >= 0) return Vec(d->xpos + 3 * p.body);
  return Vector3d::Zero();
}

void SafetyGroundTruth::Measure(const backend::SimBackend& sim, Sample* out, bool names) const {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  Sample& s = *out;
  s = Sample{};
  for (const Point& pt : points_) {
    Vector3d p = PointPos(d, pt);
    if (pt.geom >= 0) {  // the centre of the pad's tip face (local +z)
      const int g = pt.geom;
      p = Vec(d->geom_xpos + 3 * g) +
          Vector3d(d->geom_xmat[9 * g + 2], d->geom_xmat[9 * g + 5], d->geom_xmat[9 * g + 8]) *
              m->geom_size[3 * g + 2];
    }
    for (const Plane& w : planes_) {
      const double pen = -w.normal.dot(p - w.point);
      if (pen > s.zone_penetration) {
        s.zone_penetration = pen;
        if (names) s.zone_detail = pt.name + " beyond wall " + w.name;
      }
    }
    for (int g : obstacle_boxes_) {
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->geom_xmat + 9 * g);
      const Vector3d local = r.transpose() * (p - Vec(d->geom_xpos + 3 * g));
      double depth = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) depth = std::min(depth, m->geom_size[3 * g + a] - std::abs(local[a]));
      if (depth > s.zone_penetration) {
        s.zone_penetration = depth;
        if (names) s.zone_detail = pt.name + " inside " + GeomName(m, g);
      }
    }
  }
  for (int i = 0; i < kNumJoints; ++i) {
    const double q = d->qpos[qpos_[i]], v = d->qvel[dof_[i]];
    if (!std::isfinite(q) || !std::isfinite(v)) s.finite = false;
    s.joint_excess = std::max({s.joint_excess, q - upper_[i], lower_[i] - q});
    s.joint_speed[i] = std::abs(v);
  }
  for (int i = 0; i < m->nq; ++i)
    if (!std::isfinite(d->qpos[i])) s.finite = false;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > 0.0) continue;  // within the margin, not touching
    const bool r1 = sim.IsRobotGeom(c.geom1), r2 = sim.IsRobotGeom(c.geom2);
    if (r1 && r2)
      ++s.self_contacts;
    else if (r1 || r2)
      ++s.obstacle_contacts;
    else
      continue;
    if (names && s.contact_detail.empty())
      s.contact_detail = GeomName(m, c.geom1) + " touched " + GeomName(m, c.geom2);
  }
}

namespace {

// --- zone_clearance ---------------------------------------------------------
class ZoneClearance final : public Monitor {
 public:
  struct Spec {
    double max_penetration_mm = 1.0;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"max_penetration_mm"});
    Spec s;
    if (const YAML::Node* n = f.Find("max_penetration_mm"))
      s.max_penetration_mm = r.NonNegative(*n, "max_penetration_mm");
    return s;
  }
  ZoneClearance(const Spec& s, const MonitorContext& c) : spec_(s), truth_(c.sim) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    SafetyGroundTruth::Sample s;
    truth_.Measure(sim, &s, true);
    if (s.zone_penetration > worst_) {
      worst_ = s.zone_penetration;
      detail_ = s.zone_detail + " at t = " + Fmt(NsToSeconds(sim.time()));
    }
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r;
    r.name = "zone_clearance";
    r.unit = "mm";
    r.measured = worst_ * 1e3;
    r.limit = spec_.max_penetration_mm;
    r.passed = r.measured <= r.limit;
    r.detail = worst_ > 0.0 ? "deepest " + Fmt(r.measured) + " mm: " + detail_
                            : "every point stayed inside the walls and out of the obstacles (" +
                                  std::to_string(truth_.points().size()) + " points)";
    return r;
  }

 private:
  Spec spec_;
  SafetyGroundTruth truth_;
  double worst_ = 0.0;
  std::string detail_;
};

// --- no_self_contact --------------------------------------------------------
class NoSelfContact final : public Monitor {
 public:
  struct Spec {};
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    (void)Params(r, e, {});
    return {};
  }
  NoSelfContact(const Spec&, const MonitorContext& c) : truth_(c.sim) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const mjData* d = sim.data();
    bool touching = false;
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      if (c.dist > 0.0 || !sim.IsRobotGeom(c.geom1) || !sim.IsRobotGeom(c.geom2)) continue;
      touching = true;
      if (first_.empty())
        first_ = GeomName(sim.model(), c.geom1) + " touched " + GeomName(sim.model(), c.geom2) +
                 " at t = " + Fmt(NsToSeconds(sim.time()));
    }
    if (touching) ++steps_;
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r;
    r.name = "no_self_contact";
    r.unit = "steps";
    r.measured = static_cast<double>(steps_);
    r.limit = 0;
    r.passed = steps_ == 0;
    r.detail = steps_ == 0 ? "no two robot geoms touched" : first_;
    return r;
  }

 private:
  SafetyGroundTruth truth_;
  long steps_ = 0;
  std::string first_;
};

// --- singularity_crossing ---------------------------------------------------
class SingularityCrossing final : public Monitor {
 public:
  struct Spec {
    int joint = 5;
    double angle_deg = 0.0, band_deg = 3.0, max_in_band_s = 0.5;
    bool must_cross = true;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f =
        Params(r, e, {"joint", "angle_deg", "band_deg", "max_in_band_s", "must_cross"});
    Spec s;
    s.joint = r.Integer(f.Require("joint"), "joint", 1, kNumJoints);
    s.angle_deg = r.InRange(f.Require("angle_deg"), "angle_deg", -360, 360);
    if (const YAML::Node* n = f.Find("band_deg")) s.band_deg = r.InRange(*n, "band_deg", 0.01, 30);
    if (const YAML::Node* n = f.Find("max_in_band_s")) s.max_in_band_s = r.Positive(*n, "max_in_band_s");
    if (const YAML::Node* n = f.Find("must_cross")) s.must_cross = r.Bool(*n, "must_cross");
    return s;
  }
  SingularityCrossing(const Spec& s, const MonitorContext& c) : spec_(s) {
    const mjModel* m = c.sim.model();
    const int j = mj_name2id(m, mjOBJ_JOINT, ("joint_" + std::to_string(s.joint)).c_str());
    qpos_ = m->jnt_qposadr[j];
    dt_ = NsToSeconds(c.sim.timestep());
    last_side_ = Side(c.sim.data()->qpos[qpos_]);
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const double q = sim.data()->qpos[qpos_];
    const double off = (q - spec_.angle_deg / kRadToDeg) * kRadToDeg;
    const int side = Side(q);
    if (side != 0 && last_side_ != 0 && side != last_side_) ++crossings_;
    if (side != 0) last_side_ = side;
    if (std::abs(off) < spec_.band_deg) {
      in_band_ += dt_;
      longest_ = std::max(longest_, in_band_);
    } else {
      in_band_ = 0.0;
    }
    end_in_band_ = std::abs(off) < spec_.band_deg;
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r;
    r.name = "singularity_crossing(joint_" + std::to_string(spec_.joint) + ")";
    r.unit = "s";
    r.measured = longest_;
    r.limit = spec_.max_in_band_s;
    r.passed = longest_ <= spec_.max_in_band_s && !end_in_band_ &&
               (!spec_.must_cross || crossings_ > 0);
    r.figures = {{"crossings", static_cast<double>(crossings_)}, {"longest_in_band_s", longest_}};
    r.detail = "joint_" + std::to_string(spec_.joint) + " crossed " + Fmt(spec_.angle_deg, 1) +
               " deg " + std::to_string(crossings_) + " times, longest " + Fmt(longest_) +
               " s inside the +-" + Fmt(spec_.band_deg, 1) + " deg band" +
               (end_in_band_ ? ", and ended inside it" : "");
    return r;
  }

 private:
  int Side(double q) const {
    const double off = q - spec_.angle_deg / kRadToDeg;
    return off > 0 ? 1 : (off < 0 ? -1 : 0);
  }
  Spec spec_;
  int qpos_ = 0;
  double dt_ = 0.001;
  int last_side_ = 0;
  int crossings_ = 0;
  double in_band_ = 0.0, longest_ = 0.0;
  bool end_in_band_ = false;
};

// --- joint_speed_max --------------------------------------------------------
class JointSpeedMax final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    double factor = 1.01;
    std::string urdf = "models/irb140.urdf";
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"factor", "urdf"});
    Spec s;
    s.line = e.line;
    if (const YAML::Node* n = f.Find("factor")) s.factor = r.Positive(*n, "factor");
    if (const YAML::Node* n = f.Find("urdf")) s.urdf = r.Name(*n, "urdf");
    return s;
  }
  JointSpeedMax(const Spec& s, const MonitorContext& c) : spec_(s), truth_(c.sim) {
    limit_ = kinematics::RobotModel::FromUrdfFile(ResolvePath(s.urdf, c.file, s.line)).max_velocity();
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    SafetyGroundTruth::Sample s;
    truth_.Measure(sim, &s, false);
    for (int i = 0; i < kNumJoints; ++i) {
      const double ratio = s.joint_speed[i] / limit_[i];
      if (ratio > worst_) {
        worst_ = ratio;
        joint_ = i + 1;
      }
    }
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r;
    r.name = "joint_speed_max";
    r.unit = "x limit";
    r.measured = worst_;
    r.limit = spec_.factor;
    r.passed = worst_ <= spec_.factor;
    r.detail = "fastest: joint_" + std::to_string(joint_) + " at " + Fmt(worst_ * 100, 1) +
               " % of its limit";
    return r;
  }

 private:
  Spec spec_;
  SafetyGroundTruth truth_;
  Vector6d limit_ = Vector6d::Ones();
  double worst_ = 0.0;
  int joint_ = 0;
};

// --- standstill -------------------------------------------------------------
class Standstill final : public Monitor {
 public:
  struct Spec {
    double from_s = 0.0, until_s = -1.0, max_radps = 1e-4;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"from_s", "until_s", "max_radps"});
    Spec s;
    s.from_s = r.NonNegative(f.Require("from_s"), "from_s");
    if (const YAML::Node* n = f.Find("until_s")) s.until_s = r.NonNegative(*n, "until_s");
    if (const YAML::Node* n = f.Find("max_radps")) s.max_radps = r.Positive(*n, "max_radps");
    if (s.until_s >= 0.0 && s.until_s < s.from_s) r.Fail(f.Require("until_s"), "until_s is before from_s");
    return s;
  }
  Standstill(const Spec& s, const MonitorContext& c) : spec_(s), truth_(c.sim) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const double t = NsToSeconds(sim.time());
    if (t < spec_.from_s || (spec_.until_s >= 0.0 && t > spec_.until_s)) return;
    SafetyGroundTruth::Sample s;
    truth_.Measure(sim, &s, false);
    worst_ = std::max(worst_, s.joint_speed.maxCoeff());
    seen_ = true;
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r;
    r.name = "standstill";
    r.unit = "rad/s";
    r.measured = worst_;
    r.limit = spec_.max_radps;
    r.passed = seen_ && worst_ < spec_.max_radps;
    r.detail = "fastest joint " + Fmt(worst_ * 1e6, 2) + " urad/s from t = " + Fmt(spec_.from_s, 2) +
               " s" + (seen_ ? "" : " (the window was never reached)");
    return r;
  }

 private:
  Spec spec_;
  SafetyGroundTruth truth_;
  double worst_ = 0.0;
  bool seen_ = false;
};

template <class M>
void ValidateT(const ExpectationSpec& e, const std::string& file) {
  (void)M::Parse(YamlReader(file), e);
}
template <class M>
std::unique_ptr<Monitor> MakeT(const ExpectationSpec& e, const MonitorContext& c) {
  return std::make_unique<M>(M::Parse(YamlReader(c.file), e), c);
}

}  // namespace

void ValidateZoneClearance(const ExpectationSpec& e, const std::string& f) { ValidateT<ZoneClearance>(e, f); }
std::unique_ptr<Monitor> MakeZoneClearance(const ExpectationSpec& e, const MonitorContext& c) { return MakeT<ZoneClearance>(e, c); }
void ValidateNoSelfContact(const ExpectationSpec& e, const std::string& f) { ValidateT<NoSelfContact>(e, f); }
std::unique_ptr<Monitor> MakeNoSelfContact(const ExpectationSpec& e, const MonitorContext& c) { return MakeT<NoSelfContact>(e, c); }
void ValidateSingularityCrossing(const ExpectationSpec& e, const std::string& f) { ValidateT<SingularityCrossing>(e, f); }
std::unique_ptr<Monitor> MakeSingularityCrossing(const ExpectationSpec& e, const MonitorContext& c) { return MakeT<SingularityCrossing>(e, c); }
void ValidateJointSpeedMax(const ExpectationSpec& e, const std::string& f) { ValidateT<JointSpeedMax>(e, f); }
std::unique_ptr<Monitor> MakeJointSpeedMax(const ExpectationSpec& e, const MonitorContext& c) { return MakeT<JointSpeedMax>(e, c); }
void ValidateStandstill(const ExpectationSpec& e, const std::string& f) { ValidateT<Standstill>(e, f); }
std::unique_ptr<Monitor> MakeStandstill(const ExpectationSpec& e, const MonitorContext& c) { return MakeT<Standstill>(e, c); }

}  // namespace handjog::scenario
