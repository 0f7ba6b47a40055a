// The SafetyFilter's stages one at a time, with exact numbers where the stage is
// linear (MoveIt Servo style), and every stage's status code.

#include "safety/safety_filter.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/files.h"
#include "kinematics/kinematics.h"
#include "safety/limits.h"
#include "safety/safety_config_yaml.h"

namespace handjog::safety {
namespace {

constexpr double kPeriod = 0.004;
constexpr double kDeg = M_PI / 180.0;

kinematics::RobotModel Robot() {
  return kinematics::RobotModel::FromUrdfFile(handjog::testing::kRoot +
                                              "/models/irb140.urdf");
}

SafetyConfig Cell() {
  return LoadSafetyConfig(handjog::testing::kRoot + "/models/cell_safety.yaml");
}

Vector6d Deg(double a, double b, double c, double d, double e, double f) {
  return (Vector6d() << a, b, c, d, e, f).finished() * kDeg;
}

struct Fixture {
  Fixture(SafetyConfig c, const Vector6d& q, double gripper = 0.0) {
    filter.Configure(Robot(), c, kPeriod);
    RobotState s;
    s.position = q;
    s.gripper = gripper;
    filter.Reset(s);
  }
  StepStatus Step(const MotionRequest& r, double soft = 1.0) {
    StepStatus st;
    filter.Filter(r, soft, 0, &cmd, &st);
    return st;
  }
  SafetyFilter filter;
  JointCommand cmd;
};

MotionRequest JointJog(int joint, double v) {
  MotionRequest r;
  r.kind = MotionKind::kJointVelocity;
  r.joint_velocity[joint] = v;
  return r;
}

MotionRequest Twist(double vx, double vy, double vz) {
  MotionRequest r;
  r.kind = MotionKind::kTwist;
  r.twist << vx, vy, vz, 0, 0, 0;
  return r;
}

// no acceleration bound and no stop ramp, so one cycle shows a stage's own effect
SafetyConfig Unsmoothed() {
  SafetyConfig c = Cell();
  c.joint_accel = 1000.0;
  c.stop_accel = 1000.0;
  return c;
}

// the Cartesian caps the filter commands: the tracking headroom under the real ones
double LinearCap(const SafetyConfig& c) { return c.cartesian_speed * (1.0 - c.tracking_headroom); }

TEST(SafetyFilter, OneJogStepMovesTheJointByVelocityTimesPeriod) {
  Fixture f(Unsmoothed(), Deg(0, 0, 0, 0, 90, 0));
  const Vector6d q0 = f.filter.reference();
  const StepStatus st = f.Step(JointJog(0, 0.1));
  EXPECT_DOUBLE_EQ(f.cmd.velocity[0], 0.1);
  EXPECT_DOUBLE_EQ(f.filter.reference()[0] - q0[0], 0.1 * kPeriod);
  EXPECT_EQ(f.cmd.position, q0);  // the command starts at this cycle's reference
  EXPECT_EQ(st.worst, SafetyCode::kOk);
}

TEST(SafetyFilter, SoftenerScalesAndReports) {
  Fixture f(Unsmoothed(), Deg(0, 0, 0, 0, 90, 0));
  const StepStatus st = f.Step(JointJog(0, 0.1), 0.25);
  EXPECT_DOUBLE_EQ(f.cmd.velocity[0], 0.025);
  EXPECT_TRUE(st.Has(SafetyCode::kSoftening));
}

TEST(SafetyFilter, AccelerationBoundIsOneCommonFactor) {
  Fixture f(Cell(), Deg(0, 0, 0, 0, 90, 0));
  MotionRequest r;
  r.kind = MotionKind::kJointVelocity;
  r.joint_velocity << 0.2, 0.1, 0, 0, 0, 0;
  const StepStatus st = f.Step(r);
  // 8 rad/s^2 * 4 ms = 0.032 rad/s on joint 1, joint 2 in proportion
  EXPECT_DOUBLE_EQ(f.cmd.velocity[0], 0.032);
  EXPECT_DOUBLE_EQ(f.cmd.velocity[1], 0.016);
  EXPECT_TRUE(st.Has(SafetyCode::kScaledForAcceleration));
}

// the joint-space stages alone: no zones, no Cartesian caps
SafetyConfig JointStagesOnly() {
  SafetyConfig c = Unsmoothed();
  c.zones_enabled = false;
  c.self_collision_enabled = false;
  c.cartesian_speed = 2.5;
  c.angular_speed = 100.0;
  c.joint_accel = 1e5;
  return c;
}

TEST(SafetyFilter, JointSpeedsShareOneScaleFactor) {
  Fixture f(JointStagesOnly(), Deg(0, 0, 0, 0, 90, 0));
  MotionRequest r;
  r.kind = MotionKind::kJointVelocity;
  r.joint_velocity << 0, 0, 0, 0, 0, 20.0;   // joint 6 limit 450 deg/s
  r.joint_velocity[3] = 10.0;                // joint 4 limit 360 deg/s
  const StepStatus st = f.Step(r);
  const double s = 450.0 * kDeg / 20.0;      // joint 6 is the worst: 7.854 / 20
  EXPECT_NEAR(f.cmd.velocity[5], 20.0 * s, 1e-9);
  EXPECT_NEAR(f.cmd.velocity[3], 10.0 * s, 1e-9);  // same factor: direction kept
  EXPECT_TRUE(st.Has(SafetyCode::kScaledForSpeed));
}

TEST(SafetyFilter, JointLimitAllowsOnlyReleasingMotion) {
  const kinematics::RobotModel robot = Robot();
  Vector6d q = Deg(30, 0, 0, 0, 60, 0);
  q[0] = robot.upper()[0] - 0.01;  // at the stop band of joint 1
  Fixture f(JointStagesOnly(), q);
  StepStatus st = f.Step(JointJog(0, 0.5));
  EXPECT_DOUBLE_EQ(f.cmd.velocity[0], 0.0);
  EXPECT_TRUE(st.Has(SafetyCode::kHaltJointLimit));
  st = f.Step(JointJog(0, -0.5));
  EXPECT_NEAR(f.cmd.velocity[0], -0.5, 1e-9);
  EXPECT_FALSE(st.Has(SafetyCode::kHaltJointLimit));
  // 0.045 rad into the 0.1 rad margin: the ramp allows 45 % of the joint's speed limit
  q[0] = robot.upper()[0] - 0.01 - 0.045;
  Fixture g(JointStagesOnly(), q);
  st = g.Step(JointJog(0, 10.0));
  EXPECT_NEAR(g.cmd.velocity[0], robot.max_velocity()[0] * 0.45, 1e-9);
  EXPECT_TRUE(st.Has(SafetyCode::kScaledForJointLimit));
}

// the braking ramp only tends to zero at the stop: a joint a hair (1e-12 rad) short
// of it has arrived — allowed below standstill (1e-4 rad/s) is a halt, not a scaling
TEST(SafetyFilter, JointArrivedAtItsStopHaltsInsteadOfCreeping) {
  const kinematics::RobotModel robot = Robot();
  Vector6d q = Deg(30, 0, 0, 0, 60, 0);
  q[0] = robot.upper()[0] - 0.01 - 1e-12;  // joint_stop 0.01 rad, 1e-12 rad of room left
  Fixture f(JointStagesOnly(), q);
  const StepStatus st = f.Step(JointJog(0, 0.5));
  EXPECT_EQ(f.cmd.velocity[0], 0.0);
  EXPECT_TRUE(st.Has(SafetyCode::kHaltJointLimit));
  EXPECT_FALSE(st.Has(SafetyCode::kScaledForJointLimit));
}

TEST(SafetyFilter, NonFiniteInputHoldsWithAStatus) {
  Fixture f(Unsmoothed(), Deg(0, 0, 0, 0, 90, 0));
  f.Step(JointJog(0, 0.3));
  const Vector6d q = f.filter.reference();
  MotionRequest r = Twist(0.1, 0, 0);
  r.twist[2] = std::nan("");
  StepStatus st = f.Step(r);
  EXPECT_TRUE(st.Has(SafetyCode::kHaltInvalidInput));
  EXPECT_EQ(f.cmd.velocity, Vector6d::Zero());
  EXPECT_EQ(f.filter.reference(), q);
  st = f.Step(JointJog(2, INFINITY));
  EXPECT_TRUE(st.Has(SafetyCode::kHaltInvalidInput));
  st = f.Step(JointJog(2, 0.1), std::nan(""));
  EXPECT_TRUE(st.Has(SafetyCode::kHaltInvalidInput));
  EXPECT_EQ(f.filter.reference(), q);
}

TEST(SafetyFilter, AHoldIsAControlledStopAlongThePath) {
  // joints 1 and 2 at 0.3 and 0.15 rad/s, then a hold: each cycle the speeds fall
  // by one common factor, the fastest joint by stop_accel dt = 25 * 0.004 = 0.1 rad/s
  SafetyConfig c = Cell();
  c.joint_accel = 1000.0;
  Fixture f(c, Deg(0, 0, 0, 0, 90, 0));
  MotionRequest r;
  r.kind = MotionKind::kJointVelocity;
  r.joint_velocity << 0.3, 0.15, 0, 0, 0, 0;
  c.cartesian_speed = 2.5;   // (not the TCP cap's first-cycle halving)
  Fixture g(c, Deg(0, 0, 0, 0, 90, 0));
  g.Step(r);
  ASSERT_DOUBLE_EQ(g.cmd.velocity[0], 0.3);
  StepStatus st = g.Step(MotionRequest{});
  EXPECT_EQ(st.worst, SafetyCode::kHold);
  EXPECT_NEAR(g.cmd.velocity[0], 0.2, 1e-12);
  EXPECT_NEAR(g.cmd.velocity[1], 0.1, 1e-12);   // the direction is kept
  st = g.Step(MotionRequest{});
  EXPECT_NEAR(g.cmd.velocity[0], 0.1, 1e-12);
  EXPECT_NEAR(g.cmd.velocity[1], 0.05, 1e-12);
  g.Step(MotionRequest{});
  EXPECT_NEAR(g.cmd.velocity.norm(), 0.0, 1e-12);   // at rest after three cycles
  // invalid input stops the same way, and says why
  g.Step(r);
  st = g.Step(JointJog(0, std::nan("")));
  EXPECT_TRUE(st.Has(SafetyCode::kHaltInvalidInput));
  EXPECT_NEAR(g.cmd.velocity[0], 0.2, 1e-12);
}

TEST(SafetyFilter, HoldReportsDisengaged) {
  Fixture f(Unsmoothed(), Deg(0, 0, 0, 0, 90, 0));
  const StepStatus st = f.Step(MotionRequest{});
  EXPECT_EQ(st.worst, SafetyCode::kHold);
  EXPECT_EQ(f.cmd.velocity, Vector6d::Zero());
}

// TCP and flange speeds (m/s) of joint velocity qd at q
double TcpSpeed(const kinematics::RobotModel& m, const Vector6d& q, const Vector6d& qd) {
  return (kinematics::TcpJacobian(m, q).topRows<3>() * qd).norm();
}
double FlangeSpeed(const kinematics::RobotModel& m, const Vector6d& q, const Vector6d& qd) {
  kinematics::ChainFrames f;
  kinematics::ComputeFrames(m, q, &f);
  const Vector6d twist = kinematics::JacobianFromFrames(m, f) * qd;
  const Vector3d lever = f.tool0.translation() - f.tcp.translation();
  return (twist.head<3>() + twist.tail<3>().cross(lever)).norm();
}
// commanded TCP speed (m/s) of the last cycle, at the reference it started from
double TcpSpeed(const Fixture& f) {
  return TcpSpeed(f.filter.model(), f.cmd.position, f.cmd.velocity);
}

TEST(SafetyFilter, CartesianCapIs250MmPerSecond) {
  Fixture f(Unsmoothed(), Deg(0, 20, -10, 0, 60, 0));
  StepStatus st;
  for (int i = 0; i < 40; ++i) st = f.Step(Twist(0.0, 1.0, 0.0));
  // the commanded cap is 250 mm/s less the 3 % tracking headroom: 242.5 mm/s; 40
  // halvings of what is left below it, plus the change of the Jacobian over one 1 mm
  // cycle (the speed is measured at the new reference)
  const double cap = LinearCap(f.filter.config());
  EXPECT_DOUBLE_EQ(cap, 0.2425);
  EXPECT_NEAR(TcpSpeed(f), cap, 1e-3);
  EXPECT_LE(TcpSpeed(f), cap + 1e-3);
  EXPECT_TRUE(st.Has(SafetyCode::kScaledForSpeed));
}

TEST(SafetyFilter, CartesianCapIsApproachedByHalvingTheHeadroom) {
  // from rest the first cycle may reach half the cap, the next half of what is left
  Fixture f(Unsmoothed(), Deg(0, 20, -10, 0, 60, 0));
  const StepStatus st = f.Step(Twist(0.0, 1.0, 0.0));
  const double cap = LinearCap(f.filter.config());
  EXPECT_NEAR(TcpSpeed(f), 0.5 * cap, 1e-9);
  EXPECT_TRUE(st.Has(SafetyCode::kScaledForSpeed));
  // the second cycle: the previous speeds are evaluated at the new reference, so the
  // expected values follow from them rather than from 0.125 exactly; the TCP and the
  // flange (the tool turns by a hair: the damped solve) each approach the cap, and
  // the one nearer to it decides
  const Vector6d qd_prev = f.cmd.velocity;
  const double prev = TcpSpeed(f.filter.model(), f.filter.reference(), qd_prev);
  const double prev_flange = FlangeSpeed(f.filter.model(), f.filter.reference(), qd_prev);
  f.Step(Twist(0.0, 1.0, 0.0));
  const double tcp_ratio = TcpSpeed(f) / (prev + 0.5 * (cap - prev));
  const double flange_ratio = FlangeSpeed(f.filter.model(), f.cmd.position, f.cmd.velocity) /
                              (prev_flange + 0.5 * (cap - prev_flange));
  EXPECT_NEAR(std::max(tcp_ratio, flange_ratio), 1.0, 1e-12);
  EXPECT_NEAR(tcp_ratio, 1.0, 1e-8);
  // a request below the headroom is not touched
  Fixture g(Unsmoothed(), Deg(0, 20, -10, 0, 60, 0));
  const StepStatus slow = g.Step(Twist(0.0, 0.1, 0.0));
  EXPECT_NEAR(TcpSpeed(g), 0.1, 1e-9);
  EXPECT_FALSE(slow.Has(SafetyCode::kScaledForSpeed));
}

TEST(SafetyFilter, DampingGrowsTowardTheSingularity) {
  Fixture f(Cell(), Deg(0, 0, 0, 0, 90, 0));
  EXPECT_DOUBLE_EQ(f.filter.Damping(0.05), 0.0);
  EXPECT_DOUBLE_EQ(f.filter.Damping(0.04), 0.0);
  EXPECT_DOUBLE_EQ(f.filter.Damping(0.02), 0.05 * std::sqrt(0.75));
  EXPECT_DOUBLE_EQ(f.filter.Damping(0.0), 0.05);
}

TEST(SafetyFilter, WristSingularityIsCrossedNotHalted) {
  SafetyConfig c = Cell();
  c.zones_enabled = false;
  Fixture f(c, Deg(0, 10, -20, 0, 1.0, 0));   // joint 5 inside its 3 deg band
  StepStatus st = f.Step(Twist(0.0, 0.0, -0.05));
  EXPECT_TRUE(st.Has(SafetyCode::kCrossingSingularity));
  EXPECT_TRUE(st.Has(SafetyCode::kScaledForSingularity));
  // it leaves the band within bounded time and within the joint's speed limit
  int cycles = 1;
  double max_speed = 0.0;
  while (std::abs(f.filter.reference()[4]) < 3.0 * kDeg && cycles < 1000) {
    f.Step(Twist(0.0, 0.0, -0.05));
    max_speed = std::max(max_speed, std::abs(f.cmd.velocity[4]));
    ++cycles;
  }
  // from rest at 8 rad/s^2 up to 0.8 rad/s: out of a 6 deg band in under 0.2 s
  EXPECT_LT(cycles * kPeriod, 0.2);
  EXPECT_LE(max_speed, f.filter.model().max_velocity()[4]);
}

TEST(SafetyFilter, ElbowTurnaroundStopsOutsideTheBandNotOnItsEdge) {
  // reaching outward along an almost stretched arm: joint 3 crosses -90 deg once,
  // then the motion turns (the arm can reach no farther) and the band acts as a
  // limit whose stop lies 0.5 deg outside it
  SafetyConfig c = Cell();
  c.zones_enabled = false;
  Fixture f(c, Deg(0, 45, -88, 0, 100, 0));   // joint 3 2 deg inside its band
  const double band = 3.0 * kDeg, stop = 3.5 * kDeg, angle = -90.0 * kDeg;
  int in_band = 0, longest = 0, exits = 0, entries = 0;
  bool was_in = true;
  double off = 0.0;
  for (int i = 0; i < 500; ++i) {
    f.Step(Twist(0.17, 0.0, 0.17));
    off = std::abs(f.filter.reference()[2] - angle);
    const bool in = off < band;
    in_band = in ? in_band + 1 : 0;
    longest = std::max(longest, in_band);
    if (was_in && !in) ++exits;
    if (!was_in && in) ++entries;
    was_in = in;
    EXPECT_LE(std::abs(f.cmd.velocity[2]), f.filter.model().max_velocity()[2]);
  }
  EXPECT_EQ(exits, 1);
  EXPECT_EQ(entries, 0);
  // out within 0.105 rad / 0.4 rad/s + 0.4 / 8 s = 0.31 s of the crossing speed
  EXPECT_LE(longest * kPeriod, 0.31);
  // still pushed outward, it rests at the stop 0.5 deg outside the band, not on
  // the band's edge; the acceleration stage may keep one cycle's change (8 rad/s^2
  // x 4 ms) more speed than the brake allows, which carries it at most 8 x 0.004^2
  // = 1.3e-4 rad past the stop, still 0.0086 rad outside the band
  EXPECT_GE(off, stop - 1.3e-4);
  EXPECT_GT(off, band + 0.008);
}

TEST(SafetyFilter, CrossingOffStallsInTheBand) {
  SafetyConfig c = Cell();
  c.zones_enabled = false;
  c.crossing_enabled = false;
  Fixture f(c, Deg(0, 10, -20, 0, 0.2, 0));
  const StepStatus st = f.Step(Twist(0.0, 0.0, -0.05));
  EXPECT_FALSE(st.Has(SafetyCode::kCrossingSingularity));
}

TEST(SafetyFilter, WallHaltsApproachAndLetsTheTcpSlide) {
  // tool pointing down, TCP just above the table guard's stop line
  const kinematics::RobotModel robot = Robot();
  SafetyConfig c = Unsmoothed();
  c.shapes.clear();   // the TCP stage alone
  c.boxes.clear();
  Vector6d q = Deg(0, 0, 0, 0, 90, 0);
  Fixture f(c, q);
  const double z = f.filter.tcp_position().z();
  ASSERT_GT(z, 0.3);
  // move the wall to 1 mm + stop below the TCP
  for (Wall& w : c.walls)
    if (w.name == "table") w.point.z() = z - 0.002 - 0.001;
  Fixture g(c, q);
  StepStatus st = g.Step(Twist(0.1, 0.0, -0.2));
  const Matrix6d j = kinematics::TcpJacobian(robot, g.cmd.position);
  const Vector3d v = j.topRows<3>() * g.cmd.velocity;
  // 1 mm of room: ramp allows 0.25 * 0.001 / 0.05 = 5 mm/s downward
  EXPECT_NEAR(v.z(), -0.005, 1e-4);
  EXPECT_NEAR(v.x(), 0.1, 2e-3);   // sliding along the wall stays free
  EXPECT_TRUE(st.Has(SafetyCode::kScaledForWall));
}

// one shape of the cell by name, every other shape, wall and box removed
SafetyConfig OneShape(const std::string& name) {
  SafetyConfig c = Unsmoothed();
  c.self_collision_enabled = false;
  c.walls.clear();
  c.boxes.clear();
  std::vector<Shape> kept;
  for (const Shape& s : c.shapes)
    if (s.name == name) kept.push_back(s);
  c.shapes = kept;
  return c;
}

TEST(SafetyFilter, ShapesRigidWithTheToolAreOnLinkSixOrCentredOnTheWrist) {
  SafetyConfig c = Cell();
  // a shape of link 5 off joint 6's axis turns with joint 6's axis, not with the tool
  Shape off_axis;
  off_axis.name = "off_axis";
  off_axis.link = 4;
  off_axis.a = off_axis.b = Vector3d(0.0, 0.05, 0.0);
  c.shapes.push_back(off_axis);
  SafetyFilter f;
  f.Configure(Robot(), c, kPeriod);
  for (std::size_t k = 0; k < c.shapes.size(); ++k) {
    const Shape& s = c.shapes[k];
    // link_5's boxes are centred on the wrist centre, on joint 6's axis
    const bool expected = (s.link == 5 || s.link == 4) && s.name != "off_axis";
    EXPECT_EQ(f.shape_rigid_with_tool(static_cast<int>(k)), expected) << s.name;
  }
}

TEST(SafetyFilter, ToolShapeAtAWallStopsByTranslationKeepingTheToolOrientation) {
  // tool level (the safety_wall_ceiling pose); only the gripper box and a ceiling
  // 12 mm above its top face: 10 mm of room past the 2 mm stop, so the ramp allows
  // 0.25 * 0.010 / 0.050 = 50 mm/s toward the wall
  const kinematics::RobotModel robot = Robot();
  const Vector6d q = Deg(0, -20, -5, 0, 25, 0);
  SafetyConfig c = OneShape("gripper");
  ASSERT_EQ(c.shapes.size(), 1u);
  kinematics::ChainFrames frames;
  kinematics::ComputeFrames(robot, q, &frames);
  PlacedShape box;
  PlaceShape(c.shapes[0], frames.joint[5], &box);
  const double top = -ShapePlane(box, Vector3d::Zero(), Vector3d(0, 0, -1)).distance;
  Wall ceiling;
  ceiling.name = "ceiling";
  ceiling.point = Vector3d(0.0, 0.0, top + 0.012);
  ceiling.normal = Vector3d(0.0, 0.0, -1.0);
  c.walls.push_back(ceiling);
  Fixture f(c, q);
  // the top face is level: its four corners are constraints, met by one translation
  EXPECT_EQ(f.filter.num_constraints(), 4);
  // 100 mm/s along the wall, 100 mm/s into it (under the first cycle's 125 mm/s
  // cap approach once the approach is cut to 50 mm/s)
  const StepStatus st = f.Step(Twist(0.1, 0.0, 0.1));
  const Matrix6d j = kinematics::TcpJacobian(robot, f.cmd.position);
  const Vector6d twist = j * f.cmd.velocity;
  EXPECT_NEAR(twist[0], 0.1, 1e-9);    // sliding along the wall stays free
  EXPECT_NEAR(twist[1], 0.0, 1e-9);
  EXPECT_NEAR(twist[2], 0.05, 1e-9);   // only the approach beyond the ramp is removed
  EXPECT_NEAR(twist.tail<3>().norm(), 0.0, 1e-9);  // the tool does not turn
  EXPECT_TRUE(st.Has(SafetyCode::kScaledForWall));
}

TEST(SafetyFilter, ForearmShapeKeepsTheLeastChangeOfTheJointVelocity) {
  // the forearm capsule (link_3, r 55 mm) under a keep-out box over its highest
  // point: 4 mm of clearance past the 10 mm box clearance, so 2 mm of room past the
  // stop and 0.25 * 0.002 / 0.050 = 10 mm/s of approach allowed; the projection
  // along g = Jp^T n at that point is kept for it
  const kinematics::RobotModel robot = Robot();
  const Vector6d q = Deg(0, -20, -5, 0, 25, 0);
  SafetyConfig c = OneShape("link_3");
  ASSERT_EQ(c.shapes.size(), 1u);
  kinematics::ChainFrames frames;
  kinematics::ComputeFrames(robot, q, &frames);
  // link 3 leans back 25 deg: its outer end is the highest
  const Vector3d top = frames.joint[2] * c.shapes[0].b + Vector3d(0, 0, 0.055);
  KeepOutBox lid;
  lid.name = "lid";
  lid.min = top + Vector3d(-0.05, -0.05, 0.010 + 0.004);
  lid.max = top + Vector3d(0.05, 0.05, 0.2);
  c.boxes.push_back(lid);
  Fixture f(c, q);
  ASSERT_EQ(f.filter.num_constraints(), 1);
  const MotionRequest up = Twist(0.0, 0.0, 0.1);
  f.Step(up);
  // what the stage must have done, from the DLS solution and the constraint
  const Matrix6d j = kinematics::TcpJacobian(robot, q);
  const Vector6d qd0 = kinematics::DampedLeastSquares(j, up.twist, 0.0);
  const Vector6d g =
      kinematics::PointJacobian(robot, frames, 2, top).transpose() * Vector3d(0, 0, -1);
  const double deficit = -0.010 - g.dot(qd0);
  ASSERT_GT(deficit, 0.0);  // the request does push the forearm up too fast
  const Vector6d expected = qd0 + g * (deficit / g.squaredNorm());
  for (int i = 0; i < kNumJoints; ++i) EXPECT_NEAR(f.cmd.velocity[i], expected[i], 1e-9) << i;
  EXPECT_NEAR(g.dot(f.cmd.velocity), -0.010, 1e-9);
}

TEST(SafetyFilter, ZonesKeepTheWholeArmsClearanceWhileJogging) {
  // jog joint 1 so the arm swings toward the left wall: every shape must stop
  Fixture f(Cell(), Deg(30, 0, 0, 0, 90, 0));
  ASSERT_GT(f.filter.zone_clearance(), 0.05);
  double min_clear = 1.0;
  StepStatus st;
  for (int i = 0; i < 2000; ++i) {
    st = f.Step(JointJog(0, 1.0));
    min_clear = std::min(min_clear, f.filter.zone_clearance());
  }
  EXPECT_TRUE(st.Has(SafetyCode::kScaledForWall) || st.Has(SafetyCode::kHaltWall));
  EXPECT_LT(std::abs(f.cmd.velocity[0]), 1e-3);  // it came to a stop
  EXPECT_GE(min_clear, f.filter.config().wall_stop - 1e-6);
  EXPECT_LT(min_clear, f.filter.config().wall_stop + 1e-3);  // and it got there
}

TEST(SafetyFilter, SelfCollisionStopsBeforeContactAndSeparatingIsFree) {
  // fold the gripper toward the forearm: joint 5 up with joint 6 turned 90 deg
  Fixture f(Cell(), Deg(0, 0, -40, 0, 70, 90));
  ASSERT_GT(f.filter.self_clearance(), f.filter.config().self_margin);
  double min_clear = 1.0;
  StepStatus st;
  for (int i = 0; i < 1500; ++i) {
    st = f.Step(JointJog(4, 1.0));
    min_clear = std::min(min_clear, f.filter.self_clearance());
  }
  EXPECT_TRUE(st.Has(SafetyCode::kScaledForCollision) || st.Has(SafetyCode::kHaltCollision));
  EXPECT_LT(std::abs(f.cmd.velocity[4]), 1e-3);  // it came to a stop
  EXPECT_GE(min_clear, f.filter.config().self_stop - 1e-6);
  EXPECT_LT(f.filter.reference()[4], f.filter.model().upper()[4] - 0.011);  // before the limit
  // unfolding is never limited by the self-collision stage (0.4 rad/s: under the
  // first cycle's half of the tool's 0.97 rad/s rotation cap)
  SafetyConfig c = Unsmoothed();
  Fixture g(c, f.filter.reference());
  st = g.Step(JointJog(4, -0.4));
  // (to the rounding of the position reference's round trip: (q + v dt - q) / dt)
  EXPECT_NEAR(g.cmd.velocity[4], -0.4, 1e-12);
  EXPECT_EQ(st.worst, SafetyCode::kOk);
  EXPECT_FALSE(st.Has(SafetyCode::kHaltCollision));
}

TEST(SafetyFilter, SelfCollisionOffLetsTheFoldReachTheJointLimit) {
  SafetyConfig c = Cell();
  c.self_collision_enabled = false;
  Fixture f(c, Deg(0, 0, -40, 0, 70, 90));
  for (int i = 0; i < 1500; ++i) f.Step(JointJog(4, 1.0));
  EXPECT_LT(f.filter.self_clearance(), 0.0);  // the shapes overlap: nothing stopped it
}

// The grip rules over the cube (models/cell_safety.yaml: box x 0.525..0.575,
// y +-25 mm, z 0.20..0.25, graspable). Start [0, 15, -15, 0, 90, 0]: tool straight
// down, TCP over the cube's centre line at 0.475 m; the fingers close along base y.
struct OverTheCube : Fixture {
  explicit OverTheCube(double gripper, double joint1_deg = 0.0)
      : Fixture(Cell(), Deg(joint1_deg, 15, -15, 0, 90, 0), gripper) {}
  // 200 mm/s straight down for 6 s: far past every stop
  void JogDown() {
    for (int i = 0; i < 1500; ++i) Step(Twist(0.0, 0.0, -0.2));
  }
  static constexpr int kCube = 2;   // the cube's index among the config's boxes
};

TEST(SafetyFilter, ClosedGripperStopsAboveTheCube) {
  OverTheCube f(1.0);
  ASSERT_EQ(f.filter.config().boxes[OverTheCube::kCube].name, "box");
  EXPECT_FALSE(f.filter.holding(OverTheCube::kCube));
  f.JogDown();
  // the inner finger boxes (their tips 17.5 mm past the TCP) keep 10 mm + the 2 mm
  // stop from the box top at 0.25 m: TCP at 0.25 + 0.012 + 0.0175 = 0.2795 m
  EXPECT_NEAR(f.filter.tcp_position().z(), 0.2795, 1e-3);
  EXPECT_FALSE(f.filter.holding(OverTheCube::kCube));
}

TEST(SafetyFilter, OpenGripperEnclosesTheCubeAndHoldsItOnceClosed) {
  OverTheCube f(0.0);
  f.JogDown();
  // the outer finger boxes (y 29..54 mm) pass the cube's sides 4 mm away and stop
  // their tips 2 mm above the table wall (0.22 m): TCP at 0.22 + 0.002 + 0.0175
  EXPECT_NEAR(f.filter.tcp_position().z(), 0.2395, 1e-3);
  // nothing pushed the tool sideways toward a finger (the damped solve drifts ~20 um)
  EXPECT_NEAR(f.filter.tcp_position().y(), 0.0, 1e-4);
  EXPECT_FALSE(f.filter.holding(OverTheCube::kCube));
  // close: the inner finger travel overlaps the box, so it holds
  MotionRequest grab;
  grab.kind = MotionKind::kJointVelocity;
  grab.gripper = GripperCommand::kGrab;
  f.Step(grab);
  EXPECT_TRUE(f.filter.holding(OverTheCube::kCube));
  // and may lift it: 100 mm up at 200 mm/s, no box stage in the way
  for (int i = 0; i < 150; ++i) f.Step(Twist(0.0, 0.0, 0.2));
  EXPECT_GT(f.filter.tcp_position().z(), 0.2395 + 0.1);
  EXPECT_TRUE(f.filter.holding(OverTheCube::kCube));
  // opening lets go: the box at the cube's home keeps out a closed gripper again
  MotionRequest release = grab;
  release.gripper = GripperCommand::kRelease;
  f.Step(release);
  EXPECT_FALSE(f.filter.holding(OverTheCube::kCube));
  f.Step(grab);   // closed well above the cube: not holding
  EXPECT_FALSE(f.filter.holding(OverTheCube::kCube));
  f.JogDown();
  EXPECT_NEAR(f.filter.tcp_position().z(), 0.2795, 1e-3);
}

TEST(SafetyFilter, OpenFingerOverTheCubeStopsOnItByTheWallStopAlone) {
  // joint 1 at 3.17 deg puts the TCP 30 mm to +y (0.543 m x sin 3.17 deg): the right
  // finger's outer box (y -54..-29 mm from the TCP) comes down at y -24..+1 mm, over
  // the cube
  OverTheCube f(0.0, 3.17);
  ASSERT_NEAR(f.filter.tcp_position().y(), 0.030, 5e-4);
  f.JogDown();
  // it keeps the 2 mm stop only from the box top (0.25 m): its tip at 0.252 m, the
  // TCP 17.5 mm above it at 0.2695 m
  EXPECT_NEAR(f.filter.tcp_position().z(), 0.2695, 1e-3);
}

}  // namespace
}  // namespace handjog::safety
