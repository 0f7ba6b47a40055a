#include "scenario/monitors_safety.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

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
using monitor_util::RequireSite;

constexpr double kInf = std::numeric_limits<double>::infinity();

Vector3d Vec(const mjtNum* p) { return {p[0], p[1], p[2]}; }

Matrix3d Mat(const mjtNum* r) {
  Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[3 * i + j];
  return m;
}

const char* TypeName(int t) {
  switch (t) {
    case mjGEOM_PLANE: return "plane";
    case mjGEOM_HFIELD: return "hfield";
    case mjGEOM_SPHERE: return "sphere";
    case mjGEOM_CAPSULE: return "capsule";
    case mjGEOM_ELLIPSOID: return "ellipsoid";
    case mjGEOM_CYLINDER: return "cylinder";
    case mjGEOM_BOX: return "box";
    case mjGEOM_MESH: return "mesh";
    default: return "unknown";
  }
}

// millimetres in a message: 1 decimal, 3 below a millimetre
std::string Mm(double m) {
  const double mm = m * 1e3;
  return Fmt(mm, std::abs(mm) < 1.0 ? 3 : 1);
}

std::string GeomNameOf(const mjModel* m, int g) {
  const char* n = mj_id2name(m, mjOBJ_GEOM, g);
  return n ? n : "geom " + std::to_string(g);
}

// the joint ids, ranges and addresses of joint_1..joint_6
struct ArmJoints {
  explicit ArmJoints(const mjModel* m) {
    for (int i = 0; i < kNumJoints; ++i) {
      const int j = mj_name2id(m, mjOBJ_JOINT, ("joint_" + std::to_string(i + 1)).c_str());
      qpos[i] = m->jnt_qposadr[j];
      dof[i] = m->jnt_dofadr[j];
      lower[i] = m->jnt_range[2 * j];
      upper[i] = m->jnt_range[2 * j + 1];
    }
  }
  Vector6d Speeds(const mjData* d) const {
    Vector6d v;
    for (int i = 0; i < kNumJoints; ++i) v[i] = std::abs(d->qvel[dof[i]]);
    return v;
  }
  std::array<int, kNumJoints> qpos{}, dof{};
  std::array<double, kNumJoints> lower{}, upper{};
};

}  // namespace

SafetyGroundTruth::SafetyGroundTruth(const backend::SimBackend& sim, const std::string& file)
    : model_(sim.model()) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  names_.reserve(m->ngeom);
  for (int g = 0; g < m->ngeom; ++g) {
    const char* n = mj_id2name(m, mjOBJ_GEOM, g);
    names_.push_back(n ? n : "geom " + std::to_string(g));
  }
  // the walls first, then every other collidable geom that is not the robot's
  for (int g = 0; g < m->ngeom; ++g) {
    if (names_[g].rfind("vwall_", 0) != 0) continue;
    Zone z;
    z.name = names_[g].substr(6);
    z.geom = g;
    z.wall = true;
    z.shape.type = GeomType::kPlane;
    z.shape.pos = Vec(d->geom_xpos + 3 * g);
    z.shape.rot = Mat(d->geom_xmat + 9 * g);
    zones_.push_back(z);
  }
  num_walls_ = static_cast<int>(zones_.size());
  for (int g = 0; g < m->ngeom; ++g) {
    const bool collides = m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
    if (!collides || names_[g].rfind("vwall_", 0) == 0) continue;
    const int type = m->geom_type[g];
    if (sim.IsRobotGeom(g)) {
      if (type != mjGEOM_SPHERE && type != mjGEOM_CAPSULE && type != mjGEOM_CYLINDER &&
          type != mjGEOM_BOX)
        throw InputError(file, 0, "the ground truth cannot judge robot geom '" + names_[g] +
                                      "' of type " + TypeName(type) +
                                      " (sphere, capsule, cylinder or box)");
      if (FixedInCell(m, d, g)) {
        fixed_.push_back(g);
      } else {
        judged_.push_back(g);
        rbound_.push_back(m->geom_rbound[g]);
      }
      continue;
    }
    if (type != mjGEOM_BOX && type != mjGEOM_PLANE)
      throw InputError(file, 0, "the ground truth cannot judge cell geom '" + names_[g] +
                                    "' of type " + TypeName(type) + " (box or plane)");
    Zone z;
    z.name = names_[g];
    z.geom = g;
    z.shape = ShapeOf(d, g);
    z.moves = m->body_weldid[m->geom_bodyid[g]] != 0;
    zones_.push_back(z);
  }
  for (const Zone& z : zones_) zone_now_.push_back(z.shape);
}

