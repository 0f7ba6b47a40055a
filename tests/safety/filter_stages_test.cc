// The SafetyFilter's stages called alone (src/safety/filter_stages.h), with exact
// numbers: each is a function of the filter's model, state and scratch.

#include "safety/filter_stages.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "common/files.h"
#include "core/errors.h"
#include "safety/safety_config_yaml.h"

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

}  // namespace
}  // namespace handjog::safety
