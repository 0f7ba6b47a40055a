#include "safety/safety_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/check.h"
#include "safety/limits.h"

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

bool AllFinite(const Vector6d& v) noexcept { return v.allFinite(); }

// Largest speed (rad/s, >= 0) from which a joint braking by accel * dt per cycle stops
// within `room` (rad): it travels about v^2 / (2 accel) + v dt / 2 while braking.
double BrakingSpeed(double room, double accel, double dt) noexcept {
  if (!(room > 0.0)) return 0.0;
  const double h = 0.5 * accel * dt;
  return std::sqrt(2.0 * accel * room + h * h) - h;
}

// Joint position limits: per joint only the approach toward a limit is ramped down
// (the config's ramp across joint_margin), and never faster than the joint can brake
// at the acceleration bound before the stop band. Without the braking bound the
// ramp asks for cap^2 / margin (122 rad/s^2 for joint 1), the acceleration stage
// refuses it, and the reference hits the stop band's clamp at full speed: the fuzz
// found joint 1 overshooting its range by 1.1 deg that way (seed 1, run 715).
void LimitJointPositions(const Vector6d& q_ref, const kinematics::RobotModel& model,
                         const SafetyConfig& config, const Vector6d& speed_limit, double dt,
                         Vector6d* qd, StepStatus* status) noexcept {
  for (int i = 0; i < kNumJoints; ++i) {
    const double v = (*qd)[i];
    if (v == 0.0) continue;
    const double room = v > 0.0 ? model.upper()[i] - q_ref[i] : q_ref[i] - model.lower()[i];
    double allowed =
        std::min(AllowedJointApproach(room, config.joint_stop, config.joint_margin,
                                      speed_limit[i], dt),
                 BrakingSpeed(room - config.joint_stop, config.joint_accel, dt));
    // the braking ramp only tends to zero at the stop: below standstill speed the
    // joint has arrived, and says so (halt, not scaled)
    if (allowed < kStandstillRadps) allowed = 0.0;
    if (std::abs(v) > allowed) {
      (*qd)[i] = std::copysign(allowed, v);
      status->Raise(allowed == 0.0 ? SafetyCode::kHaltJointLimit
                                   : SafetyCode::kScaledForJointLimit);
    }
  }
}

int Sign(double v) noexcept { return v > 1e-9 ? 1 : (v < -1e-9 ? -1 : 0); }

}  // namespace