bool SafetyGroundTruth::FixedInCell(const mjModel* m, const mjData* d, int g) {
  const int body = m->geom_bodyid[g];
  if (m->body_weldid[body] == 0) return true;  // welded to the world
  // round about its own axis (a sphere about any axis through its centre)
  const int type = m->geom_type[g];
  if (type != mjGEOM_SPHERE && type != mjGEOM_CAPSULE && type != mjGEOM_CYLINDER) return false;
  const Vector3d centre = Vec(d->geom_xpos + 3 * g);
  const Vector3d axis(d->geom_xmat[9 * g + 2], d->geom_xmat[9 * g + 5], d->geom_xmat[9 * g + 8]);
  constexpr double kTol = 1e-9;
  // every joint up the chain must turn the geom about that same line
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      if (m->jnt_type[j] != mjJNT_HINGE) return false;
      const Vector3d ja = Vec(d->xaxis + 3 * j), anchor = Vec(d->xanchor + 3 * j);
      if (ja.cross(centre - anchor).norm() > kTol) return false;  // centre off the joint axis
      if (type != mjGEOM_SPHERE && ja.cross(axis).norm() > kTol) return false;
    }
  }
  return true;
}

GeomShape SafetyGroundTruth::ShapeOf(const mjData* d, int g) const {
  GeomShape s;
  switch (model_->geom_type[g]) {
    case mjGEOM_SPHERE: s.type = GeomType::kSphere; break;
    case mjGEOM_CAPSULE: s.type = GeomType::kCapsule; break;
    case mjGEOM_CYLINDER: s.type = GeomType::kCylinder; break;
    case mjGEOM_BOX: s.type = GeomType::kBox; break;
    default: s.type = GeomType::kPlane; break;
  }
  s.pos = Vec(d->geom_xpos + 3 * g);
  s.rot = Mat(d->geom_xmat + 9 * g);
  s.size = Vec(model_->geom_size + 3 * g);
  return s;
}

int SafetyGroundTruth::JudgedIndex(int g) const {
  for (std::size_t i = 0; i < judged_.size(); ++i)
    if (judged_[i] == g) return static_cast<int>(i);
  return -1;
}

int SafetyGroundTruth::ZoneIndex(int g) const {
  for (std::size_t i = 0; i < zones_.size(); ++i)
    if (zones_[i].geom == g) return static_cast<int>(i);
  return -1;
}

SafetyGroundTruth::Clearance SafetyGroundTruth::Nearest(const mjData* d, double below,
                                                        const char* skip) const {
  Clearance best;
  best.distance = below;
  // the zones that move (the cube) where they are now
  for (std::size_t z = 0; z < zones_.size(); ++z)
    if (zones_[z].moves) {
      zone_now_[z].pos = Vec(d->geom_xpos + 3 * zones_[z].geom);
      zone_now_[z].rot = Mat(d->geom_xmat + 9 * zones_[z].geom);
    }
  const int nz = static_cast<int>(zones_.size());
  for (std::size_t i = 0; i < judged_.size(); ++i) {
    const int g = judged_[i];
    const Vector3d centre = Vec(d->geom_xpos + 3 * g);
    const double rb = rbound_[i];
    const char* row = skip ? skip + i * nz : nullptr;
    GeomShape a;
    bool shaped = false;
    for (int z = 0; z < nz; ++z) {
      if (row && row[z]) continue;
      const GeomShape& zone = zone_now_[z];
      // the bounding sphere first: most pairs end here
      double dist;
      if (zone.type == GeomType::kPlane) {
        const Vector3d n = zone.rot.col(2);
        const double gap = n.dot(centre - zone.pos);
        if (gap - rb >= best.distance) continue;
        if (!shaped) a = ShapeOf(d, g), shaped = true;
        dist = gap - Extent(a, n);
      } else {
        if (PointBoxDistance(centre, zone) - rb >= best.distance) continue;
        if (!shaped) a = ShapeOf(d, g), shaped = true;
        dist = GeomSeparation(a, zone, best.distance).distance;
      }
      if (dist < best.distance) {
        best.distance = dist;
        best.geom = g;
        best.zone = z;
      }
    }
  }
  // where, on the nearest pair only
  if (best.geom >= 0) best.point = GeomSeparation(ShapeOf(d, best.geom), zone_now_[best.zone]).point;
  return best;
}

