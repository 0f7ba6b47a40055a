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
#include "scenario/expectation_kinds.h"
#include "scenario/monitor_util.h"

namespace handjog::scenario {
namespace {

using internal::Fmt;
using internal::kInf;
using internal::kRadToDeg;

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

}  // namespace

SafetyGroundTruth::SafetyGroundTruth(const backend::SimBackend& sim, const std::string& file)
    : model_(sim.model()), cell_(sim) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  names_.reserve(m->ngeom);
  for (int g = 0; g < m->ngeom; ++g) {
    const char* n = mj_id2name(m, mjOBJ_GEOM, g);
    names_.push_back(n ? n : "geom " + std::to_string(g));
  }
  // the walls first, then every other collidable geom that is not the robot's
  for (const CellGroundTruth::Wall& w : cell_.walls()) {
    Zone z;
    z.name = w.name;
    z.geom = w.geom;
    z.wall = true;
    z.shape.type = GeomType::kPlane;
    z.shape.pos = w.point;
    z.shape.rot = Mat(d->geom_xmat + 9 * w.geom);
    zones_.push_back(z);
  }
  num_walls_ = static_cast<int>(zones_.size());
  for (int g = 0; g < m->ngeom; ++g) {
    const bool collides = m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
    if (!collides || cell_.IsWallGeom(g)) continue;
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
  const mjData* d = sim.data();
  // joints first: inside their MJCF ranges (1e-9 rad: a pose written in degrees
  // at a limit rounds within it)
  const CellGroundTruth cell(sim);
  for (int i = 0; i < kNumJoints; ++i) {
    const CellGroundTruth::Joint& j = cell.joints()[i];
    const double q = d->qpos[j.qpos];
    const std::string joint = "joint " + std::to_string(i + 1);
    if (!std::isfinite(q))
      throw InputError(file, 0, pose_key + ": " + joint + " is not a finite angle");
    const double excess = std::max(q - j.upper, j.lower - q);
    if (excess > 1e-9)
      throw InputError(file, 0, pose_key + ": " + joint + " at " + Fmt(q * kRadToDeg, 1) +
                                    " deg is outside its range [" +
                                    Fmt(j.lower * kRadToDeg, 1) + ", " +
                                    Fmt(j.upper * kRadToDeg, 1) + "] by " +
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

namespace internal {
namespace {

class ZoneClearance final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    double max_penetration_mm = 1.0;
    // [robot geom, zone geom] pairs whose contact is a grasp, not a collision
    GeomPairs allow;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"max_penetration_mm", "allow"});
    Spec s;
    s.line = e.line;
    if (const YAML::Node* n = f.Find("max_penetration_mm"))
      s.max_penetration_mm = r.NonNegative(*n, "max_penetration_mm");
    s.allow = ReadAllowPairs(r, f, "zone_clearance");
    return s;
  }
  ZoneClearance(const Spec& s, const MonitorContext& c) : spec_(s), truth_(c.sim, c.file) {
    const std::size_t nz = truth_.zones().size();
    skip_.assign(truth_.judged().size() * nz, 0);
    for (const auto& pair : s.allow) {
      const auto [a, b] = ResolveAllowPair(c, s.line, "zone_clearance", pair);
      const int z = truth_.ZoneIndex(b);
      if (z < 0)
        throw InputError(c.file, s.line, "zone_clearance allow: '" + pair.second +
                                             "' is not a zone (a wall or an obstacle of the cell)");
      const int i = truth_.JudgedIndex(a);
      if (i >= 0) skip_[i * nz + z] = 1;  // a geom fixed in the cell is not judged anyway
    }
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    // only pairs nearer than the least clearance so far can change the verdict
    const double limit = -spec_.max_penetration_mm * 1e-3;   // m, signed distance
    const bool failed_before = least_.distance < limit;
    const SafetyGroundTruth::Clearance n = truth_.Nearest(sim.data(), least_.distance, skip_.data());
    if (n.geom >= 0) {
      least_ = n;
      least_time_ = sim.time();
    }
    // failing now: deeper than the limit at this step. Before the first failure the
    // pruned query above answers it (nothing nearer than a least clearance within the
    // limit means nothing beyond it); after, one more query bounded by the limit does.
    if (!failed_before)
      Judge(sim.time(), n.geom >= 0 && n.distance < limit);
    else
      Judge(sim.time(), truth_.Nearest(sim.data(), limit, skip_.data()).geom >= 0);
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    // the measured figure is the deepest penetration
    ExpectationResult r = Result("zone_clearance", "mm", std::max(0.0, -least_.distance) * 1e3,
                                 spec_.max_penetration_mm);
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

}  // namespace
}  // namespace internal

constinit const MonitorFactory kZoneClearanceMonitor =
    internal::FactoryOf<internal::ZoneClearance>();

}  // namespace handjog::scenario