void SafetyFilter::Configure(const kinematics::RobotModel& model, const SafetyConfig& config,
                             double period_s) {
  if (!(period_s > 0.0)) throw std::invalid_argument("control period must be positive");
  if (config.shapes.size() > kMaxShapes || config.walls.size() + config.boxes.size() > kMaxZones)
    throw std::invalid_argument("safety config exceeds the filter's fixed capacities");
  for (const CrossingJoint& c : config.crossings)
    if (c.joint < 0 || c.joint >= kNumJoints || !(c.band > 0.0) || !(c.speed > 0.0))
      throw std::invalid_argument("bad singularity crossing entry");
  model_ = model;
  config_ = config;
  period_s_ = period_s;
  joint_speed_limit_ = model_.max_velocity() * config_.joint_speed_scale;
  // the commanded caps leave the drives' tracking its headroom under the real ones
  linear_cap_ = config_.cartesian_speed * (1.0 - config_.tracking_headroom);
  angular_cap_ = config_.angular_speed * (1.0 - config_.tracking_headroom);
  for (const CrossingJoint& c : config.crossings)
    if (c.speed > joint_speed_limit_[c.joint])
      throw std::invalid_argument("singularity crossing speed exceeds the joint's speed limit");
  // shapes rigid with the tool: on link 6, or centred on every later joint's axis
  // (link 5's, about the wrist centre), checked at q = 0 (rotating a joint moves the
  // later axes and a point on its own axis alike, so the relation holds at every q)
  kinematics::ChainFrames home;
  kinematics::ComputeFrames(model_, Vector6d::Zero(), &home);
  shape_tool_.fill(false);
  self_pairs_.clear();
  int zone_shapes = 0;
  for (std::size_t k = 0; k < config_.shapes.size(); ++k) {
    const Shape& s = config_.shapes[k];
    if (s.zones) ++zone_shapes;
    if (s.link < 0) continue;
    const Vector3d centre =
        s.kind == ShapeKind::kCapsule ? Vector3d(0.5 * (s.a + s.b)) : s.center;
    const Vector3d p = home.joint[s.link] * centre;
    bool rigid = true;
    for (int j = s.link + 1; j < kNumJoints; ++j) {
      const Vector3d axis = home.joint[j].linear() * model_.joints()[j].axis;
      const Vector3d off = p - home.joint[j].translation();
      if (off.cross(axis).norm() > kOnAxisTolerance) rigid = false;
    }
    shape_tool_[k] = rigid;
    for (std::size_t m = k + 1; m < config_.shapes.size(); ++m)
      if (std::abs(config_.shapes[m].link - s.link) >= 2)
        self_pairs_.push_back({static_cast<int>(k), static_cast<int>(m)});
  }
  // each link's bounding sphere (link frame): about the mean of its shapes' centres
  link_centre_.fill(Vector3d::Zero());
  link_radius_.fill(0.0);
  for (int link = -1; link < kNumJoints; ++link) {
    const auto l = static_cast<std::size_t>(link + 1);
    int count = 0;
    for (const Shape& s : config_.shapes)
      if (s.link == link) {
        link_centre_[l] += s.kind == ShapeKind::kCapsule ? Vector3d(0.5 * (s.a + s.b)) : s.center;
        ++count;
      }
    if (count == 0) continue;
    link_centre_[l] /= count;
    for (const Shape& s : config_.shapes)
      if (s.link == link) {
        const Vector3d c = s.kind == ShapeKind::kCapsule ? Vector3d(0.5 * (s.a + s.b)) : s.center;
        link_radius_[l] = std::max(link_radius_[l], (c - link_centre_[l]).norm() + BoundingRadius(s));
      }
  }
  // room for every pair's constraint and a zone pair's tie points
  const std::size_t capacity =
      static_cast<std::size_t>(zone_shapes) * (config_.walls.size() + config_.boxes.size()) *
          (1 + kMaxTiePoints) +
      self_pairs_.size();
  constraints_.assign(capacity, JointConstraint{});
  constraint_self_.assign(capacity, 0);
  constraint_tool_.assign(capacity, 0);
  constraint_normal_.assign(capacity, Vector3d::Zero());
  configured_ = true;
  RobotState zero;
  zero.position = Vector6d::Zero();
  Reset(zero);
}

void SafetyFilter::Reset(const RobotState& state) noexcept {
  // start inside the range even if the robot reports a pose just outside it
  q_ref_ = state.position.cwiseMax(model_.lower()).cwiseMin(model_.upper());
  gripper_ref_ = state.gripper;
  qd_prev_.setZero();
  cross_dir_.fill(0);
  blocked_.fill(false);
  last_exit_dir_.fill(0);
  last_exit_cycle_.fill(0);
  cycle_ = 0;
  kinematics::ComputeFrames(model_, q_ref_, &frames_);
  UpdateHolding();  // a robot that starts closed around the object holds it
  BuildConstraints();
}

double SafetyFilter::Damping(double sigma) const noexcept {
  if (!(sigma < config_.singularity_sigma)) return 0.0;
  const double r = std::max(0.0, sigma) / config_.singularity_sigma;
  return config_.singularity_lambda * std::sqrt(1.0 - r * r);
}