void SafetyGroundTruth::WallClearances(const mjData* d, double* distance, int* geom) const {
  for (int w = 0; w < num_walls_; ++w) {
    distance[w] = kInf;
    geom[w] = -1;
  }
  for (std::size_t i = 0; i < judged_.size(); ++i) {
    const int g = judged_[i];
    const Vector3d centre = Vec(d->geom_xpos + 3 * g);
    GeomShape a;
    bool shaped = false;
    for (int w = 0; w < num_walls_; ++w) {
      const GeomShape& p = zones_[w].shape;
      const Vector3d n = p.rot.col(2);
      const double gap = n.dot(centre - p.pos);
      if (gap - rbound_[i] >= distance[w]) continue;
      if (!shaped) a = ShapeOf(d, g), shaped = true;
      const double dist = gap - Extent(a, n);
      if (dist < distance[w]) distance[w] = dist, geom[w] = static_cast<int>(i);
    }
  }
}

void CheckStartState(const backend::SimBackend& sim, const std::string& file,
                     const std::string& pose_key) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  // joints first: inside their MJCF ranges (1e-9 rad: a pose written in degrees
  // at a limit rounds within it)
  const ArmJoints joints(m);
  for (int i = 0; i < kNumJoints; ++i) {
    const double q = d->qpos[joints.qpos[i]];
    const std::string joint = "joint " + std::to_string(i + 1);
    if (!std::isfinite(q))
      throw InputError(file, 0, pose_key + ": " + joint + " is not a finite angle");
    const double excess = std::max(q - joints.upper[i], joints.lower[i] - q);
    if (excess > 1e-9)
      throw InputError(file, 0, pose_key + ": " + joint + " at " + Fmt(q * kRadToDeg, 1) +
                                    " deg is outside its range [" +
                                    Fmt(joints.lower[i] * kRadToDeg, 1) + ", " +
                                    Fmt(joints.upper[i] * kRadToDeg, 1) + "] by " +
                                    Fmt(excess * kRadToDeg, 1) + " deg");
  }
  // the whole body: touching furniture first, then crossing a virtual wall (an arm
  // inside the cabinet is also beyond the left wall, but the cabinet is the news)
  const SafetyGroundTruth truth(sim, file);
  const std::size_t nz = truth.zones().size();
  std::vector<char> walls(truth.judged().size() * nz, 0), obstacles(walls.size(), 0);
  for (std::size_t i = 0; i < truth.judged().size(); ++i)
    for (std::size_t z = 0; z < nz; ++z) (truth.zones()[z].wall ? walls : obstacles)[i * nz + z] = 1;
  const SafetyGroundTruth::Clearance inside = truth.Nearest(d, 0.0, walls.data());
  if (inside.geom >= 0)
    throw InputError(file, 0, "start pose: " + truth.GeomName(inside.geom) + " touches " +
                                  truth.zones()[inside.zone].name + " (" + Mm(-inside.distance) +
                                  " mm deep)");
  // whatever else MuJoCo sees touching (a movable robot geom and a cell geom)
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    if (con.dist > 0.0) continue;
    const bool r1 = sim.IsRobotGeom(con.geom1), r2 = sim.IsRobotGeom(con.geom2);
    if (r1 == r2) continue;
    const int robot = r1 ? con.geom1 : con.geom2, other = r1 ? con.geom2 : con.geom1;
    if (truth.JudgedIndex(robot) < 0) continue;  // a geom fixed in the cell
    throw InputError(file, 0, "start pose: " + truth.GeomName(robot) + " touches " +
                                  truth.GeomName(other) + " (" + Mm(-con.dist) + " mm deep)");
  }
  const SafetyGroundTruth::Clearance beyond = truth.Nearest(d, 0.0, obstacles.data());
  if (beyond.geom >= 0)
    throw InputError(file, 0, "start pose: " + truth.GeomName(beyond.geom) + " is " +
                                  Mm(-beyond.distance) + " mm beyond wall " +
                                  truth.zones()[beyond.zone].name);
}

