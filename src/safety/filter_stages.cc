#include "safety/filter_stages.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "core/errors.h"

namespace handjog::safety {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// m/s: slack on the per-link speed bounds (rounding, the Jacobian's change in a cycle)
constexpr double kSpeedBoundSlack = 1e-3;
// standstill: joint speeds under 1e-4 rad/s (issue 5's definition)
constexpr double kStandstillRadps = 1e-4;
// a crossing reversed within this many cycles means the motion turns at the
// singularity (the reach boundary): the band then acts as a limit
constexpr long kTurnaroundCycles = 125;
// m/s: approach speeds this small are rounding, not motion (after a projection)
constexpr double kApproachTolerance = 1e-9;
// The TCP speed cap is approached, never stepped onto: per cycle the commanded TCP
// speed may rise by at most this fraction of what is left below the cap. The axis
// drives follow a velocity step with a lag of about half a cycle and then recover
// the position they lost, so a command that ramps at a TCP acceleration a and stops
// rising at the cap overshoots it by roughly a * dt / 2 (measured on the twin: 20
// mm/s per cycle gave 256.7 mm/s against 250). Halving the headroom each cycle makes
// the last steps before the cap small (250 - s halves: 2 mm/s below the cap the step
// is 1 mm/s) while leaving starts from rest untouched (the joint acceleration bound
// is far tighter there).
constexpr double kCapApproach = 0.5;
// A turnaround at a singular band stops this far outside the band (rad, 0.5 deg):
// the drives' standstill tracking error (~1e-5 rad) must not leave the joint
// resting on the band's edge, i.e. numerically inside it.
constexpr double kBandStopMargin = 0.5 * M_PI / 180.0;
// A tool shape's constraint is met by a TCP translation only while a unit
// translation along the normal still moves its point at least this much outward
// (1 away from singularities; the damping shrinks it near one).
constexpr double kMinTranslationGain = 0.2;
// m: a point this close to a joint's axis turns with it but does not move
constexpr double kOnAxisTolerance = 1e-9;
// Points of a shape within this of its deepest point toward a wall or box (the other
// end of a capsule along it, the other corners of a box face parallel to it) get a
// constraint of their own, at most kMaxTiePoints of them: a rotation about the
// deepest point would otherwise bring them in unchecked for a cycle.
constexpr double kTie = 0.005;
constexpr int kMaxTiePoints = 3;
// sweeps of the zone projection over the constraints (each meets one, a later one
// may undo a little of it)
constexpr int kProjectionPasses = 3;
// m: the skin of the constraint build's pair lists (FilterScratch::Cull): a pair
// farther than its reach plus this at a full build is left asleep until the arm's
// motion and the reach's growth since add up to it
constexpr double kCullSkin = 0.01;
// m: the motion bound's allowance for rounding (the shapes' placement, the frames)
constexpr double kCullRounding = 1e-9;

// Largest speed (rad/s, >= 0) from which a joint braking by accel * dt per cycle stops
// within `room` (rad): it travels about v^2 / (2 accel) + v dt / 2 while braking.
double BrakingSpeed(double room, double accel, double dt) noexcept {
  if (!(room > 0.0)) return 0.0;
  const double h = 0.5 * accel * dt;
  return std::sqrt(2.0 * accel * room + h * h) - h;
}

int Sign(double v) noexcept { return v > 1e-9 ? 1 : (v < -1e-9 ? -1 : 0); }

Vector3d ShapeCentre(const Shape& s) noexcept {
  return s.kind == ShapeKind::kCapsule ? Vector3d(0.5 * (s.a + s.b)) : s.center;
}

// The joint velocities of unit TCP translations along base x, y, z with the tool's
// orientation kept (damped least squares; joints crossing a singular band held).
Eigen::Matrix<double, 6, 3> TranslationColumns(const FilterModel& m, const FilterState& s,
                                               const Matrix6d& jac, double lambda,
                                               const kinematics::DampedSolver& dls) noexcept {
  // a joint inside its singular band keeps the crossing speed: it takes no part
  Matrix6d free = jac;
  for (int k = 0; k < kNumJoints; ++k)
    if (s.cross_dir[k] != 0) free.col(k).setZero();
  // damped like the DLS stage, never less than the crossing stage's damping when
  // a column is gone (the rest of the arm may then be singular)
  const bool crossing = free != jac;
  const double damping = crossing ? std::max(lambda, m.config.singularity_lambda) : lambda;
  // the three unit translations over one factorisation
  Eigen::Matrix<double, 6, 3> unit = Eigen::Matrix<double, 6, 3>::Zero();
  unit.topRows<3>().setIdentity();
  // no joint held: the matrix the twist's DLS factored, when that was this one
  if (!crossing && dls.FactoredFor(jac, damping)) return dls.Solve(unit);
  return kinematics::DampedLeastSquares(free, unit, damping);
}

// The zone constraint of shape k at point p (base frame) along the zone normal:
// through the wall's gradient rows for the shape's link when `rows` is given (a
// wall), else through the point's own gradient (a box's face or axis).
void AddZoneConstraint(const FilterModel& m, FilterScratch* x, int k, const Vector3d& p,
                       const Vector3d& normal, double distance,
                       const kinematics::PlaneGradient* rows) noexcept {
  const Shape& s = m.config.shapes[static_cast<std::size_t>(k)];
  const double allowed = RampedApproachSpeed(distance, m.config.wall_stop, m.config.wall_margin,
                                             m.config.cartesian_speed, m.period_s);
  x->constraints.Add(rows != nullptr ? rows->At(p) : kinematics::PointGradient(x->screws, s.link, p, normal),
                     allowed, false, m.shape_tool[static_cast<std::size_t>(k)], normal);
}

}  // namespace

