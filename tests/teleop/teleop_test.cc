#include "teleop/teleop.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace handjog::teleop {
namespace {

constexpr TimeNs kCycleNs = 4'000'000;  // 250 Hz control cycle
const Vector3d kOrigin(0.0, 0.2, 0.0);

// a fresh frame with both hands tracked and a sphere at `center`, `rotation`
Gestures Hands(const Vector3d& center, const Vector3d& rotation = Vector3d::Zero(),
               double size = 0.15) {
  Gestures g;
  g.frame_fresh = true;
  g.tracking = true;
  g.sphere.valid = true;
  g.sphere.center = center;
  g.sphere.rotation = rotation;
  g.sphere.size = size;
  return g;
}

Gestures Clap(const Vector3d& center, const Vector3d& rotation = Vector3d::Zero()) {
  Gestures g = Hands(center, rotation);
  g.clap = true;
  return g;
}

// no hands: a fresh frame without tracking
Gestures NoHands() {
  Gestures g;
  g.frame_fresh = true;
  return g;
}

class TeleopTest : public ::testing::Test {
 protected:
  // modulation off unless a test turns it on, so speeds are the bare products
  void SetUp() override {
    config_.sphere_modulation = false;
    Configure(TeleopMode::kLinear, 0);
  }
  void Configure(TeleopMode mode, int joint) { teleop_.Configure(config_, mode, joint); }
  MotionRequest Step(const Gestures& g) {
    now_ += kCycleNs;
    return teleop_.Update(g, now_, false);
  }
  // clap at the origin: engaged, origin captured
  void Engage(const Vector3d& rotation = Vector3d::Zero()) {
    Step(Clap(kOrigin, rotation));
    ASSERT_TRUE(teleop_.engaged());
  }