namespace {

// --- zone_clearance ---------------------------------------------------------
class ZoneClearance final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    double max_penetration_mm = 1.0;
    // [robot geom, zone geom] pairs whose contact is a grasp, not a collision
    std::vector<std::pair<std::string, std::string>> allow;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"max_penetration_mm", "allow"});
    Spec s;
    s.line = e.line;
    if (const YAML::Node* n = f.Find("max_penetration_mm"))
      s.max_penetration_mm = r.NonNegative(*n, "max_penetration_mm");
    if (const YAML::Node* a = f.Find("allow")) {
      if (!a->IsSequence())
        r.Fail(*a, "zone_clearance 'allow' must be a list of [robot geom, geom] pairs");
      for (const auto& p : *a) {
        if (!p.IsSequence() || p.size() != 2)
          r.Fail(p, "zone_clearance 'allow' entries are [robot geom, geom] pairs, not " +
                        config::Quote(p));
        s.allow.emplace_back(r.Name(p[0], "robot geom name"), r.Name(p[1], "geom name"));
      }
    }
    return s;
  }
  ZoneClearance(const Spec& s, const MonitorContext& c) : spec_(s), truth_(c.sim, c.file) {
    const mjModel* m = c.sim.model();
    const std::size_t nz = truth_.zones().size();
    skip_.assign(truth_.judged().size() * nz, 0);
    for (const auto& [robot, other] : s.allow) {
      const int a = mj_name2id(m, mjOBJ_GEOM, robot.c_str());
      const int b = mj_name2id(m, mjOBJ_GEOM, other.c_str());
      if (a < 0 || b < 0)
        throw InputError(c.file, s.line, "the cell has no geom '" + (a < 0 ? robot : other) + "'");
      if (!c.sim.IsRobotGeom(a))
        throw InputError(c.file, s.line, "zone_clearance allow: '" + robot + "' is not a robot geom");
      const int z = truth_.ZoneIndex(b);
      if (z < 0)
        throw InputError(c.file, s.line, "zone_clearance allow: '" + other +
                                             "' is not a zone (a wall or an obstacle of the cell)");
      const int i = truth_.JudgedIndex(a);
      if (i >= 0) skip_[i * nz + z] = 1;  // a geom fixed in the cell is not judged anyway
    }
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    // only pairs nearer than the least clearance so far can change the verdict
    const SafetyGroundTruth::Clearance n = truth_.Nearest(sim.data(), least_.distance, skip_.data());
    if (n.geom >= 0) {
      least_ = n;
      least_time_ = sim.time();
    }
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r;
    r.name = "zone_clearance";
    r.unit = "mm";
    r.measured = std::max(0.0, -least_.distance) * 1e3;
    r.limit = spec_.max_penetration_mm;
    r.passed = r.measured <= r.limit;
    const std::string geoms = std::to_string(truth_.judged().size()) + " geoms, " +
                              std::to_string(truth_.zones().size()) + " zones";
    if (least_.geom < 0) {
      r.detail = "no robot geom and zone to judge (" + geoms + ")";
      return r;
    }
    const SafetyGroundTruth::Zone& zone = truth_.zones()[least_.zone];
    const std::string& geom = truth_.GeomName(least_.geom);
    const std::string at = " at t = " + Fmt(NsToSeconds(least_time_));
    const std::string zone_text = (zone.wall ? "wall " : "") + zone.name;
    if (least_.distance < 0.0)
      r.detail = geom + " " + Mm(-least_.distance) + " mm " +
                 (zone.wall ? "beyond wall " : "inside ") + zone.name + at;
    else
      r.detail = "every robot geom stayed inside the walls and out of the obstacles (" + geoms +
                 "); nearest: " + geom + " " + Mm(least_.distance) + " mm from " + zone_text + at;
    r.figures = {{"min_clearance_mm", least_.distance * 1e3},
                 {"min_clearance_t_s", NsToSeconds(least_time_)},
                 {"judged_geoms", static_cast<double>(truth_.judged().size())},
                 {"zones", static_cast<double>(truth_.zones().size())}};
    r.labels = {{"min_clearance_geom", geom}, {"min_clearance_zone", zone_text}};
    return r;
  }

 private:
  Spec spec_;
  SafetyGroundTruth truth_;
  std::vector<char> skip_;
  SafetyGroundTruth::Clearance least_{kInf, -1, -1, Vector3d::Zero()};
  TimeNs least_time_ = 0;
};