FilterModel MakeFilterModel(const kinematics::RobotModel& robot, const SafetyConfig& config,
                            double period_s) {
  const std::string& from = config.origin;
  if (!(period_s > 0.0))
    throw InputError("period_s: the control period must be positive, not " + std::to_string(period_s) + " s");
  if (config.shapes.size() > kMaxShapes)
    throw InputError(from, 0, "geometry.shapes: " + std::to_string(config.shapes.size()) +
                                  " shapes, at most " + std::to_string(kMaxShapes));
  if (config.walls.size() + config.boxes.size() > kMaxZones)
    throw InputError(from, 0, "walls and zones.boxes: " +
                                  std::to_string(config.walls.size() + config.boxes.size()) +
                                  " together, at most " + std::to_string(kMaxZones));
  FilterModel m;
  m.robot = robot;
  m.config = config;
  m.period_s = period_s;
  m.joint_speed_limit = robot.max_velocity() * config.joint_speed_scale;
  // the commanded caps leave the drives' tracking its headroom under the real ones
  m.linear_cap = config.cartesian_speed * (1.0 - config.tracking_headroom);
  m.angular_cap = config.angular_speed * (1.0 - config.tracking_headroom);
  for (const CrossingJoint& c : config.crossings) {
    const std::string where = "singularity.crossing.joints: joint " + std::to_string(c.joint + 1);
    if (c.joint < 0 || c.joint >= kNumJoints)
      throw InputError(from, c.line, where + " is not a joint of the arm (1..6)");
    if (!(c.band > 0.0) || !(c.speed > 0.0))
      throw InputError(from, c.line, where + ": band_deg and speed_radps must be positive");
    if (c.speed > m.joint_speed_limit[c.joint])
      throw InputError(from, c.line, where + ": speed_radps " + std::to_string(c.speed) +
                                         " exceeds the joint's speed limit " +
                                         std::to_string(m.joint_speed_limit[c.joint]) + " rad/s");
  }
  // shapes rigid with the tool: on link 6, or centred on every later joint's axis
  // (link 5's, about the wrist centre), checked at q = 0 (rotating a joint moves the
  // later axes and a point on its own axis alike, so the relation holds at every q)
  kinematics::ChainFrames home;
  kinematics::ComputeFrames(robot, Vector6d::Zero(), &home);
  int zone_shapes = 0;
  for (std::size_t k = 0; k < config.shapes.size(); ++k) {
    const Shape& s = config.shapes[k];
    if (s.zones) ++zone_shapes;
    for (std::size_t j = k + 1; j < config.shapes.size(); ++j)
      if (std::abs(config.shapes[j].link - s.link) >= 2)
        m.self_pairs.push_back({static_cast<int>(k), static_cast<int>(j)});
    if (s.link < 0) continue;
    const Vector3d p = home.joint[s.link] * ShapeCentre(s);
    bool rigid = true;
    for (int j = s.link + 1; j < kNumJoints; ++j) {
      const Vector3d axis = home.joint[j].linear() * robot.joints()[j].axis;
      const Vector3d off = p - home.joint[j].translation();
      if (off.cross(axis).norm() > kOnAxisTolerance) rigid = false;
    }
    m.shape_tool[k] = rigid;
  }
  // the self pairs grouped by their pair of links (stable: within a group, the order
  // of the shapes)
  auto links_of = [&](const std::array<int, 2>& p) {
    const int a = config.shapes[static_cast<std::size_t>(p[0])].link;
    const int b = config.shapes[static_cast<std::size_t>(p[1])].link;
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  std::stable_sort(m.self_pairs.begin(), m.self_pairs.end(),
                   [&](const auto& p, const auto& q) { return links_of(p) < links_of(q); });
  for (std::size_t i = 0; i < m.self_pairs.size(); ++i) {
    const auto [a, b] = links_of(m.self_pairs[i]);
    if (m.self_runs.empty() || m.self_runs.back().link_a != a || m.self_runs.back().link_b != b)
      m.self_runs.push_back({static_cast<int>(i), static_cast<int>(i), a, b});
    m.self_runs.back().end = static_cast<int>(i) + 1;
  }
  // each link's bounding sphere (link frame): about the mean of its shapes' centres
  m.link_centre.fill(Vector3d::Zero());
  for (int link = -1; link < kNumJoints; ++link) {
    const auto l = static_cast<std::size_t>(link + 1);
    int count = 0;
    for (const Shape& s : config.shapes)
      if (s.link == link) {
        m.link_centre[l] += ShapeCentre(s);
        ++count;
      }
    if (count == 0) continue;
    m.link_centre[l] /= count;
    for (const Shape& s : config.shapes)
      if (s.link == link)
        m.link_radius[l] = std::max(m.link_radius[l],
                                    (ShapeCentre(s) - m.link_centre[l]).norm() + BoundingRadius(s));
  }
  // the levers: joint i's origin lies on its axis, and from one joint's origin to the
  // next is a fixed offset (the next joint's origin translation) at every pose
  for (int link = 0; link < kNumJoints; ++link) {
    const auto l = static_cast<std::size_t>(link + 1);
    double reach = m.link_centre[l].norm() + m.link_radius[l];
    for (int i = link; i >= 0; --i) {
      m.lever[l][static_cast<std::size_t>(i)] = reach;
      reach += robot.joints()[static_cast<std::size_t>(i)].origin.translation().norm();
    }
  }
  if (m.self_runs.size() > kMaxSelfRuns || m.self_pairs.size() > kMaxSelfPairs)
    throw InputError(from, 0, "geometry.shapes: more self-collision pairs than the filter holds");
  // room for every pair's constraint and a zone pair's tie points
  m.constraint_capacity =
      static_cast<std::size_t>(zone_shapes) * (config.walls.size() + config.boxes.size()) *
          (1 + kMaxTiePoints) +
      m.self_pairs.size();
  return m;
}

void Constraints::Reserve(std::size_t capacity) {
  c.assign(capacity, JointConstraint{});
  self.assign(capacity, 0);
  tool.assign(capacity, 0);
  normal.assign(capacity, Vector3d::Zero());
  n = 0;
}

void Constraints::Add(const Vector6d& g, double allowed, bool is_self, bool is_tool,
                      const Vector3d& n_unit) noexcept {
  HANDJOG_CHECK(n < static_cast<int>(c.size()), "more constraints than the filter made room for");
  const auto i = static_cast<std::size_t>(n);
  c[i].g = g;
  c[i].allowed = allowed;
  self[i] = is_self;
  tool[i] = is_tool;
  normal[i] = n_unit;
  ++n;
}

void ResetState(const FilterModel& m, const RobotState& robot, FilterState* s,
                FilterScratch* x) noexcept {
  *s = FilterState{};
  // start inside the range even if the robot reports a pose just outside it
  s->q_ref = robot.position.cwiseMax(m.robot.lower()).cwiseMin(m.robot.upper());
  s->gripper_ref = robot.gripper;
  kinematics::ComputeFrames(m.robot, s->q_ref, &x->frames);
  UpdateHolding(m, x->frames, s);  // a robot that starts closed around the object holds it
  BuildConstraints(m, *s, x);
  x->prepared = false;   // (no Jacobian yet)
  x->dls.Clear();        // (nor a damping: the config may be another's)
}

void PrepareCycle(const FilterModel& m, const FilterState& s, FilterScratch* x) noexcept {
  // the inputs of the last cycle again: its frames, Jacobian and constraints hold
  FilterScratch::Key key;
  key.q_ref = s.q_ref;
  key.qd_prev = s.qd_prev;
  key.open = s.gripper_ref < kGripperClosedAt;
  key.holding = s.holding;
  if (x->prepared && key == x->prepared_for) return;
  // frames and the TCP Jacobian of the reference, once for every stage of the cycle
  kinematics::ComputeFrames(m.robot, s.q_ref, &x->frames);
  // (after an edit of x, or a reset, everything afresh)
  if (x->prepared)
    UpdateConstraints(m, s, x);
  else
    BuildConstraints(m, s, x);
  x->jac = kinematics::JacobianFromFrames(m.robot, x->frames);
  x->prepared_for = key;
  x->prepared = true;
}

namespace {

// The constraint build. full: every pair, recording which are awake (x->cull);
// otherwise only the pairs x->cull has awake, when the motion since that build cannot
// have brought another within reach (else a full build after all). Both ways run the
// same tests on a pair in the same order, so an awake pair gets exactly the
// constraints a full build gives it, and an asleep one would get none.
void Build(const FilterModel& m, const FilterState& s, FilterScratch* x, bool full) noexcept {
  x->constraints.n = 0;
  kinematics::ComputeScrews(m.robot, x->frames, &x->screws);
  FilterScratch::Cull& cull = x->cull;
  const bool open = s.gripper_ref < kGripperClosedAt;
  // A pair needs a constraint only if the ramp could bind it this cycle: no joint
  // moves faster than |qd_prev| + accel dt after this cycle's stages (the
  // acceleration bound, and later stages only slow), so no point of link k moves
  // faster than V_k = sum_i (|qd_prev_i| + accel dt) (|c_k - o_i| + r_k) over the
  // joints i before it (c_k, r_k: the link's bounding sphere, o_i: joint i's
  // origin); the ramp allows at least V at room V max(margin / cap, dt) past the
  // stop. Pairs farther apart (by their bounding spheres) than that are left out:
  // exactly the ones whose constraint could not bind.
  std::array<double, kNumJoints + 1> link_speed{};   // index link + 1 (0: the base)
  std::array<Vector3d, kNumJoints + 1> centre;        // the bounding spheres, base frame
  // how far any point of each link may have moved since the cull's reference
  std::array<double, kNumJoints + 1> moved{};
  centre[0] = m.link_centre[0];
  for (int k = 0; k < kNumJoints; ++k) {
    const auto l = static_cast<std::size_t>(k + 1);
    const Vector3d c = x->frames.joint[k] * m.link_centre[l];
    centre[l] = c;
    double v = kSpeedBoundSlack, d = kCullRounding;
    for (int i = 0; i <= k; ++i) {
      v += (std::abs(s.qd_prev[i]) + m.config.joint_accel * m.period_s) *
           ((c - x->frames.joint[i].translation()).norm() + m.link_radius[l]);
      d += std::abs(s.q_ref[i] - cull.q_ref[i]) * m.lever[l][static_cast<std::size_t>(i)];
    }
    link_speed[l] = v;
    moved[l] = d;
  }
  auto speed_of = [&](int link) { return link_speed[static_cast<std::size_t>(link + 1)]; };
  auto radius_of = [&](int link) { return m.link_radius[static_cast<std::size_t>(link + 1)]; };
  const double zone_time = std::max(m.config.wall_margin / m.config.cartesian_speed, m.period_s);
  const double self_time = std::max(m.config.self_margin / m.config.self_speed, m.period_s);
  auto zone_far = [&](int link) { return m.config.wall_stop + speed_of(link) * zone_time; };
  auto self_far = [&](const FilterModel::SelfRun& r) {
    return m.config.self_stop + (speed_of(r.link_a) + speed_of(r.link_b)) * self_time;
  };
  const std::size_t nw = m.config.walls.size(), nb = m.config.boxes.size();
  const std::size_t nruns = m.self_runs.size();
  // An asleep pair was farther than its reach plus the skin at the cull: it is still
  // out of reach while its link's motion since and the growth of the reach stay
  // within the skin (a self pair: both links' motions).
  if (!full) {
    full = !cull.valid || cull.open != open || cull.holding != s.holding;
    for (int link = -1; link < kNumJoints && !full; ++link) {
      const auto l = static_cast<std::size_t>(link + 1);
      full = moved[l] + zone_far(link) - cull.zone_far[l] > kCullSkin;
    }
    for (std::size_t r = 0; r < nruns && !full; ++r) {
      const FilterModel::SelfRun& run = m.self_runs[r];
      full = moved[static_cast<std::size_t>(run.link_a + 1)] + moved[static_cast<std::size_t>(run.link_b + 1)] +
                 self_far(run) - cull.self_far[r] > kCullSkin;
    }
  }
  const int ns = static_cast<int>(m.config.shapes.size());
  // the clearances add up in registers and are stored once at the end; the asleep
  // pairs count with their bound at the cull less the motion since
  double zone_clear = kInf, self_clear = kInf;
  if (full) {
    cull.valid = true;
    cull.q_ref = s.q_ref;
    cull.open = open;
    cull.holding = s.holding;
    for (int link = -1; link < kNumJoints; ++link) {
      const auto l = static_cast<std::size_t>(link + 1);
      cull.zone_far[l] = zone_far(link);
      cull.zone_floor[l] = kInf;
      moved[l] = 0.0;
    }
    for (std::size_t r = 0; r < nruns; ++r) {
      cull.self_far[r] = self_far(m.self_runs[r]);
      cull.run_floor[r] = kInf;
      cull.run_awake[r] = false;
    }
    std::fill_n(cull.zone_awake.begin(), ns, 0U);
    std::fill_n(cull.place.begin(), ns, false);
  } else {
    for (int link = -1; link < kNumJoints; ++link) {
      const auto l = static_cast<std::size_t>(link + 1);
      zone_clear = std::min(zone_clear, cull.zone_floor[l] - moved[l]);
    }
    for (std::size_t r = 0; r < nruns; ++r)
      self_clear = std::min(self_clear, cull.run_floor[r] - moved[static_cast<std::size_t>(m.self_runs[r].link_a + 1)] -
                                            moved[static_cast<std::size_t>(m.self_runs[r].link_b + 1)]);
  }
  // A full build sorts each pair by the value it counted in the clearance (a
  // bound, or the exact distance): within its reach plus the skin, awake.
  auto zone_seen = [&](int k, std::size_t z, double value, double far) {
    zone_clear = std::min(zone_clear, value);
    if (!full) return;
    const int link = m.config.shapes[static_cast<std::size_t>(k)].link;
    if (value <= far + kCullSkin) {
      cull.zone_awake[static_cast<std::size_t>(k)] |= 1U << z;
      cull.place[static_cast<std::size_t>(k)] = true;
    } else {
      double& floor = cull.zone_floor[static_cast<std::size_t>(link + 1)];
      floor = std::min(floor, value);
    }
  };
  for (int k = 0; k < ns; ++k) {
    if (!full && !cull.place[static_cast<std::size_t>(k)]) continue;
    const Shape& sh = m.config.shapes[static_cast<std::size_t>(k)];
    PlaceShape(sh, LinkFrame(x->frames, sh.link), &x->placed[static_cast<std::size_t>(k)]);
  }
  Vector3d tied[kMaxTiePoints];
  // the closest points constrained so far for the shape at hand (reset per shape)
  struct Built {
    Vector3d on_a, normal;
    double distance;
  };
  std::array<Built, kMaxZones> built;
  int num_built = 0;
  // the constraint at the closest point, and at the points tied with it (none when
  // the exact distance is out of reach like a bound: the tied points lie no closer)
  auto constrain = [&](int k, const Proximity& p, double distance, double far,
                       const kinematics::PlaneGradient* rows) {
    if (!m.config.zones_enabled || distance > far) return;
    // the same closest point and normal as a zone already constrained with no more
    // room (a finger over the table box, under the table guard plane): the same
    // points, the same gradients, and the ramp allows at least as much here, so
    // every one of these constraints holds when those do
    for (int i = 0; i < num_built; ++i) {
      const Built& b = built[static_cast<std::size_t>(i)];
      if (b.distance <= distance && b.on_a == p.on_a && b.normal == p.normal) return;
    }
    built[static_cast<std::size_t>(num_built++)] = {p.on_a, p.normal, distance};
    AddZoneConstraint(m, x, k, p.on_a, p.normal, distance, rows);
    const PlacedShape& ps = x->placed[static_cast<std::size_t>(k)];
    const int n = TiedPlanePoints(ps, p.normal, p.on_a, kTie, tied);
    for (int i = 0; i < n; ++i)
      AddZoneConstraint(m, x, k, tied[i], p.normal, distance + p.normal.dot(tied[i] - p.on_a), rows);
  };
  // The same test first for a link's bounding sphere (it holds all of its shapes):
  // a link whose sphere is out of reach of a zone leaves every one of its shapes
  // out, and the sphere's distance is the clearance they count with. Most pairs end
  // there, one test per link and zone instead of one per shape. (An update makes
  // them for the zones some awake pair of the link needs.)
  std::array<std::array<double, kMaxZones>, kNumJoints + 1> link_zone;   // m, the sphere's bound
  std::array<std::uint32_t, kNumJoints + 1> link_zones{};
  if (full) {
    link_zones.fill(~0U);
  } else {
    for (int k = 0; k < ns; ++k)
      link_zones[static_cast<std::size_t>(m.config.shapes[static_cast<std::size_t>(k)].link + 1)] |=
          cull.zone_awake[static_cast<std::size_t>(k)];
  }
  std::fill_n(x->wall_rows_link.begin(), nw, -2);
  for (int link = -1; link < kNumJoints; ++link) {
    const auto l = static_cast<std::size_t>(link + 1);
    if (link_zones[l] == 0) continue;
    const Vector3d& c = centre[l];
    for (std::size_t w = 0; w < nw; ++w)
      if (link_zones[l] >> w & 1U)
        link_zone[l][w] = m.config.walls[w].normal.dot(c - m.config.walls[w].point) - radius_of(link);
    for (std::size_t b = 0; b < nb; ++b) {
      if (!(link_zones[l] >> (nw + b) & 1U)) continue;
      Vector3d unused;
      link_zone[l][nw + b] = PointBoxDistance(m.config.boxes[b].min, m.config.boxes[b].max, c, &unused) -
                             radius_of(link) - m.config.box_clearance;
    }
  }
  for (int k = 0; k < ns; ++k) {
    const Shape& sh = m.config.shapes[static_cast<std::size_t>(k)];
    if (!sh.zones) continue;
    const std::uint32_t awake = full ? ~0U : cull.zone_awake[static_cast<std::size_t>(k)];
    if (awake == 0) continue;
    const PlacedShape& ps = x->placed[static_cast<std::size_t>(k)];
    const double far = zone_far(sh.link);
    const std::array<double, kMaxZones>& sphere = link_zone[static_cast<std::size_t>(sh.link + 1)];
    num_built = 0;
    for (std::size_t wi = 0; wi < nw; ++wi) {
      if (!(awake >> wi & 1U)) continue;
      if (sphere[wi] > far) {
        zone_seen(k, wi, sphere[wi], far);
        continue;
      }
      const Wall& w = m.config.walls[wi];
      const double bound = BoundPlane(ps, w.point, w.normal);
      if (bound > far) {
        zone_seen(k, wi, bound, far);
        continue;
      }
      const Proximity p = ShapePlane(ps, w.point, w.normal);
      zone_seen(k, wi, p.distance, far);
      if (p.distance > far) continue;
      // the wall's gradient rows for this link, made at its first shape in reach
      if (x->wall_rows_link[wi] != sh.link) {
        kinematics::ComputePlaneGradient(x->screws, sh.link, w.normal, &x->wall_rows[wi]);
        x->wall_rows_link[wi] = sh.link;
      }
      constrain(k, p, p.distance, far, &x->wall_rows[wi]);
    }
    // an object to be gripped: the open gripper may enclose it (GripRole)
    for (std::size_t bi = 0; bi < nb; ++bi) {
      if (!(awake >> (nw + bi) & 1U)) continue;
      const KeepOutBox& b = m.config.boxes[bi];
      if (ExemptFromBox(sh, b, open, s.holding[bi])) continue;
      // (the sphere's bound takes the largest clearance a shape keeps, box_clearance)
      if (sphere[nw + bi] > far) {
        zone_seen(k, nw + bi, sphere[nw + bi], far);
        continue;
      }
      const double clearance = BoxClearanceOf(sh, b, m.config.box_clearance);
      const double bound = BoundAabb(ps, b.min, b.max) - clearance;
      if (bound > far) {
        zone_seen(k, nw + bi, bound, far);
        continue;
      }
      const Proximity p = ShapeAabb(ps, b.min, b.max);
      zone_seen(k, nw + bi, p.distance - clearance, far);
      constrain(k, p, p.distance - clearance, far, nullptr);
    }
  }
  // per run of one pair of links (two or more apart): their spheres first, as for
  // the zones, one test for every pair of shapes on them
  for (std::size_t r = 0; r < nruns; ++r) {
    if (!full && !cull.run_awake[r]) continue;
    const FilterModel::SelfRun& run = m.self_runs[r];
    const int la = run.link_a, lb = run.link_b;
    const double far = self_far(run);
    const double spheres = (centre[static_cast<std::size_t>(la + 1)] - centre[static_cast<std::size_t>(lb + 1)]).norm() -
                           radius_of(la) - radius_of(lb);
    if (spheres > far) {
      self_clear = std::min(self_clear, spheres);
      if (!full) continue;
      // within the skin: every pair of the run awake (their shapes placed)
      const bool awake = spheres <= far + kCullSkin;
      cull.run_awake[r] = awake;
      if (!awake) cull.run_floor[r] = spheres;
      for (int i = run.first; i < run.end; ++i) {
        const std::array<int, 2>& pair = m.self_pairs[static_cast<std::size_t>(i)];
        cull.self_awake[static_cast<std::size_t>(i)] = awake;
        if (!awake) continue;
        cull.place[static_cast<std::size_t>(pair[0])] = true;
        cull.place[static_cast<std::size_t>(pair[1])] = true;
      }
      continue;
    }
    for (int i = run.first; i < run.end; ++i) {
      if (!full && !cull.self_awake[static_cast<std::size_t>(i)]) continue;
      const std::array<int, 2>& pair = m.self_pairs[static_cast<std::size_t>(i)];
      const PlacedShape& a = x->placed[static_cast<std::size_t>(pair[0])];
      const PlacedShape& b = x->placed[static_cast<std::size_t>(pair[1])];
      const int sa = m.config.shapes[static_cast<std::size_t>(pair[0])].link;
      const int sb = m.config.shapes[static_cast<std::size_t>(pair[1])].link;
      const double bound = BoundShape(a, b);
      const Proximity p = bound > far ? Proximity{} : ShapeShape(a, b);
      const double value = bound > far ? bound : p.distance;
      self_clear = std::min(self_clear, value);
      if (full) {
        const bool awake = value <= far + kCullSkin;
        cull.self_awake[static_cast<std::size_t>(i)] = awake;
        if (awake) {
          cull.run_awake[r] = true;
          cull.place[static_cast<std::size_t>(pair[0])] = true;
          cull.place[static_cast<std::size_t>(pair[1])] = true;
        } else {
          cull.run_floor[r] = std::min(cull.run_floor[r], value);
        }
      }
      if (bound > far || !m.config.self_collision_enabled || p.distance > far) continue;
      const double allowed = RampedApproachSpeed(p.distance, m.config.self_stop, m.config.self_margin,
                                                 m.config.self_speed, m.period_s);
      x->constraints.Add(kinematics::PointGradient(x->screws, sa, p.on_a, p.normal) -
                             kinematics::PointGradient(x->screws, sb, p.on_b, p.normal),
                         allowed, true, false, p.normal);
    }
  }
  x->zone_clearance = zone_clear;
  x->self_clearance = self_clear;
}

}  // namespace

void BuildConstraints(const FilterModel& m, const FilterState& s, FilterScratch* x) noexcept {
  Build(m, s, x, true);
}

void UpdateConstraints(const FilterModel& m, const FilterState& s, FilterScratch* x) noexcept {
  Build(m, s, x, false);
}

double Damping(const SafetyConfig& c, double sigma) noexcept {
  if (!(sigma < c.singularity_sigma)) return 0.0;
  const double r = std::max(0.0, sigma) / c.singularity_sigma;
  return c.singularity_lambda * std::sqrt(1.0 - r * r);
}

Vector6d CapTwist(const FilterModel& m, const FilterScratch& x, const Vector6d& twist,
                  StepStatus* status) noexcept {
  Vector3d v = twist.head<3>();
  Vector3d w = twist.tail<3>();
  // Cartesian speed caps, direction kept
  const double vn = v.norm();
  if (vn > m.linear_cap) {
    v *= m.linear_cap / vn;
    status->Raise(SafetyCode::kScaledForSpeed);
  }
  const double wn = w.norm();
  if (wn > m.angular_cap) {
    w *= m.angular_cap / wn;
    status->Raise(SafetyCode::kScaledForSpeed);
  }
  // walls on the TCP: only the excess approach speed is removed
  const SafetyConfig& c = m.config;
  const Vector3d p = x.frames.tcp.translation();
  if (c.zones_enabled) {
    for (int pass = 0; pass < 2; ++pass) {
      for (const Wall& wall : c.walls) {
        if (LimitTowardWall(wall, p, c.wall_stop, c.wall_margin, c.cartesian_speed, m.period_s, &v)) {
          const bool halted = AllowedApproachSpeed(WallDistance(wall, p), c.wall_stop, c.wall_margin,
                                                   c.cartesian_speed, m.period_s) == 0.0;
          status->Raise(halted ? SafetyCode::kHaltWall : SafetyCode::kScaledForWall);
        }
      }
    }
  }
  Vector6d out;
  out << v, w;
  return out;
}

void CrossSingularities(const FilterModel& m, FilterState* s, const Matrix6d& jac,
                        const Vector6d& twist, double lambda, Vector6d* qd,
                        StepStatus* status) noexcept {
  const SafetyConfig& cfg = m.config;
  if (!cfg.crossing_enabled) return;
  Matrix6d rest = jac;
  Vector6d forced = Vector6d::Zero();
  bool any = false;
  for (const CrossingJoint& c : cfg.crossings) {
    const int k = c.joint;
    const double off = s->q_ref[k] - c.angle;
    const double v = (*qd)[k];
    if (std::abs(off) < c.band) {
      // inside the band: keep going at no less than the crossing speed until out
      if (s->cross_dir[k] == 0) {
        int dir = Sign(v);
        if (dir == 0) dir = Sign(s->qd_prev[k]);
        if (dir == 0 || s->blocked[k]) dir = off >= 0.0 ? 1 : -1;  // out the near side
        s->cross_dir[k] = dir;
      }
      const int dir = s->cross_dir[k];
      forced[k] = dir * std::max(c.speed, dir * v);
      rest.col(k).setZero();
      any = true;
      continue;
    }
    if (s->cross_dir[k] != 0) {  // just left the band
      s->last_exit_dir[k] = s->cross_dir[k];
      s->last_exit_cycle[k] = s->cycle;
      s->cross_dir[k] = 0;
    }
    const int into = off > 0.0 ? -Sign(v) : Sign(v);  // +1: heading into the band
    if (into > 0 && s->last_exit_dir[k] != 0 && Sign(v) == -s->last_exit_dir[k] &&
        s->cycle - s->last_exit_cycle[k] < kTurnaroundCycles)
      s->blocked[k] = true;
    if (into < 0) s->blocked[k] = false;
    if (s->blocked[k] && into > 0) {
      // the motion turns here: stop short of the band like at a joint limit, braking
      // at half the acceleration bound a (so that bound never has to undo the stop:
      // v = sqrt(2 (a / 2) room) stops within room) and never crossing the stop in
      // a cycle
      const double room = std::abs(off) - c.band - kBandStopMargin;
      const double allowed =
          room > 0.0 ? std::min({m.joint_speed_limit[k], room / m.period_s,
                                 std::sqrt(cfg.joint_accel * room)})
                     : 0.0;
      if (std::abs(v) > allowed) {
        (*qd)[k] = std::copysign(allowed, v);
        status->Raise(SafetyCode::kScaledForSingularity);
      }
    }
  }
  if (!any) return;
  // the other joints keep the requested twist as well as they can
  const Vector6d residual = twist - jac * forced;
  *qd = kinematics::DampedLeastSquares(rest, residual, std::max(lambda, cfg.singularity_lambda)) +
        forced;
  status->Raise(SafetyCode::kCrossingSingularity);
}

void ProjectZones(const FilterModel& m, const FilterState& s, const FilterScratch& x,
                  double lambda, Vector6d* qd, StepStatus* status) noexcept {
  const Constraints& cs = x.constraints;
  // the translation columns only once a tool shape needs them
  Eigen::Matrix<double, 6, 3> shift = Eigen::Matrix<double, 6, 3>::Zero();
  bool have_shift = false;
  auto direction = [&](int i) -> Vector6d {
    const auto k = static_cast<std::size_t>(i);
    const JointConstraint& c = cs.c[k];
    // a tool shape: the joint velocity of a unit TCP translation along the normal,
    // scaled so that one unit of it removes one unit of approach (g.u = 1 away from
    // singularities, where the damped translation still moves the point outward)
    if (cs.tool[k]) {
      if (!have_shift) {
        shift = TranslationColumns(m, s, x.jac, lambda, x.dls);
        have_shift = true;
      }
      const Vector6d u = shift * cs.normal[k];
      const double gu = c.g.dot(u);
      if (gu > kMinTranslationGain) return u / gu;
    }
    // anything else, or a tool point the damped translation barely moves: the least
    // change of qd
    return c.g / c.g.squaredNorm();
  };
  auto corrected = [&](int i) {
    status->Raise(cs.self[static_cast<std::size_t>(i)] ? SafetyCode::kScaledForCollision
                                                       : SafetyCode::kScaledForWall);
  };
  ProjectOntoConstraints(cs.c.data(), cs.n, kProjectionPasses, qd, direction, corrected);
}

void LimitJointSpeeds(const FilterModel& m, Vector6d* qd, StepStatus* status) noexcept {
  // one common factor keeps the direction of motion
  const double scale = CommonSpeedScale(*qd, m.joint_speed_limit);
  if (scale < 1.0) {
    *qd *= scale;
    status->Raise(SafetyCode::kScaledForSpeed);
  }
}

void LimitJointPositions(const FilterModel& m, const FilterState& s, Vector6d* qd,
                         StepStatus* status) noexcept {
  // Without the braking bound the ramp asks for cap^2 / margin (122 rad/s^2 for
  // joint 1), the acceleration stage refuses it, and the reference hits the stop
  // band's clamp at full speed: the fuzz found joint 1 overshooting its range by
  // 1.1 deg that way (seed 1, run 715).
  const SafetyConfig& c = m.config;
  for (int i = 0; i < kNumJoints; ++i) {
    const double v = (*qd)[i];
    if (v == 0.0) continue;
    const double room = v > 0.0 ? m.robot.upper()[i] - s.q_ref[i] : s.q_ref[i] - m.robot.lower()[i];
    double allowed = std::min(AllowedJointApproach(room, c.joint_stop, c.joint_margin,
                                                   m.joint_speed_limit[i], m.period_s),
                              BrakingSpeed(room - c.joint_stop, c.joint_accel, m.period_s));
    // the braking ramp only tends to zero at the stop: below standstill speed the
    // joint has arrived, and says so (halt, not scaled)
    if (allowed < kStandstillRadps) allowed = 0.0;
    if (std::abs(v) > allowed) {
      (*qd)[i] = std::copysign(allowed, v);
      status->Raise(allowed == 0.0 ? SafetyCode::kHaltJointLimit : SafetyCode::kScaledForJointLimit);
    }
  }
}

void LimitJointAcceleration(const FilterModel& m, const FilterState& s, Vector6d* qd,
                            StepStatus* status) noexcept {
  if (LimitAcceleration(s.qd_prev, m.config.joint_accel, m.period_s, qd) < 1.0)
    status->Raise(SafetyCode::kScaledForAcceleration);
}

void RecheckCartesian(const FilterModel& m, const FilterState& s, const FilterScratch& x,
                      Vector6d* qd, StepStatus* status) noexcept {
  const Matrix6d& jac = x.jac;
  const SafetyConfig& config = m.config;
  const Constraints& cs = x.constraints;
  // what the joint motion really does at the TCP and the flange, after IK and joint
  // limits: v_flange = v_tcp + w x (p_flange - p_tcp)
  const Vector3d v = jac.topRows<3>() * *qd;
  const Vector3d w = jac.bottomRows<3>() * *qd;
  const Vector3d p = x.frames.tcp.translation();
  const Vector3d lever = x.frames.tool0.translation() - p;
  const Vector3d v_prev = jac.topRows<3>() * s.qd_prev;
  const Vector3d w_prev = jac.bottomRows<3>() * s.qd_prev;
  // each cap approached by halving the headroom left by last cycle's speed
  auto ramp = [](double prev, double cap) {
    return prev >= cap ? cap : prev + kCapApproach * (cap - prev);
  };
  double scale = 1.0;
  auto cap_at = [&](double speed, double prev, double cap) {
    const double now = ramp(prev, cap);
    if (speed > now) {
      scale = std::min(scale, now / speed);
      status->Raise(SafetyCode::kScaledForSpeed);
    }
  };
  cap_at(v.norm(), v_prev.norm(), m.linear_cap);
  cap_at((v + w.cross(lever)).norm(), (v_prev + w_prev.cross(lever)).norm(), m.linear_cap);
  cap_at(w.norm(), w_prev.norm(), m.angular_cap);
  const double speed_scale = scale;
  if (config.zones_enabled) {
    for (const Wall& wall : config.walls) {
      const double toward = -wall.normal.dot(v) * scale;
      if (toward <= 0.0) continue;
      const double allowed = AllowedApproachSpeed(WallDistance(wall, p), config.wall_stop,
                                                  config.wall_margin, config.cartesian_speed,
                                                  m.period_s);
      if (toward > allowed) scale *= allowed / toward;
    }
  }
  // every zone and self-collision constraint, by the same common factor
  double zone_scale = scale, self_scale = scale;
  for (int i = 0; i < cs.n; ++i) {
    const JointConstraint& c = cs.c[static_cast<std::size_t>(i)];
    const double current = std::min(zone_scale, self_scale);
    const double approach = -c.g.dot(*qd) * current;
    if (approach <= c.allowed + kApproachTolerance) continue;
    const double f = c.allowed / approach;
    if (cs.self[static_cast<std::size_t>(i)])
      self_scale = std::min(self_scale, current * f);
    else
      zone_scale = std::min(zone_scale, current * f);
  }
  if (zone_scale < speed_scale)
    status->Raise(zone_scale <= 0.0 ? SafetyCode::kHaltWall : SafetyCode::kScaledForWall);
  if (self_scale < speed_scale)
    status->Raise(self_scale <= 0.0 ? SafetyCode::kHaltCollision : SafetyCode::kScaledForCollision);
  scale = std::max(0.0, std::min(zone_scale, self_scale));
  if (scale < 1.0) *qd *= scale;
}

void ControlledStop(const FilterModel& m, const FilterState& s, const FilterScratch& x,
                    Vector6d* qd, StepStatus* status) noexcept {
  // every joint slows by one common factor, at most stop_accel dt per cycle, so the
  // motion keeps its direction and no point of the arm speeds up while the joints
  // decelerate (stepping the command to zero let each drive brake at its own rate:
  // the TCP spiked to 270 mm/s and the tool's rotation to 1.19 rad/s as the joints'
  // motions stopped cancelling); the limits, caps and zones still apply
  qd->setZero();
  LimitAcceleration(s.qd_prev, m.config.stop_accel, m.period_s, qd);
  LimitJointPositions(m, s, qd, status);
  RecheckCartesian(m, s, x, qd, status);
  if (!qd->allFinite()) qd->setZero();
}

void Integrate(const FilterModel& m, FilterState* s, Vector6d* qd,
               JointCommand* command) noexcept {
  // never leaving the stop band of a limit
  const Vector6d lo = m.robot.lower().array() + m.config.joint_stop;
  const Vector6d hi = m.robot.upper().array() - m.config.joint_stop;
  Vector6d next = s->q_ref + *qd * m.period_s;
  for (int i = 0; i < kNumJoints; ++i) {
    // a reference already outside the band may only move back toward it
    const double lo_i = std::min(lo[i], s->q_ref[i]);
    const double hi_i = std::max(hi[i], s->q_ref[i]);
    next[i] = std::clamp(next[i], lo_i, hi_i);
  }
  *qd = (next - s->q_ref) / m.period_s;
  // the command starts at this cycle's reference and reaches `next` after one
  // period at velocity qd: the axis computer interpolates between the two
  command->position = s->q_ref;
  command->velocity = *qd;
  s->q_ref = next;
  s->qd_prev = *qd;
}

void UpdateGripper(const FilterModel& m, const MotionRequest& request, const FilterScratch& x,
                   FilterState* s) noexcept {
  const bool was_open = s->gripper_ref < kGripperClosedAt;
  if (request.gripper == GripperCommand::kGrab) s->gripper_ref = 1.0;
  if (request.gripper == GripperCommand::kRelease) s->gripper_ref = 0.0;
  if (was_open != (s->gripper_ref < kGripperClosedAt)) UpdateHolding(m, x.frames, s);
}

void UpdateHolding(const FilterModel& m, const kinematics::ChainFrames& frames,
                   FilterState* s) noexcept {
  s->holding.fill(false);
  if (s->gripper_ref < kGripperClosedAt) return;
  for (std::size_t b = 0; b < m.config.boxes.size(); ++b)
    s->holding[b] = ClosesOn(m.config, m.config.boxes[b], frames);
}

}  // namespace handjog::safety
