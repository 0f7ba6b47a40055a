// Exact numbers for every pure limit function of the safety chain.

#include "safety/limits.h"

#include <cmath>

#include <gtest/gtest.h>

namespace handjog::safety {
namespace {

TEST(AllowedApproachSpeed, RampsLinearlyAcrossTheMargin) {
  // 25 mm of room in a 50 mm band: half the 250 mm/s cap
  EXPECT_DOUBLE_EQ(AllowedApproachSpeed(0.027, 0.002, 0.050, 0.250, 0.004), 0.125);
  // beyond the band: the cap
  EXPECT_DOUBLE_EQ(AllowedApproachSpeed(0.500, 0.002, 0.050, 0.250, 0.004), 0.250);
  // at and past the stop line: nothing
  EXPECT_DOUBLE_EQ(AllowedApproachSpeed(0.002, 0.002, 0.050, 0.250, 0.004), 0.0);
  EXPECT_DOUBLE_EQ(AllowedApproachSpeed(-0.01, 0.002, 0.050, 0.250, 0.004), 0.0);
}

TEST(AllowedApproachSpeed, PredictsOneCycleSoDiscreteTimeNeverOvershoots) {
  // no ramp: 0.6 mm of room in a 4 ms cycle allows 0.15 m/s, not the 0.25 m/s cap
  EXPECT_DOUBLE_EQ(AllowedApproachSpeed(0.0026, 0.002, 0.0, 0.250, 0.004), 0.0006 / 0.004);
  // with the ramp the prediction bounds nothing here: ramp (0.005) < room / dt (0.25)
  EXPECT_DOUBLE_EQ(AllowedApproachSpeed(0.003, 0.002, 0.050, 0.250, 0.004), 0.005);
}

TEST(RampedApproachSpeed, GrowsWithRoomAndIsBoundedByOneCycle) {
  EXPECT_DOUBLE_EQ(RampedApproachSpeed(0.035, 0.005, 0.030, 0.250, 0.004), 0.250);
  EXPECT_DOUBLE_EQ(RampedApproachSpeed(0.020, 0.005, 0.030, 0.250, 0.004), 0.125);
  // far away the ramp keeps growing (2x the cap at twice the band)...
  EXPECT_DOUBLE_EQ(RampedApproachSpeed(0.065, 0.005, 0.030, 0.250, 0.004), 0.5);
  // ...until one cycle's prediction caps it: 1 m of room, 4 ms -> 250 m/s
  EXPECT_DOUBLE_EQ(RampedApproachSpeed(1.005, 0.005, 0.0, 0.250, 0.004), 1.0 / 0.004);
  EXPECT_DOUBLE_EQ(RampedApproachSpeed(0.004, 0.005, 0.030, 0.250, 0.004), 0.0);
}

TEST(LimitTowardWall, RemovesOnlyTheExcessApproachSoSlidingStaysFree) {
  const Wall table{"table", Vector3d(0, 0, 0.22), Vector3d::UnitZ()};
  // at the stop line: the downward part goes, the sideways part stays exactly
  Vector3d v(0.1, -0.05, -0.2);
  EXPECT_TRUE(LimitTowardWall(table, Vector3d(0.5, 0, 0.222), 0.002, 0.05, 0.25, 0.004, &v));
  EXPECT_DOUBLE_EQ(v.x(), 0.1);
  EXPECT_DOUBLE_EQ(v.y(), -0.05);
  EXPECT_DOUBLE_EQ(v.z(), 0.0);
  // half way into the ramp: 0.125 m/s down remain
  v = Vector3d(0.0, 0.0, -0.2);
  EXPECT_TRUE(LimitTowardWall(table, Vector3d(0.5, 0, 0.247), 0.002, 0.05, 0.25, 0.004, &v));
  EXPECT_DOUBLE_EQ(v.z(), -0.125);
  // moving away is never touched
  v = Vector3d(0.0, 0.0, 0.2);
  EXPECT_FALSE(LimitTowardWall(table, Vector3d(0.5, 0, 0.221), 0.002, 0.05, 0.25, 0.004, &v));
  EXPECT_DOUBLE_EQ(v.z(), 0.2);
}

TEST(CommonSpeedScale, OneFactorFromTheWorstJoint) {
  Vector6d qd, limit;
  qd << 2.0, -1.0, 0.5, 0.0, 3.0, 0.0;
  limit << 1.0, 1.0, 1.0, 1.0, 1.0, 6.0;
  EXPECT_DOUBLE_EQ(CommonSpeedScale(qd, limit), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(CommonSpeedScale(qd * 0.1, limit), 1.0);
}

TEST(LimitAcceleration, BoundsTheChangeAlongAStraightLine) {
  Vector6d prev = Vector6d::Zero();
  Vector6d qd;
  qd << 1.0, 0.5, 0.0, 0.0, -2.0, 0.0;
  // 8 rad/s^2 * 4 ms = 0.032 rad/s on the worst joint (joint 5: 2.0)
  EXPECT_DOUBLE_EQ(LimitAcceleration(prev, 8.0, 0.004, &qd), 0.016);
  EXPECT_DOUBLE_EQ(qd[0], 0.016);
  EXPECT_DOUBLE_EQ(qd[1], 0.008);
  EXPECT_DOUBLE_EQ(qd[4], -0.032);
}

TEST(Constraints, ProjectionKeepsTheFreeDirectionAndScaleIsCommon) {
  JointConstraint c;
  c.g << 1, 0, 0, 0, 0, 0;   // qd_1 >= -0.1
  c.allowed = 0.1;
  Vector6d qd;
  qd << -0.5, 0.3, 0, 0, 0, 0;
  EXPECT_DOUBLE_EQ(ConstraintScale(&c, 1, qd), 0.2);
  EXPECT_TRUE(ProjectOntoConstraints(&c, 1, 1, &qd));
  EXPECT_DOUBLE_EQ(qd[0], -0.1);
  EXPECT_DOUBLE_EQ(qd[1], 0.3);  // the free direction is untouched
  EXPECT_FALSE(ProjectOntoConstraints(&c, 1, 1, &qd));
  EXPECT_DOUBLE_EQ(ConstraintScale(&c, 1, qd), 1.0);
}

}  // namespace
}  // namespace handjog::safety