void SafetyFilter::Filter(const MotionRequest& request, double softener, TimeNs now,
                          JointCommand* command, StepStatus* status) noexcept {
  ++cycle_;
  Vector6d qd = Vector6d::Zero();
  // frames and the TCP Jacobian of the reference, once for every stage of the cycle
  kinematics::ComputeFrames(model_, q_ref_, &frames_);
  const int n = BuildConstraints();
  const Matrix6d jac = kinematics::JacobianFromFrames(model_, frames_);

  // input check: anything non-finite holds
  const bool finite = AllFinite(request.twist) && AllFinite(request.joint_velocity) &&
                      std::isfinite(softener);
  if (!finite || request.kind == MotionKind::kHold) {
    status->Raise(finite ? SafetyCode::kHaltDisengaged : SafetyCode::kHaltInvalidInput);
    // a controlled stop along the path: every joint slows by one common factor, at
    // most stop_accel dt per cycle, so the motion keeps its direction and no point
    // of the arm speeds up while the joints decelerate (stepping the command to zero
    // let each drive brake at its own rate: the TCP spiked to 270 mm/s and the
    // tool's rotation to 1.19 rad/s as the joints' motions stopped cancelling);
    // the limits, caps and zones still apply to the stopping motion
    LimitAcceleration(qd_prev_, config_.stop_accel, period_s_, &qd);
    LimitJointPositions(q_ref_, model_, config_, joint_speed_limit_, period_s_, &qd, status);
    RecheckCartesian(jac, &qd, status);
    if (!qd.allFinite()) qd.setZero();
  } else {
    const double soft = std::clamp(softener, 0.0, 1.0);
    if (soft < 1.0) status->Raise(SafetyCode::kSoftening);
    if (request.kind == MotionKind::kTwist) {
      Vector3d v = request.twist.head<3>() * soft;
      Vector3d w = request.twist.tail<3>() * soft;
      // Cartesian speed caps, direction kept
      const double vn = v.norm();
      if (vn > linear_cap_) {
        v *= linear_cap_ / vn;
        status->Raise(SafetyCode::kScaledForSpeed);
      }
      const double wn = w.norm();
      if (wn > angular_cap_) {
        w *= angular_cap_ / wn;
        status->Raise(SafetyCode::kScaledForSpeed);
      }
      // walls on the TCP: only the excess approach speed is removed
      const Vector3d p = frames_.tcp.translation();
      if (config_.zones_enabled) {
        for (int pass = 0; pass < 2; ++pass) {
          for (const Wall& wall : config_.walls) {
            if (LimitTowardWall(wall, p, config_.wall_stop, config_.wall_margin,
                                config_.cartesian_speed, period_s_, &v)) {
              const bool halted = AllowedApproachSpeed(WallDistance(wall, p), config_.wall_stop,
                                                       config_.wall_margin,
                                                       config_.cartesian_speed, period_s_) == 0.0;
              status->Raise(halted ? SafetyCode::kHaltWall : SafetyCode::kScaledForWall);
            }
          }
        }
      }
      // damped least squares, damping growing as the smallest singular value falls
      // (the eigenvalue route: within ~1e-8 of the SVD, far below the 0.04 onset)
      const double lambda = Damping(kinematics::MinSingularValueFast(jac));
      last_lambda_ = lambda;
      if (lambda > 0.0) status->Raise(SafetyCode::kScaledForSingularity);
      Vector6d twist;
      twist << v, w;
      qd = kinematics::DampedLeastSquares(jac, twist, lambda);
      Cross(jac, twist, lambda, &qd, status);
      // zones and self-collision, so that motion along a wall or past a link stays
      // free: a shape rigid with the tool gives up its approach by a TCP
      // translation along the zone normal (the tool's orientation and the
      // tangential motion are what was asked for), any other point by the least
      // change of qd (the translation columns only once a tool shape needs them)
      Eigen::Matrix<double, 6, 3> shift = Eigen::Matrix<double, 6, 3>::Zero();
      bool have_shift = false;
      for (int pass = 0; pass < 3; ++pass) {
        for (int i = 0; i < n; ++i) {
          const JointConstraint& c = constraints_[i];
          const double gg = c.g.squaredNorm();
          if (gg < 1e-12) continue;
          const double deficit = -c.allowed - c.g.dot(qd);
          if (deficit <= 0.0) continue;
          if (constraint_tool_[i] && !have_shift) {
            shift = TranslationColumns(jac, lambda);
            have_shift = true;
          }
          qd += CorrectionDirection(shift, i) * deficit;
          status->Raise(constraint_self_[i] ? SafetyCode::kScaledForCollision
                                            : SafetyCode::kScaledForWall);
        }
      }
    } else {
      qd = request.joint_velocity * soft;
    }
    LimitJoints(&qd, status);
    // smooth: the change of joint velocity per cycle is bounded
    if (LimitAcceleration(qd_prev_, config_.joint_accel, period_s_, &qd) < 1.0)
      status->Raise(SafetyCode::kScaledForAcceleration);
    // the joint limits again: the common factor of the acceleration stage may have
    // slowed a braking joint less than it must (safety wins over smoothness)
    LimitJointPositions(q_ref_, model_, config_, joint_speed_limit_, period_s_, &qd, status);
    RecheckCartesian(jac, &qd, status);
    if (!qd.allFinite()) {
      qd.setZero();
      status->Raise(SafetyCode::kHaltInvalidInput);
    }
  }

  // integrate to the position reference, never leaving the stop band of a limit
  const Vector6d lo = model_.lower().array() + config_.joint_stop;
  const Vector6d hi = model_.upper().array() - config_.joint_stop;
  Vector6d next = q_ref_ + qd * period_s_;
  for (int i = 0; i < kNumJoints; ++i) {
    // a reference already outside the band may only move back toward it
    const double lo_i = std::min(lo[i], q_ref_[i]);
    const double hi_i = std::max(hi[i], q_ref_[i]);
    next[i] = std::clamp(next[i], lo_i, hi_i);
  }
  qd = (next - q_ref_) / period_s_;
  // the command starts at this cycle's reference and reaches `next` after one
  // period at velocity qd: the axis computer interpolates between the two
  command->position = q_ref_;
  q_ref_ = next;
  qd_prev_ = qd;

  // gripper: grab closes, release opens, the reference holds otherwise
  if (finite && request.kind != MotionKind::kHold) {
    const bool was_open = gripper_ref_ < kGripperClosedAt;
    if (request.gripper == GripperCommand::kGrab) gripper_ref_ = 1.0;
    if (request.gripper == GripperCommand::kRelease) gripper_ref_ = 0.0;
    if (was_open != (gripper_ref_ < kGripperClosedAt)) UpdateHolding();
  }

  command->velocity = qd;
  command->gripper = gripper_ref_;
  command->stamp = now;
  if (status->raised == 0) status->Raise(SafetyCode::kOk);
}

