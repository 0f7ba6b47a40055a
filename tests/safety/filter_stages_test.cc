// The SafetyFilter's stages called alone (src/safety/filter_stages.h), with exact
// numbers: each is a function of the filter's model, state and scratch.

#include "safety/filter_stages.h"

#include <cmath>
#include <cstring>
#include <new>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "common/files.h"
#include "core/errors.h"
#include "safety/safety_config_yaml.h"
#include "safety/safety_filter.h"

namespace handjog::safety {
namespace {

constexpr double kDeg = M_PI / 180.0;

kinematics::RobotModel Robot() {
  return kinematics::RobotModel::FromUrdfFile(::handjog::testing::kRoot + "/models/irb140.urdf");
}

SafetyConfig Cell() {
  return LoadSafetyConfig(::handjog::testing::kRoot + "/models/cell_safety.yaml");
}

// a model, a state at q (deg) and its scratch, as the filter holds them
struct Stages {
  explicit Stages(const SafetyConfig& c, const Vector6d& q_deg = Vector6d::Zero())
      : m(MakeFilterModel(Robot(), c, 0.004)) {
    x.constraints.Reserve(m.constraint_capacity);
    RobotState r;
    r.position = q_deg * kDeg;
    ResetState(m, r, &s, &x);
    PrepareCycle(m, s, &x);
  }
  FilterModel m;
  FilterState s;
  FilterScratch x;
};

Vector6d Deg(double a, double b, double c, double d, double e, double f) {
  return (Vector6d() << a, b, c, d, e, f).finished();
}

std::string ErrorOf(const SafetyConfig& c, double period_s = 0.004) {
  try {
    MakeFilterModel(Robot(), c, period_s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FilterStages, ModelErrorsNameTheFileTheLineAndTheKey) {
  const SafetyConfig ok = ParseSafetyConfig(
      "version: 1\nsingularity:\n  crossing:\n    joints:\n"
      "      - {joint: 5, angle_deg: 0, band_deg: 3, speed_radps: 0.8}\n",
      "cell.yaml");
  EXPECT_EQ(ErrorOf(ok), "");
  // joint 5 may turn at 2 pi rad/s (360 deg/s): 9 is more than it can
  const SafetyConfig fast = ParseSafetyConfig(
      "version: 1\nsingularity:\n  crossing:\n    joints:\n"
      "      - {joint: 3, angle_deg: -90, band_deg: 3, speed_radps: 0.4}\n"
      "      - {joint: 5, angle_deg: 0, band_deg: 3, speed_radps: 9}\n",
      "cell.yaml");
  EXPECT_EQ(ErrorOf(fast),
            "cell.yaml:6: singularity.crossing.joints: joint 5: speed_radps 9.000000 exceeds "
            "the joint's speed limit 6.283185 rad/s");
  EXPECT_EQ(ErrorOf(ok, 0.0), "period_s: the control period must be positive, not 0.000000 s");
}

TEST(FilterStages, CapTwistKeepsTheDirectionUnderBothCaps) {
  SafetyConfig c = Cell();
  c.zones_enabled = false;
  const Stages st(c, Deg(0, 0, 0, 0, 90, 0));
  StepStatus status;
  Vector6d twist;
  twist << 0.3, 0.4, 0.0, 0.0, 0.0, 2.0;   // 0.5 m/s, 2 rad/s
  const Vector6d out = CapTwist(st.m, st.x, twist, &status);
  // 0.25 x 0.97 m/s and 1 x 0.97 rad/s
  EXPECT_DOUBLE_EQ(out[0], 0.3 * 0.2425 / 0.5);
  EXPECT_DOUBLE_EQ(out[1], 0.4 * 0.2425 / 0.5);
  EXPECT_DOUBLE_EQ(out[5], 0.97);
  EXPECT_TRUE(status.Has(SafetyCode::kScaledForSpeed));
}

TEST(FilterStages, JointSpeedsShareOneFactorAndPositionsBrake) {
  SafetyConfig c = Cell();
  Stages st(c, Deg(0, 0, 0, 0, 90, 0));
  StepStatus status;
  Vector6d qd;
  qd << 0, 0, 0, 10.0, 0, 20.0;   // joint 6: 450 deg/s at most
  LimitJointSpeeds(st.m, &qd, &status);
  const double s = 450.0 * kDeg / 20.0;
  EXPECT_NEAR(qd[5], 20.0 * s, 1e-12);
  EXPECT_NEAR(qd[3], 10.0 * s, 1e-12);
  // joint 1 with 0.05 rad of room past its stop: braking at 8 rad/s^2 allows
  // sqrt(2 a room + h^2) - h, h = a dt / 2 = 0.016
  st.s.q_ref[0] = st.m.robot.upper()[0] - 0.01 - 0.05;
  Vector6d toward = Vector6d::Zero();
  toward[0] = 3.0;
  LimitJointPositions(st.m, st.s, &toward, &status);
  EXPECT_NEAR(toward[0], std::sqrt(2 * 8.0 * 0.05 + 0.016 * 0.016) - 0.016, 1e-12);
  EXPECT_TRUE(status.Has(SafetyCode::kScaledForJointLimit));
}

TEST(FilterStages, AccelerationAndTheControlledStopAreOneCommonFactor) {
  SafetyConfig c = Cell();
  c.cartesian_speed = 2.5;   // (the TCP cap's halving from rest aside)
  Stages st(c, Deg(0, 0, 0, 0, 90, 0));
  StepStatus status;
  Vector6d qd;
  qd << 0.2, 0.1, 0, 0, 0, 0;
  LimitJointAcceleration(st.m, st.s, &qd, &status);   // 8 rad/s^2 x 4 ms = 0.032
  EXPECT_DOUBLE_EQ(qd[0], 0.032);
  EXPECT_DOUBLE_EQ(qd[1], 0.016);
  // moving at 0.3 and 0.15 rad/s, a stop slows by 25 rad/s^2 x 4 ms = 0.1 rad/s
  st.s.qd_prev << 0.3, 0.15, 0, 0, 0, 0;
  ControlledStop(st.m, st.s, st.x, &qd, &status);
  EXPECT_NEAR(qd[0], 0.2, 1e-12);
  EXPECT_NEAR(qd[1], 0.1, 1e-12);
}

TEST(FilterStages, IntegrateStaysInsideTheStopBand) {
  Stages st(Cell(), Deg(0, 0, 0, 0, 90, 0));
  st.s.q_ref[1] = st.m.robot.upper()[1] - 0.011;   // 1 mrad from joint 2's stop band
  Vector6d qd = Vector6d::Zero();
  qd[1] = 1.0;                                      // 4 mrad in one cycle
  JointCommand cmd;
  const Vector6d before = st.s.q_ref;
  Integrate(st.m, &st.s, &qd, &cmd);
  EXPECT_EQ(cmd.position, before);                  // the command starts here
  EXPECT_NEAR(st.s.q_ref[1], st.m.robot.upper()[1] - 0.01, 1e-15);
  EXPECT_NEAR(qd[1], 0.001 / 0.004, 1e-9);          // what the reference really does
  EXPECT_EQ(st.s.qd_prev, qd);
}

TEST(FilterStages, ProjectZonesRemovesOnlyTheApproach) {
  // one hand-made constraint of a point that is not the tool's: g = (1, 0, ...),
  // 0.1 rad/s of approach allowed; qd approaching at 0.3 along joint 1 while joint 2
  // moves freely: the least change takes 0.2 off joint 1 alone
  Stages st(Cell(), Deg(0, 0, 0, 0, 90, 0));
  st.x.constraints.n = 0;
  Vector6d g = Vector6d::Zero();
  g[0] = -1.0;
  st.x.constraints.Add(g, 0.1, false, false, Vector3d::UnitZ());
  Vector6d qd = Vector6d::Zero();
  qd[0] = 0.3;
  qd[1] = 0.2;
  StepStatus status;
  ProjectZones(st.m, st.s, st.x, 0.0, &qd, &status);
  EXPECT_NEAR(qd[0], 0.1, 1e-15);
  EXPECT_EQ(qd[1], 0.2);
  EXPECT_TRUE(status.Has(SafetyCode::kScaledForWall));
}

TEST(FilterStages, TheConstraintCapacityIsAnInvariant) {
  Constraints c;
  c.Reserve(1);
  c.Add(Vector6d::Ones(), 0.0, false, false, Vector3d::UnitZ());
  EXPECT_EQ(c.n, 1);
  EXPECT_DEATH(c.Add(Vector6d::Ones(), 0.0, false, false, Vector3d::UnitZ()),
               "invariant failed: more constraints than the filter made room for");
}

// Whether x has a constraint with gradient g (to rounding) allowing at most `allowed`.
bool HasConstraint(const FilterScratch& x, const Vector6d& g, double allowed) {
  for (int i = 0; i < x.constraints.n; ++i) {
    const JointConstraint& c = x.constraints.c[static_cast<std::size_t>(i)];
    if ((c.g - g).norm() <= 1e-12 && c.allowed <= allowed + 1e-12) return true;
  }
  return false;
}

TEST(FilterStages, EachLinksSphereIsAboutTheMeanOfItsShapesCentres) {
  // made in memory full of garbage: the sphere's centre must not start from what the
  // memory held (an Eigen vector in `std::array<Vector3d, N> a{}` is not zeroed)
  const SafetyConfig c = Cell();
  alignas(FilterModel) unsigned char memory[sizeof(FilterModel)];
  std::memset(memory, 0x5a, sizeof(memory));
  FilterModel* m = new (memory) FilterModel(MakeFilterModel(Robot(), c, 0.004));
  for (int link = -1; link < kNumJoints; ++link) {
    const auto l = static_cast<std::size_t>(link + 1);
    Vector3d mean = Vector3d::Zero();
    int count = 0;
    for (const Shape& s : c.shapes)
      if (s.link == link) {
        mean += s.kind == ShapeKind::kCapsule ? Vector3d(0.5 * (s.a + s.b)) : s.center;
        ++count;
      }
    if (count > 0) mean /= count;
    EXPECT_LT((m->link_centre[l] - mean).norm(), 1e-12) << "link " << link;
    EXPECT_LT(m->link_radius[l], 0.7) << "link " << link;   // the IRB 140's links are under 0.7 m
  }
  m->~FilterModel();
}

TEST(FilterStages, TheLeversBoundHowFarALinksSphereMoves) {
  // Points all over each link's sphere, at random poses, moved by random changes of
  // one joint or all: none moves farther than sum_i |dq_i| lever[l][i], and a single
  // joint's turn comes close to it (the bound is tight enough to be worth its skin).
  // (The update's motion test rests on this; it fails when a lever is scaled down.)
  const FilterModel m = MakeFilterModel(Robot(), Cell(), 0.004);
  std::mt19937 rng(1402);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  double tightest = 0.0;   // the largest displacement / bound seen
  for (int trial = 0; trial < 4000; ++trial) {
    Vector6d q, dq = Vector6d::Zero();
    for (int i = 0; i < kNumJoints; ++i) q[i] = 0.5 * (m.robot.lower()[i] + m.robot.upper()[i]) +
                                               0.5 * u(rng) * (m.robot.upper()[i] - m.robot.lower()[i]);
    const double size = std::pow(10.0, -3.0 + 2.5 * (0.5 + 0.5 * u(rng)));   // 1 mrad .. 0.3 rad
    if (trial % 2 == 0) {
      dq[trial / 2 % kNumJoints] = size * u(rng);
    } else {
      for (int i = 0; i < kNumJoints; ++i) dq[i] = size * u(rng);
    }
    kinematics::ChainFrames a, b;
    kinematics::ComputeFrames(m.robot, q, &a);
    kinematics::ComputeFrames(m.robot, q + dq, &b);
    for (int link = 0; link < kNumJoints; ++link) {
      const auto l = static_cast<std::size_t>(link + 1);
      double bound = 0.0;
      for (int i = 0; i <= link; ++i) bound += std::abs(dq[i]) * m.lever[l][static_cast<std::size_t>(i)];
      for (int k = 0; k < 8; ++k) {
        const Vector3d dir(n(rng), n(rng), n(rng));
        const Vector3d p = m.link_centre[l] + m.link_radius[l] * (k == 0 ? 1.0 : std::cbrt(0.5 + 0.5 * u(rng))) *
                                                  dir.normalized();
        const double moved = (LinkFrame(b, link) * p - LinkFrame(a, link) * p).norm();
        ASSERT_LE(moved, bound + 1e-12) << "link " << link << " trial " << trial;
        if (bound > 0.0) tightest = std::max(tightest, moved / bound);
      }
    }
  }
  EXPECT_GT(tightest, 0.9);
}

TEST(FilterStages, ConstraintsLeftOutCouldNotBindThisCycle) {
  // At random poses and last velocities on the real cell, every pair of the whole
  // geometry at its exact closest point (every shape vs every wall and box, grip rules
  // applied, every self pair): if some joint velocity the cycle may still command
  // (|qd_i| <= |qd_prev_i| + accel dt: the acceleration bound, later stages only
  // slow) approaches faster than the ramp allows, that constraint is in the built
  // set, or one with the same gradient and no more room. The culls (spheres, bounds,
  // the exact distance), the shortcut over a box face and the skip of a zone
  // duplicating another are all under test here.
  const SafetyConfig c = Cell();
  const FilterModel m = MakeFilterModel(Robot(), c, 0.004);
  std::mt19937 rng(1818);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  FilterScratch x;
  x.constraints.Reserve(m.constraint_capacity);
  int binding = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    FilterState s;
    for (int i = 0; i < kNumJoints; ++i) {
      s.q_ref[i] = m.robot.lower()[i] + u(rng) * (m.robot.upper()[i] - m.robot.lower()[i]);
      // mostly slow (most pairs near the band), sometimes at full speed
      const double scale = trial % 4 == 0 ? 1.0 : 0.05;
      s.qd_prev[i] = (2.0 * u(rng) - 1.0) * scale * m.joint_speed_limit[i];
    }
    s.gripper_ref = trial % 3 == 0 ? 1.0 : 0.0;
    for (std::size_t b = 0; b < c.boxes.size(); ++b) s.holding[b] = s.gripper_ref > 0.5 && u(rng) < 0.5;
    x.prepared = false;
    PrepareCycle(m, s, &x);
    Vector6d reach;   // the largest |qd_i| this cycle
    for (int i = 0; i < kNumJoints; ++i) reach[i] = std::abs(s.qd_prev[i]) + c.joint_accel * m.period_s;
    auto check = [&](const Vector6d& g, double allowed, const std::string& what) {
      const double worst = g.cwiseAbs().dot(reach);   // the fastest approach
      if (!(worst > allowed)) return;
      ++binding;
      EXPECT_TRUE(HasConstraint(x, g, allowed)) << what << " at trial " << trial;
    };
    const bool open = s.gripper_ref < kGripperClosedAt;
    for (std::size_t k = 0; k < c.shapes.size(); ++k) {
      const Shape& sh = c.shapes[k];
      const PlacedShape& ps = x.placed[k];
      if (!sh.zones) continue;
      for (const Wall& w : c.walls) {
        const Proximity p = ShapePlane(ps, w.point, w.normal);
        check(kinematics::PointGradient(x.screws, sh.link, p.on_a, p.normal),
              RampedApproachSpeed(p.distance, c.wall_stop, c.wall_margin, c.cartesian_speed, m.period_s),
              sh.name + " / " + w.name);
      }
      for (std::size_t b = 0; b < c.boxes.size(); ++b) {
        const KeepOutBox& box = c.boxes[b];
        if (ExemptFromBox(sh, box, open, s.holding[b])) continue;
        const Proximity p = ShapeAabb(ps, box.min, box.max);
        const double d = p.distance - BoxClearanceOf(sh, box, c.box_clearance);
        check(kinematics::PointGradient(x.screws, sh.link, p.on_a, p.normal),
              RampedApproachSpeed(d, c.wall_stop, c.wall_margin, c.cartesian_speed, m.period_s),
              sh.name + " / " + box.name);
      }
    }
    for (const std::array<int, 2>& pair : m.self_pairs) {
      const Shape& a = c.shapes[static_cast<std::size_t>(pair[0])];
      const Shape& b = c.shapes[static_cast<std::size_t>(pair[1])];
      const Proximity p = ShapeShape(x.placed[static_cast<std::size_t>(pair[0])],
                                     x.placed[static_cast<std::size_t>(pair[1])]);
      check(kinematics::PointGradient(x.screws, a.link, p.on_a, p.normal) -
                kinematics::PointGradient(x.screws, b.link, p.on_b, p.normal),
            RampedApproachSpeed(p.distance, c.self_stop, c.self_margin, c.self_speed, m.period_s),
            a.name + " / " + b.name);
    }
  }
  EXPECT_GT(binding, 1000);   // the property is not vacuous
}

TEST(FilterStages, ACycleThatReusesTheLastBuildHasWhatAFreshBuildGives) {
  // the filter over jogs, holds at rest (the same reference again: the last build is
  // kept) and gripper changes (the grip rules change the constraints: rebuilt); after
  // each cycle its scratch is what a fresh PrepareCycle makes of the state it started from
  SafetyFilter f;
  f.Configure(Robot(), Cell(), 0.004);
  RobotState start;
  start.position = Deg(0, 30, 10, 0, 50, 0);   // the fingers near the table box
  f.Reset(start);
  int reused = 0;
  for (int i = 0; i < 400; ++i) {
    MotionRequest r;
    if (i % 100 < 40) {
      r.kind = MotionKind::kTwist;
      r.twist << 0.0, 0.0, -0.2, 0.0, 0.0, 0.0;
    }   // otherwise a hold: the arm stops, then rests
    if (i == 150) r.gripper = GripperCommand::kGrab;
    if (i == 250) r.gripper = GripperCommand::kRelease;
    const FilterState before = f.state();
    const bool same = f.scratch().prepared && before.q_ref == f.scratch().prepared_for.q_ref &&
                      before.qd_prev == f.scratch().prepared_for.qd_prev;
    JointCommand cmd;
    StepStatus st;
    f.Filter(r, 1.0, i, &cmd, &st);
    if (same) ++reused;
    FilterScratch fresh;
    fresh.constraints.Reserve(f.filter_model().constraint_capacity);
    PrepareCycle(f.filter_model(), before, &fresh);
    const FilterScratch& x = f.scratch();
    ASSERT_EQ(x.constraints.n, fresh.constraints.n) << "cycle " << i;
    for (int k = 0; k < x.constraints.n; ++k) {
      EXPECT_EQ(x.constraints.c[static_cast<std::size_t>(k)].g, fresh.constraints.c[static_cast<std::size_t>(k)].g);
      EXPECT_EQ(x.constraints.c[static_cast<std::size_t>(k)].allowed,
                fresh.constraints.c[static_cast<std::size_t>(k)].allowed);
    }
    EXPECT_EQ(x.jac, fresh.jac) << "cycle " << i;
    EXPECT_EQ(x.zone_clearance, fresh.zone_clearance);
    EXPECT_EQ(x.self_clearance, fresh.self_clearance);
  }
  EXPECT_GT(reused, 100);   // holds at rest did reuse the build
}

// The filter's scratch after a cycle against a fresh full build of the state the
// cycle started from: the same constraints bitwise, the same Jacobian, and clearances
// never below both the fresh ones and the stop distances, equal wherever the fresh
// ones are at or below the stops. Returns whether the cycle's build was an update (the cull kept).
bool ExpectAFullBuildsConstraints(const SafetyFilter& f, const FilterState& before, int cycle) {
  FilterScratch fresh;
  fresh.constraints.Reserve(f.filter_model().constraint_capacity);
  PrepareCycle(f.filter_model(), before, &fresh);
  const FilterScratch& x = f.scratch();
  const SafetyConfig& c = f.config();
  EXPECT_EQ(x.constraints.n, fresh.constraints.n) << "cycle " << cycle;
  for (int k = 0; k < std::min(x.constraints.n, fresh.constraints.n); ++k) {
    const auto i = static_cast<std::size_t>(k);
    EXPECT_EQ(x.constraints.c[i].g, fresh.constraints.c[i].g) << "cycle " << cycle;
    EXPECT_EQ(x.constraints.c[i].allowed, fresh.constraints.c[i].allowed) << "cycle " << cycle;
    EXPECT_EQ(x.constraints.self[i], fresh.constraints.self[i]);
    EXPECT_EQ(x.constraints.tool[i], fresh.constraints.tool[i]);
    EXPECT_EQ(x.constraints.normal[i], fresh.constraints.normal[i]);
  }
  EXPECT_EQ(x.jac, fresh.jac) << "cycle " << cycle;
  // (both are lower bounds of the clearance; an update's asleep pairs count with
  // their bound at the cull less the motion since, which is above their reach)
  EXPECT_GE(x.zone_clearance, std::min(fresh.zone_clearance, c.wall_stop)) << "cycle " << cycle;
  if (fresh.zone_clearance <= c.wall_stop) {
    EXPECT_EQ(x.zone_clearance, fresh.zone_clearance) << "cycle " << cycle;
  }
  EXPECT_GE(x.self_clearance, std::min(fresh.self_clearance, c.self_stop)) << "cycle " << cycle;
  if (fresh.self_clearance <= c.self_stop) {
    EXPECT_EQ(x.self_clearance, fresh.self_clearance) << "cycle " << cycle;
  }
  return x.cull.q_ref != before.q_ref;
}

TEST(FilterStages, AnUpdateOfTheLastBuildsPairsHasWhatAFullBuildGives) {
  // Random jogs from random poses (every direction, turns, full speed and slow, the
  // gripper opening and closing), pressing into the walls, the boxes and the arm
  // itself: every cycle that updates the last full build's awake pairs has exactly
  // the constraints a full build gives. (It fails when the arm's motion since the
  // full build is left out of the update's test; the motion bound itself is
  // TheLeversBoundHowFarALinksSphereMoves's.)
  SafetyFilter f;
  f.Configure(Robot(), Cell(), 0.004);
  const FilterModel& m = f.filter_model();
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int updates = 0, cycles = 0;
  for (int run = 0; run < 24; ++run) {
    RobotState start;
    for (int i = 0; i < kNumJoints; ++i)
      start.position[i] = m.robot.lower()[i] + (0.2 + 0.6 * u(rng)) * (m.robot.upper()[i] - m.robot.lower()[i]);
    f.Reset(start);
    MotionRequest r;
    for (int i = 0; i < 500; ++i, ++cycles) {
      if (i % 60 == 0) {   // a new request every 0.24 s
        r = MotionRequest{};
        const double pick = u(rng);
        if (pick < 0.45) {
          r.kind = MotionKind::kTwist;
          for (int k = 0; k < 6; ++k) r.twist[k] = (2.0 * u(rng) - 1.0) * (k < 3 ? 0.3 : 0.8);
        } else if (pick < 0.9) {
          r.kind = MotionKind::kJointVelocity;
          for (int k = 0; k < 6; ++k) r.joint_velocity[k] = (2.0 * u(rng) - 1.0) * m.joint_speed_limit[k];
        }   // else a hold
        if (u(rng) < 0.2) r.gripper = u(rng) < 0.5 ? GripperCommand::kGrab : GripperCommand::kRelease;
      }
      const FilterState before = f.state();
      // (a cycle that keeps the last build whole builds nothing)
      const bool kept = f.scratch().prepared && f.scratch().prepared_for.q_ref == before.q_ref &&
                        f.scratch().prepared_for.qd_prev == before.qd_prev;
      JointCommand cmd;
      StepStatus st;
      f.Filter(r, 1.0, i, &cmd, &st);
      if (ExpectAFullBuildsConstraints(f, before, cycles) && !kept) ++updates;
      if (::testing::Test::HasFailure()) return;
    }
  }
  EXPECT_GT(updates, cycles / 4);   // the updates are under test, not only full builds
}

}  // namespace
}  // namespace handjog::safety