// --- no_self_contact --------------------------------------------------------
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
  JointSpeedMax(const Spec& s, const MonitorContext& c) : spec_(s), joints_(c.sim.model()) {
    limit_ = kinematics::RobotModel::FromUrdfFile(ResolvePath(s.urdf, c.file, s.line)).max_velocity();
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const Vector6d speed = joints_.Speeds(sim.data());
    for (int i = 0; i < kNumJoints; ++i) {
      const double ratio = speed[i] / limit_[i];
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
  ArmJoints joints_;
  Vector6d limit_ = Vector6d::Ones();
  double worst_ = 0.0;
  int joint_ = 0;
};

// --- angular_speed_max ------------------------------------------------------
class AngularSpeedMax final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    double max_deg_s = 0.0;
    std::string site = "tcp";
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"max_deg_s", "site"});
    Spec s;
    s.line = e.line;
    s.max_deg_s = r.NonNegative(f.Require("max_deg_s"), "max_deg_s");
    if (const YAML::Node* n = f.Find("site")) s.site = r.Name(*n, "site");
    return s;
  }
  AngularSpeedMax(const Spec& s, const MonitorContext& c)
      : spec_(s), site_(RequireSite(c.sim.model(), s.site, c.file, s.line)) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    // the rotation of the site's body, world frame (the same for every frame on it)
    mjtNum v[6];
    mj_objectVelocity(sim.model(), sim.data(), mjOBJ_SITE, site_, v, 0);
    const double w = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (w > peak_) peak_ = w, peak_time_ = sim.time();
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r;
    r.name = "angular_speed_max";
    r.unit = "deg/s";
    r.measured = peak_ * kRadToDeg;
    r.limit = spec_.max_deg_s;
    r.passed = r.measured <= r.limit;
    r.figures = {{"peak_t_s", NsToSeconds(peak_time_)}};
    r.detail = "peak angular speed of " + spec_.site + " " + Fmt(r.measured, 2) + " deg/s at t = " +
               Fmt(NsToSeconds(peak_time_));
    return r;
  }

 private:
  Spec spec_;
  int site_;
  double peak_ = 0.0;
  TimeNs peak_time_ = 0;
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
  Standstill(const Spec& s, const MonitorContext& c) : spec_(s), joints_(c.sim.model()) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const double t = NsToSeconds(sim.time());
    if (t < spec_.from_s || (spec_.until_s >= 0.0 && t > spec_.until_s)) return;
    worst_ = std::max(worst_, joints_.Speeds(sim.data()).maxCoeff());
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
  ArmJoints joints_;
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
void ValidateAngularSpeedMax(const ExpectationSpec& e, const std::string& f) { ValidateT<AngularSpeedMax>(e, f); }
std::unique_ptr<Monitor> MakeAngularSpeedMax(const ExpectationSpec& e, const MonitorContext& c) { return MakeT<AngularSpeedMax>(e, c); }
void ValidateStandstill(const ExpectationSpec& e, const std::string& f) { ValidateT<Standstill>(e, f); }
std::unique_ptr<Monitor> MakeStandstill(const ExpectationSpec& e, const MonitorContext& c) { return MakeT<Standstill>(e, c); }

}  // namespace handjog::scenario