void SafetyFilter::Cross(const Matrix6d& jac, const Vector6d& twist, double lambda,
                         Vector6d* qd, StepStatus* status) noexcept {
  if (!config_.crossing_enabled) return;
  Matrix6d rest = jac;
  Vector6d forced = Vector6d::Zero();
  bool any = false;
  for (const CrossingJoint& c : config_.crossings) {
    const int k = c.joint;
    const double off = q_ref_[k] - c.angle;
    const double v = (*qd)[k];
    if (std::abs(off) < c.band) {
      // inside the band: keep going at no less than the crossing speed until out
      if (cross_dir_[k] == 0) {
        int dir = Sign(v);
        if (dir == 0) dir = Sign(qd_prev_[k]);
        if (dir == 0 || blocked_[k]) dir = off >= 0.0 ? 1 : -1;  // out the near side
        cross_dir_[k] = dir;
      }
      const int dir = cross_dir_[k];
      forced[k] = dir * std::max(c.speed, dir * v);
      rest.col(k).setZero();
      any = true;
      continue;
    }
    if (cross_dir_[k] != 0) {  // just left the band
      last_exit_dir_[k] = cross_dir_[k];
      last_exit_cycle_[k] = cycle_;
      cross_dir_[k] = 0;
    }
    const int into = off > 0.0 ? -Sign(v) : Sign(v);  // +1: heading into the band
    if (into > 0 && last_exit_dir_[k] != 0 && Sign(v) == -last_exit_dir_[k] &&
        cycle_ - last_exit_cycle_[k] < kTurnaroundCycles)
      blocked_[k] = true;
    if (into < 0) blocked_[k] = false;
    if (blocked_[k] && into > 0) {
      // the motion turns here: stop short of the band like at a joint limit, braking
      // at half the acceleration bound a (so that bound never has to undo the stop:
      // v = sqrt(2 (a / 2) room) stops within room) and never crossing the stop in
      // a cycle
      const double room = std::abs(off) - c.band - kBandStopMargin;
      const double allowed =
          room > 0.0 ? std::min({joint_speed_limit_[k], room / period_s_,
                                 std::sqrt(config_.joint_accel * room)})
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
  *qd = kinematics::DampedLeastSquares(rest, residual,
                                       std::max(lambda, config_.singularity_lambda)) +
        forced;
  status->Raise(SafetyCode::kCrossingSingularity);
}

Eigen::Matrix<double, 6, 3> SafetyFilter::TranslationColumns(const Matrix6d& jac,
                                                              double lambda) const noexcept {
  // a joint inside its singular band keeps the crossing speed: it takes no part
  Matrix6d free = jac;
  for (int k = 0; k < kNumJoints; ++k)
    if (cross_dir_[k] != 0) free.col(k).setZero();
  // damped like the DLS stage, never less than the crossing stage's damping when
  // a column is gone (the rest of the arm may then be singular)
  const bool crossing = free != jac;
  const double damping = crossing ? std::max(lambda, config_.singularity_lambda) : lambda;
  Eigen::Matrix<double, 6, 3> cols;
  for (int a = 0; a < 3; ++a) {
    Vector6d twist = Vector6d::Zero();
    twist[a] = 1.0;
    cols.col(a) = kinematics::DampedLeastSquares(free, twist, damping);
  }
  return cols;
}

Vector6d SafetyFilter::CorrectionDirection(const Eigen::Matrix<double, 6, 3>& shift,
                                           int i) const noexcept {
  const JointConstraint& c = constraints_[i];
  // a tool shape: the joint velocity of a unit TCP translation along the normal,
  // scaled so that one unit of it removes one unit of approach (g.u = 1 away from
  // singularities, where the damped translation still moves the point outward)
  if (constraint_tool_[i]) {
    const Vector6d u = shift * constraint_normal_[i];
    const double gu = c.g.dot(u);
    if (gu > kMinTranslationGain) return u / gu;
  }
  // anything else, or a tool point the damped translation barely moves: the least
  // change of qd
  return c.g / c.g.squaredNorm();
}

void SafetyFilter::UpdateHolding() noexcept {
  holding_.fill(false);
  if (gripper_ref_ < kGripperClosedAt) return;
  for (std::size_t b = 0; b < config_.boxes.size(); ++b)
    holding_[b] = ClosesOn(config_, config_.boxes[b], frames_);
}

void SafetyFilter::AddConstraint(const Vector6d& g, double allowed, bool self, bool tool,
                                 const Vector3d& normal) noexcept {
  HANDJOG_CHECK(num_constraints_ < static_cast<int>(constraints_.size()),
                "more constraints than Configure made room for");
  const auto i = static_cast<std::size_t>(num_constraints_);
  constraints_[i].g = g;
  constraints_[i].allowed = allowed;
  constraint_self_[i] = self;
  constraint_tool_[i] = tool;
  constraint_normal_[i] = normal;
  ++num_constraints_;
}

void SafetyFilter::AddZoneConstraint(int k, const Vector3d& p, const Vector3d& normal,
                                     double distance) noexcept {
  const Shape& s = config_.shapes[static_cast<std::size_t>(k)];
  const Eigen::Matrix<double, 3, 6> jp = kinematics::PointJacobian(model_, frames_, s.link, p);
  const double allowed = RampedApproachSpeed(distance, config_.wall_stop, config_.wall_margin,
                                             config_.cartesian_speed, period_s_);
  AddConstraint(jp.transpose() * normal, allowed, false, shape_tool_[static_cast<std::size_t>(k)],
                normal);
}

int SafetyFilter::BuildConstraints() noexcept {
  num_constraints_ = 0;
  zone_clearance_ = kInf;
  self_clearance_ = kInf;
  const int ns = static_cast<int>(config_.shapes.size());
  for (int k = 0; k < ns; ++k) {
    const Shape& s = config_.shapes[static_cast<std::size_t>(k)];
    PlaceShape(s, LinkFrame(frames_, s.link), &placed_[static_cast<std::size_t>(k)]);
  }
  // A pair needs a constraint only if the ramp could bind it this cycle: no joint
  // moves faster than |qd_prev| + accel dt after this cycle's stages (the
  // acceleration bound, and later stages only slow), so no point of link k moves
  // faster than V_k = sum_i (|qd_prev_i| + accel dt) (|c_k - o_i| + r_k) over the
  // joints i before it (c_k, r_k: the link's bounding sphere, o_i: joint i's
  // origin); the ramp allows at least V at room V max(margin / cap, dt) past the
  // stop. Pairs farther apart (by their bounding spheres) than that are left out:
  // exactly the ones whose constraint could not bind.
  std::array<double, kNumJoints + 1> link_speed{};   // index link + 1 (0: the base)
  for (int k = 0; k < kNumJoints; ++k) {
    const Vector3d c = frames_.joint[k] * link_centre_[static_cast<std::size_t>(k + 1)];
    double v = kSpeedBoundSlack;
    for (int i = 0; i <= k; ++i)
      v += (std::abs(qd_prev_[i]) + config_.joint_accel * period_s_) *
           ((c - frames_.joint[i].translation()).norm() + link_radius_[static_cast<std::size_t>(k + 1)]);
    link_speed[static_cast<std::size_t>(k + 1)] = v;
  }
  auto speed_of = [&](int link) { return link_speed[static_cast<std::size_t>(link + 1)]; };
  const double zone_time = std::max(config_.wall_margin / config_.cartesian_speed, period_s_);
  const double self_time = std::max(config_.self_margin / config_.self_speed, period_s_);
  // clearances are measured even with a stage off (tests and overlays see them)
  const bool open = gripper_ref_ < kGripperClosedAt;
  Vector3d tied[kMaxTiePoints];
  // the constraint at the closest point, and at the points tied with it
  auto constrain = [&](int k, const Proximity& p, double distance) {
    zone_clearance_ = std::min(zone_clearance_, distance);
    if (!config_.zones_enabled) return;
    AddZoneConstraint(k, p.on_a, p.normal, distance);
    const PlacedShape& ps = placed_[static_cast<std::size_t>(k)];
    const int n = TiedPlanePoints(ps, p.normal, p.on_a, kTie, tied);
    for (int i = 0; i < n; ++i)
      AddZoneConstraint(k, tied[i], p.normal, distance + p.normal.dot(tied[i] - p.on_a));
  };
  for (int k = 0; k < ns; ++k) {
    const Shape& s = config_.shapes[static_cast<std::size_t>(k)];
    if (!s.zones) continue;
    const PlacedShape& ps = placed_[static_cast<std::size_t>(k)];
    const double far = config_.wall_stop + speed_of(s.link) * zone_time;
    for (const Wall& w : config_.walls) {
      const double bound = BoundPlane(ps, w.point, w.normal);
      if (bound > far) {
        zone_clearance_ = std::min(zone_clearance_, bound);
        continue;
      }
      const Proximity p = ShapePlane(ps, w.point, w.normal);
      constrain(k, p, p.distance);
    }
    // an object to be gripped: the open gripper may enclose it (GripRole)
    for (std::size_t bi = 0; bi < config_.boxes.size(); ++bi) {
      const KeepOutBox& b = config_.boxes[bi];
      if (ExemptFromBox(s, b, open, holding_[bi])) continue;
      const double clearance = BoxClearanceOf(s, b, config_.box_clearance);
      const double bound = BoundAabb(ps, b.min, b.max) - clearance;
      if (bound > far) {
        zone_clearance_ = std::min(zone_clearance_, bound);
        continue;
      }
      const Proximity p = ShapeAabb(ps, b.min, b.max);
      constrain(k, p, p.distance - clearance);
    }
  }
  for (const std::array<int, 2>& pair : self_pairs_) {
    const PlacedShape& a = placed_[static_cast<std::size_t>(pair[0])];
    const PlacedShape& b = placed_[static_cast<std::size_t>(pair[1])];
    const int la = config_.shapes[static_cast<std::size_t>(pair[0])].link;
    const int lb = config_.shapes[static_cast<std::size_t>(pair[1])].link;
    const double bound = BoundShape(a, b);
    if (bound > config_.self_stop + (speed_of(la) + speed_of(lb)) * self_time) {
      self_clearance_ = std::min(self_clearance_, bound);
      continue;
    }
    const Proximity p = ShapeShape(a, b);
    self_clearance_ = std::min(self_clearance_, p.distance);
    if (!config_.self_collision_enabled) continue;
    const Eigen::Matrix<double, 3, 6> ja = kinematics::PointJacobian(model_, frames_, la, p.on_a);
    const Eigen::Matrix<double, 3, 6> jb = kinematics::PointJacobian(model_, frames_, lb, p.on_b);
    const double allowed = RampedApproachSpeed(p.distance, config_.self_stop, config_.self_margin,
                                               config_.self_speed, period_s_);
    AddConstraint((ja - jb).transpose() * p.normal, allowed, true, false, p.normal);
  }
  return num_constraints_;
}

void SafetyFilter::LimitJoints(Vector6d* qd, StepStatus* status) const noexcept {
  // speed limits first: one common factor keeps the direction of motion
  const double s = CommonSpeedScale(*qd, joint_speed_limit_);
  if (s < 1.0) {
    *qd *= s;
    status->Raise(SafetyCode::kScaledForSpeed);
  }
  // position limits: only the approach toward a limit, within braking distance
  LimitJointPositions(q_ref_, model_, config_, joint_speed_limit_, period_s_, qd, status);
}

void SafetyFilter::RecheckCartesian(const Matrix6d& jac, Vector6d* qd,
                                    StepStatus* status) const noexcept {
  // what the joint motion really does at the TCP and the flange, after IK and joint
  // limits: v_flange = v_tcp + w x (p_flange - p_tcp)
  const Vector3d v = jac.topRows<3>() * *qd;
  const Vector3d w = jac.bottomRows<3>() * *qd;
  const Vector3d p = frames_.tcp.translation();
  const Vector3d lever = frames_.tool0.translation() - p;
  const Vector3d v_prev = jac.topRows<3>() * qd_prev_;
  const Vector3d w_prev = jac.bottomRows<3>() * qd_prev_;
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
  cap_at(v.norm(), v_prev.norm(), linear_cap_);
  cap_at((v + w.cross(lever)).norm(), (v_prev + w_prev.cross(lever)).norm(), linear_cap_);
  cap_at(w.norm(), w_prev.norm(), angular_cap_);
  const double speed_scale = scale;
  if (config_.zones_enabled) {
    for (const Wall& wall : config_.walls) {
      const double toward = -wall.normal.dot(v) * scale;
      if (toward <= 0.0) continue;
      const double allowed = AllowedApproachSpeed(WallDistance(wall, p), config_.wall_stop,
                                                  config_.wall_margin, config_.cartesian_speed,
                                                  period_s_);
      if (toward > allowed) scale *= allowed / toward;
    }
  }
  // every zone and self-collision constraint, by the same common factor
  double zone_scale = scale, self_scale = scale;
  for (int i = 0; i < num_constraints_; ++i) {
    const JointConstraint& c = constraints_[i];
    const double current = std::min(zone_scale, self_scale);
    const double approach = -c.g.dot(*qd) * current;
    if (approach <= c.allowed + kApproachTolerance) continue;
    const double f = c.allowed / approach;
    if (constraint_self_[i])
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

}  // namespace handjog::safety