  TeleopConfig config_;
  Teleop teleop_;
  TimeNs now_ = 0;
};

void ExpectHold(const MotionRequest& r) {
  EXPECT_EQ(r.kind, MotionKind::kHold);
  EXPECT_EQ(r.twist, Vector6d::Zero());
  EXPECT_EQ(r.joint_velocity, Vector6d::Zero());
  EXPECT_EQ(r.gripper, GripperCommand::kNone);
}

TEST_F(TeleopTest, NotEngagedHolds) {
  EXPECT_FALSE(teleop_.engaged());
  const MotionRequest r = Step(Hands(kOrigin + Vector3d(0.0, 0.0, 0.3)));
  ExpectHold(r);
  EXPECT_EQ(teleop_.speed_scale(), 0.0);
}

TEST_F(TeleopTest, ClapEngagesAndCapturesTheOrigin) {
  const Vector3d center(0.05, 0.25, -0.03);
  const Vector3d rotation(0.1, -0.2, 0.3);
  const MotionRequest r = Step(Clap(center, rotation));
  EXPECT_TRUE(teleop_.engaged());
  EXPECT_EQ(teleop_.origin_center(), center);
  EXPECT_EQ(teleop_.origin_rotation(), rotation);
  // at the origin: a zero twist, not a hold
  EXPECT_EQ(r.kind, MotionKind::kTwist);
  EXPECT_EQ(r.twist, Vector6d::Zero());
  // motion is relative to the captured origin
  const MotionRequest m = Step(Hands(center + Vector3d(0.0, 0.0, 0.101), rotation));
  EXPECT_EQ(m.twist[0], 0.040);
}

TEST_F(TeleopTest, ClapNeedsAValidSphereToEngage) {
  Gestures g = Clap(kOrigin);
  g.sphere.valid = false;
  Step(g);
  EXPECT_FALSE(teleop_.engaged());
  g = Clap(kOrigin);
  g.tracking = false;
  Step(g);
  EXPECT_FALSE(teleop_.engaged());
}

TEST_F(TeleopTest, SecondClapDisengages) {
  Engage();
  EXPECT_EQ(Step(Hands(kOrigin + Vector3d(0.0, 0.0, 0.2))).kind, MotionKind::kTwist);
  ExpectHold(Step(Clap(kOrigin + Vector3d(0.0, 0.0, 0.2))));
  EXPECT_FALSE(teleop_.engaged());
  ExpectHold(Step(Hands(kOrigin + Vector3d(0.0, 0.0, 0.2))));
  // a third clap engages again, at the new origin
  Step(Clap(kOrigin + Vector3d(0.0, 0.0, 0.2)));
  EXPECT_TRUE(teleop_.engaged());
  EXPECT_EQ(teleop_.origin_center(), kOrigin + Vector3d(0.0, 0.0, 0.2));
}

TEST_F(TeleopTest, DeadBandEdges) {
  Engage();
  MotionRequest r = Step(Hands(Vector3d(0.0, 0.2, 0.099)));
  EXPECT_EQ(r.kind, MotionKind::kTwist);
  EXPECT_EQ(r.twist, Vector6d::Zero());
  r = Step(Hands(Vector3d(0.0, 0.2, 0.101)));
  EXPECT_EQ(r.twist[0], 0.040);
  r = Step(Hands(Vector3d(0.0, 0.2, -0.101)));
  EXPECT_EQ(r.twist[0], -0.040);
  // rotation band +-0.5 rad
  r = Step(Hands(kOrigin, Vector3d(0.0, 0.0, 0.499)));
  EXPECT_EQ(r.twist, Vector6d::Zero());
  r = Step(Hands(kOrigin, Vector3d(0.0, 0.0, 0.501)));
  EXPECT_EQ(r.twist[3], 0.1);
  // speed does not grow with distance
  r = Step(Hands(Vector3d(0.0, 0.2, 0.5)));
  EXPECT_EQ(r.twist[0], 0.040);
}

struct AxisCase {
  const char* name;
  Vector3d translation;  // sensor frame offset of the sphere centre (m)
  Vector3d rotation;     // sphere angle offsets: pitch, yaw, roll (rad)
  int axis;              // robot twist index expected to move
  double value;          // its expected value
};

class TeleopAxisTest : public TeleopTest, public ::testing::WithParamInterface<AxisCase> {};

TEST_P(TeleopAxisTest, EachAxisMapsWithItsSign) {
  const AxisCase& c = GetParam();
  Engage();
  const MotionRequest r = Step(Hands(kOrigin + c.translation, c.rotation));
  ASSERT_EQ(r.kind, MotionKind::kTwist);
  Vector6d expected = Vector6d::Zero();
  expected[c.axis] = c.value;
  EXPECT_EQ(r.twist, expected) << r.twist.transpose();
}

const Vector3d kZero = Vector3d::Zero();

INSTANTIATE_TEST_SUITE_P(
    Axes, TeleopAxisTest,
    ::testing::Values(
        // robot X <- sensor Z (toward the user)
        AxisCase{"XPlus", Vector3d(0, 0, 0.15), kZero, 0, 0.040},
        AxisCase{"XMinus", Vector3d(0, 0, -0.15), kZero, 0, -0.040},
        // robot Y <- sensor X (right)
        AxisCase{"YPlus", Vector3d(0.15, 0, 0), kZero, 1, 0.040},
        AxisCase{"YMinus", Vector3d(-0.15, 0, 0), kZero, 1, -0.040},
        // robot Z <- sensor Y (up)
        AxisCase{"ZPlus", Vector3d(0, 0.15, 0), kZero, 2, 0.040},
        AxisCase{"ZMinus", Vector3d(0, -0.15, 0), kZero, 2, -0.040},
        // robot rotX <- roll (about sensor Z)
        AxisCase{"RotXPlus", kZero, Vector3d(0, 0, 0.6), 3, 0.1},
        AxisCase{"RotXMinus", kZero, Vector3d(0, 0, -0.6), 3, -0.1},
        // robot rotY <- pitch (about sensor X)
        AxisCase{"RotYPlus", kZero, Vector3d(0.6, 0, 0), 4, 0.1},
        AxisCase{"RotYMinus", kZero, Vector3d(-0.6, 0, 0), 4, -0.1},
        // robot rotZ <- minus yaw (about sensor Y)
        AxisCase{"RotZFromYawPlus", kZero, Vector3d(0, 0.6, 0), 5, -0.1},
        AxisCase{"RotZFromYawMinus", kZero, Vector3d(0, -0.6, 0), 5, 0.1}),
    [](const ::testing::TestParamInfo<AxisCase>& info) { return std::string(info.param.name); });

TEST_F(TeleopTest, SeveralAxesAtOnce) {
  Engage();
  const MotionRequest r =
      Step(Hands(kOrigin + Vector3d(0.2, -0.2, 0.2), Vector3d(-0.7, 0.0, 0.7)));
  Vector6d expected;
  expected << 0.040, 0.040, -0.040, 0.1, -0.1, 0.0;
  EXPECT_EQ(r.twist, expected);
}

TEST_F(TeleopTest, RotationOffsetWrapsAcrossPi) {
  // origin roll near +pi, hands rolled a little further: a small offset, no motion
  Engage(Vector3d(0.0, 0.0, 3.0));
  MotionRequest r = Step(Hands(kOrigin, Vector3d(0.0, 0.0, -3.0)));
  EXPECT_EQ(r.twist, Vector6d::Zero());  // offset 2 pi - 6 = 0.283 rad
  r = Step(Hands(kOrigin, Vector3d(0.0, 0.0, -2.5)));
  EXPECT_EQ(r.twist[3], 0.1);  // offset 0.783 rad
}

TEST_F(TeleopTest, DisabledDimensionsAreZero) {
  config_.dimension_enabled[static_cast<int>(Dimension::kTransY)] = false;
  config_.dimension_enabled[static_cast<int>(Dimension::kRotZ)] = false;
  Configure(TeleopMode::kLinear, 0);
  Engage();
  const MotionRequest r =
      Step(Hands(kOrigin + Vector3d(0.2, 0.0, 0.2), Vector3d(0.0, 0.7, 0.0)));
  Vector6d expected;
  expected << 0.040, 0.0, 0.0, 0.0, 0.0, 0.0;
  EXPECT_EQ(r.twist, expected);
}

TEST_F(TeleopTest, SpeedOptionFactors) {
  const struct {
    SpeedOption option;
    double linear;
    double angular;
  } cases[] = {{SpeedOption::kSlow, 0.020, 0.05},
               {SpeedOption::kMedium, 0.040, 0.1},
               {SpeedOption::kFast, 0.040 * 3.0, 0.1 * 3.0}};
  for (const auto& c : cases) {
    config_.speed = c.option;
    Configure(TeleopMode::kLinear, 0);
    Engage();
    const MotionRequest r = Step(Hands(kOrigin + Vector3d(0.0, 0.15, 0.0), Vector3d(0.6, 0, 0)));
    EXPECT_EQ(r.twist[2], c.linear);
    EXPECT_EQ(r.twist[4], c.angular);
  }
  EXPECT_DOUBLE_EQ(0.040 * 3.0, 0.12);
  EXPECT_EQ(teleop_.speed_scale(), 3.0);
}

TEST_F(TeleopTest, ModulationWithA300mmSphereDoublesSpeed) {
  config_.sphere_modulation = true;
  Configure(TeleopMode::kLinear, 0);
  Engage();
  const Vector3d offset(0.0, 0.0, 0.15);
  MotionRequest r = Step(Hands(kOrigin + offset, Vector3d::Zero(), 0.300));
  EXPECT_EQ(r.twist[0], 0.080);
  EXPECT_EQ(teleop_.speed_scale(), 2.0);
  r = Step(Hands(kOrigin + offset, Vector3d::Zero(), 0.150));
  EXPECT_EQ(r.twist[0], 0.040);
  EXPECT_EQ(teleop_.speed_scale(), 1.0);
  r = Step(Hands(kOrigin + offset, Vector3d::Zero(), 0.075));
  EXPECT_EQ(r.twist[0], 0.020);
}

TEST_F(TeleopTest, ModulationOffIgnoresSphereSize) {
  Engage();
  const MotionRequest r = Step(Hands(kOrigin + Vector3d(0.0, 0.0, 0.15), Vector3d::Zero(), 0.3));
  EXPECT_EQ(r.twist[0], 0.040);
  EXPECT_EQ(teleop_.speed_scale(), 1.0);
}

TEST_F(TeleopTest, JointModeBothSigns) {
  Configure(TeleopMode::kJoint, 2);
  EXPECT_EQ(teleop_.mode(), TeleopMode::kJoint);
  EXPECT_EQ(teleop_.selected_joint(), 2);
  Engage();
  // tilted up: positive joint velocity
  MotionRequest r = Step(Hands(kOrigin, Vector3d(0.6, 0.0, 0.0)));
  EXPECT_EQ(r.kind, MotionKind::kJointVelocity);
  Vector6d expected = Vector6d::Zero();
  expected[2] = 0.2;
  EXPECT_EQ(r.joint_velocity, expected);
  EXPECT_EQ(r.twist, Vector6d::Zero());
  // tilted down: negative
  r = Step(Hands(kOrigin, Vector3d(-0.6, 0.0, 0.0)));
  EXPECT_EQ(r.joint_velocity[2], -0.2);
  // inside +-0.5 rad, and any translation or other rotation: still
  r = Step(Hands(kOrigin + Vector3d(0.3, 0.3, 0.3), Vector3d(0.49, 1.0, 1.0)));
  EXPECT_EQ(r.kind, MotionKind::kJointVelocity);
  EXPECT_EQ(r.joint_velocity, Vector6d::Zero());
}

TEST_F(TeleopTest, JointModePitchIsRelativeToTheOrigin) {
  Configure(TeleopMode::kJoint, 0);
  Engage(Vector3d(0.3, 0.0, 0.0));
  EXPECT_EQ(Step(Hands(kOrigin, Vector3d(0.6, 0.0, 0.0))).joint_velocity[0], 0.0);
  EXPECT_EQ(Step(Hands(kOrigin, Vector3d(0.9, 0.0, 0.0))).joint_velocity[0], 0.2);
  EXPECT_EQ(Step(Hands(kOrigin, Vector3d(-0.3, 0.0, 0.0))).joint_velocity[0], -0.2);
}

TEST_F(TeleopTest, JointSpeedFactorsAndModulation) {
  const struct {
    SpeedOption option;
    double qd;
  } cases[] = {{SpeedOption::kSlow, 0.1}, {SpeedOption::kMedium, 0.2}, {SpeedOption::kFast, 0.2 * 1.5}};
  for (const auto& c : cases) {
    config_.speed = c.option;
    Configure(TeleopMode::kJoint, 5);
    Engage();
    const MotionRequest r = Step(Hands(kOrigin, Vector3d(0.6, 0.0, 0.0)));
    EXPECT_EQ(r.joint_velocity[5], c.qd);
  }
  EXPECT_DOUBLE_EQ(0.2 * 1.5, 0.3);
  config_.speed = SpeedOption::kMedium;
  config_.sphere_modulation = true;
  Configure(TeleopMode::kJoint, 5);
  Engage();
  EXPECT_EQ(Step(Hands(kOrigin, Vector3d(0.6, 0.0, 0.0), 0.3)).joint_velocity[5], 0.4);
}

TEST_F(TeleopTest, NotEngagedInJointModeHolds) {
  Configure(TeleopMode::kJoint, 4);
  const MotionRequest r = Step(Hands(kOrigin));
  ExpectHold(r);
}

TEST_F(TeleopTest, LeftFistStopsButKeepsEngagement) {
  Engage();
  Gestures g = Hands(kOrigin + Vector3d(0.0, 0.0, 0.2));
  g.left_fist = true;
  // a zero twist (the safety layer brakes smoothly), no gripper command while level
  const MotionRequest stop = Step(g);
  EXPECT_EQ(stop.kind, MotionKind::kTwist);
  EXPECT_EQ(stop.twist, Vector6d::Zero());
  EXPECT_EQ(stop.gripper, GripperCommand::kNone);
  EXPECT_TRUE(teleop_.engaged());
  EXPECT_EQ(teleop_.speed_scale(), 0.0);
  g.left_fist = false;
  EXPECT_EQ(Step(g).twist[0], 0.040);
  // the right fist does not stop a jog mode
  g.right_fist = true;
  EXPECT_EQ(Step(g).twist[0], 0.040);
}

TEST_F(TeleopTest, TrackingLossHoldsThenDisengagesAfter2500ms) {
  Engage();
  const Gestures moving = Hands(kOrigin + Vector3d(0.0, 0.0, 0.2));
  ASSERT_EQ(Step(moving).twist[0], 0.040);
  // hands leave: hold at once, still engaged
  ExpectHold(Step(NoHands()));
  const TimeNs lost_at = now_;
  EXPECT_TRUE(teleop_.engaged());
  // 2.5 s exactly: still engaged
  EXPECT_EQ(teleop_.Update(NoHands(), lost_at + SecondsToNs(2.5), false).kind, MotionKind::kHold);
  EXPECT_TRUE(teleop_.engaged());
  // just beyond: disengaged
  EXPECT_EQ(teleop_.Update(NoHands(), lost_at + SecondsToNs(2.5) + 1, false).kind, MotionKind::kHold);
  EXPECT_FALSE(teleop_.engaged());
  // hands back: still holding until a new clap
  now_ = lost_at + SecondsToNs(3.0);
  ExpectHold(Step(moving));
  Step(Clap(kOrigin));
  EXPECT_TRUE(teleop_.engaged());
}

TEST_F(TeleopTest, ShortTrackingLossResumesWithTheSameOrigin) {
  Engage();
  const Gestures moving = Hands(kOrigin + Vector3d(0.0, 0.0, 0.2));
  ExpectHold(Step(NoHands()));
  now_ += SecondsToNs(2.0);
  ExpectHold(Step(NoHands()));
  EXPECT_EQ(Step(moving).twist[0], 0.040);
  // the loss timer restarts with each loss
  ExpectHold(Step(NoHands()));
  now_ += SecondsToNs(2.0);
  ExpectHold(Step(NoHands()));
  EXPECT_TRUE(teleop_.engaged());
}

TEST_F(TeleopTest, StaleInputCountsAsTrackingLoss) {
  Engage();
  Gestures silent = Hands(kOrigin + Vector3d(0.0, 0.0, 0.2));
  EXPECT_EQ(Step(silent).twist[0], 0.040);
  // cycles without a fresh frame keep the last gestures while the input is not stale
  silent.frame_fresh = false;
  now_ += kCycleNs;
  EXPECT_EQ(teleop_.Update(silent, now_, false).twist[0], 0.040);
  // the watchdog calls it stale (a silent sensor): hold at once, though the last
  // frame had both hands
  now_ += kCycleNs;
  ExpectHold(teleop_.Update(silent, now_, true));
  const TimeNs lost_at = now_;
  EXPECT_TRUE(teleop_.engaged());
  // stale for 2.5 s exactly: still engaged; just beyond: disengaged by the loss
  ExpectHold(teleop_.Update(silent, lost_at + SecondsToNs(2.5), true));
  EXPECT_TRUE(teleop_.engaged());
  ExpectHold(teleop_.Update(silent, lost_at + SecondsToNs(2.5) + 1, true));
  EXPECT_FALSE(teleop_.engaged());
  EXPECT_EQ(teleop_.notice(), Notice::kDisengagedByLoss);
}

TEST_F(TeleopTest, ConfigureDisengagesAndValidates) {
  Engage();
  Configure(TeleopMode::kJoint, 1);
  EXPECT_FALSE(teleop_.engaged());
  try {
    teleop_.Configure(config_, TeleopMode::kJoint, 6);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "Teleop joint must be 0..5, got 6");
  }
  EXPECT_THROW(teleop_.Configure(config_, TeleopMode::kLinear, -1), std::invalid_argument);
  TeleopConfig bad = config_;
  bad.dead_band_translation_m = -0.1;
  EXPECT_THROW(teleop_.Configure(bad, TeleopMode::kLinear, 0), std::invalid_argument);
}

TEST_F(TeleopTest, DisengageDropsEngagement) {
  Engage();
  teleop_.Disengage();
  EXPECT_FALSE(teleop_.engaged());
  ExpectHold(Step(Hands(kOrigin + Vector3d(0.0, 0.0, 0.2))));
}

}  // namespace
}  // namespace handjog::teleop
