// Teleop beyond the jog axes: menu-driven modes, notices, specular imitation (filter,
// clutch, scaling), the gripper, and the thumb options (lock, plane, switch-off).

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "teleop/teleop.h"

namespace handjog::teleop {
namespace {

constexpr TimeNs kCycleNs = 4'000'000;  // 250 Hz control cycle
constexpr TimeNs kFrameNs = 5'000'000;  // 200 Hz frames
const Vector3d kOrigin(0.0, 0.2, 0.0);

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

Gestures Tap(int finger) {
  Gestures g = Hands(kOrigin);
  g.tap = static_cast<std::int8_t>(finger);
  return g;
}

class ModesTest : public ::testing::Test {
 protected:
  void SetUp() override { config_.sphere_modulation = false; }
  void Configure(TeleopMode mode, int joint = 0) { teleop_.Configure(config_, mode, joint); }
  MotionRequest Step(Gestures g) {
    now_ += kCycleNs;
    if (g.frame_fresh) {
      frame_time_ += kFrameNs;
      g.frame_timestamp = frame_time_;
    }
    return teleop_.Update(g, now_, false);
  }
  void Engage(const Vector3d& center = kOrigin) {
    Gestures g = Hands(center);
    g.clap = true;
    Step(g);
    ASSERT_TRUE(teleop_.engaged());
  }

  TeleopConfig config_;
  Teleop teleop_;
  TimeNs now_ = 0;
  TimeNs frame_time_ = 0;
};

double Alpha(double cutoff_hz) {
  return 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_hz * 0.004);
}

TEST_F(ModesTest, IdleClapTellsTheUserToEnterAMotionMode) {
  Configure(TeleopMode::kIdle);
  EXPECT_EQ(teleop_.menu().current(), MenuId::kMain);
  Gestures clap = Hands(kOrigin);
  clap.clap = true;
  const MotionRequest r = Step(clap);
  EXPECT_EQ(r.kind, MotionKind::kHold);
  EXPECT_FALSE(teleop_.engaged());
  EXPECT_EQ(teleop_.notice(), Notice::kEnterMotionMode);
  EXPECT_STREQ(NoticeText(teleop_.notice()), "enter a motion mode to start (clap ignored)");
  // entering linear commandment clears it; a clap there engages
  Step(Tap(2));
  EXPECT_EQ(teleop_.mode(), TeleopMode::kLinear);
  EXPECT_EQ(teleop_.notice(), Notice::kNone);
  Engage();
  EXPECT_EQ(Step(Hands(kOrigin + Vector3d(0.0, 0.0, 0.2))).twist[0], 0.040);
  // back to the main menu: leaving the mode stops and disengages
  const MotionRequest back = Step(Tap(7));
  EXPECT_EQ(back.kind, MotionKind::kHold);
  EXPECT_FALSE(teleop_.engaged());
  EXPECT_EQ(teleop_.mode(), TeleopMode::kIdle);
}

TEST_F(ModesTest, MenuSelectsEveryMode) {
  Configure(TeleopMode::kIdle);
  Step(Tap(1));
  EXPECT_EQ(teleop_.mode(), TeleopMode::kJoint);
  Step(Tap(7));
  Step(Tap(4));
  EXPECT_EQ(teleop_.mode(), TeleopMode::kImitation);
  Step(Tap(7));
  Step(Tap(0));
  EXPECT_EQ(teleop_.menu().current(), MenuId::kTeaching);
  EXPECT_EQ(teleop_.mode(), TeleopMode::kIdle);
  const MotionRequest r = Step(Tap(0));
  EXPECT_EQ(teleop_.teach_request().action, TeachAction::kRecord);
  EXPECT_EQ(r.kind, MotionKind::kHold);
  // the request lasts one cycle
  Step(Hands(kOrigin));
  EXPECT_EQ(teleop_.teach_request().action, TeachAction::kNone);
}

TEST_F(ModesTest, JointTapSelectsTheJointAndTiltJogsIt) {
  Configure(TeleopMode::kJoint, 0);
  Step(Tap(3));
  EXPECT_EQ(teleop_.selected_joint(), 3);
  Engage();
  MotionRequest r = Step(Hands(kOrigin, Vector3d(0.6, 0.0, 0.0)));
  EXPECT_EQ(r.joint_velocity[3], 0.2);
  // selecting another joint while engaged moves that one
  Step(Tap(5));
  r = Step(Hands(kOrigin, Vector3d(-0.6, 0.0, 0.0)));
  EXPECT_EQ(r.joint_velocity[5], -0.2);
  EXPECT_EQ(r.joint_velocity[3], 0.0);
  EXPECT_TRUE(teleop_.engaged());
}

TEST_F(ModesTest, OptionsMenuChangesTheOptions) {
  Configure(TeleopMode::kIdle);
  Step(Tap(3));  // options
  Step(Tap(0));  // modulation on
  EXPECT_TRUE(teleop_.config().sphere_modulation);
  Step(Tap(4));
  EXPECT_TRUE(teleop_.config().single_dimension_lock);
  Step(Tap(5));
  EXPECT_TRUE(teleop_.config().plane_control);
  Step(Tap(6));
  EXPECT_FALSE(teleop_.config().thumb_gestures);
  Step(Tap(1));  // speed
  Step(Tap(0));
  EXPECT_EQ(teleop_.config().speed, SpeedOption::kSlow);
  EXPECT_TRUE(ItemActive(teleop_.menu().item(0), teleop_.config(), 0));
  EXPECT_FALSE(ItemActive(teleop_.menu().item(1), teleop_.config(), 0));
  Step(Tap(7));
  Step(Tap(2));  // scaling
  Step(Tap(2));
  EXPECT_EQ(teleop_.config().scaling, ImitationScaling::kBig);
  Step(Tap(7));
  Step(Tap(3));  // dimensions
  Step(Tap(2));
  EXPECT_FALSE(teleop_.config().dimension_enabled[2]);
  EXPECT_FALSE(ItemActive(teleop_.menu().item(2), teleop_.config(), 0));
  Step(Tap(2));
  EXPECT_TRUE(teleop_.config().dimension_enabled[2]);
  Step(Tap(7));
  Step(Tap(7));
  EXPECT_EQ(teleop_.menu().current(), MenuId::kMain);
}

TEST(ModeOfMenuTest, OnlyTheThreeMotionMenusMove) {
  EXPECT_EQ(ModeOfMenu(MenuId::kLinear), TeleopMode::kLinear);
  EXPECT_EQ(ModeOfMenu(MenuId::kJointJog), TeleopMode::kJoint);
  EXPECT_EQ(ModeOfMenu(MenuId::kImitation), TeleopMode::kImitation);
  for (MenuId id : {MenuId::kMain, MenuId::kTeaching, MenuId::kOptions, MenuId::kSpeed,
                    MenuId::kScaling, MenuId::kDimensions, MenuId::kActionList})
    EXPECT_EQ(ModeOfMenu(id), TeleopMode::kIdle) << MenuName(id);
}

TEST(NoticeTextTest, EveryNoticeHasItsText) {
  EXPECT_STREQ(NoticeText(Notice::kNone), "");
  EXPECT_STREQ(NoticeText(Notice::kEnterMotionMode), "enter a motion mode to start (clap ignored)");
  EXPECT_STREQ(NoticeText(Notice::kDisengagedByLoss), "hands lost too long: clap to start again");
  EXPECT_STREQ(NoticeText(Notice::kNoGripperInJointMode),
               "no gripper in joint mode: motion stopped");
}

// what the overlay marks "on", item by item, for one set of options
TEST(ItemActiveTest, EveryOptionItemShowsItsState) {
  TeleopConfig c;
  c.speed = SpeedOption::kFast;
  c.scaling = ImitationScaling::kPrecise;
  c.dimension_enabled[4] = false;
  c.single_dimension_lock = true;
  c.plane_control = false;
  c.thumb_gestures = true;
  c.sphere_modulation = false;
  const auto& options = MenuItems(MenuId::kOptions);
  const bool expect_options[8] = {false, false, false, false, true, false, true, false};
  for (int f = 0; f < 8; ++f) EXPECT_EQ(ItemActive(options[f], c, 0), expect_options[f]) << f;
  const auto& speed = MenuItems(MenuId::kSpeed);
  const bool expect_speed[8] = {false, false, true, false, false, false, false, false};
  for (int f = 0; f < 8; ++f) EXPECT_EQ(ItemActive(speed[f], c, 0), expect_speed[f]) << f;
  const auto& scaling = MenuItems(MenuId::kScaling);
  const bool expect_scaling[8] = {true, false, false, false, false, false, false, false};
  for (int f = 0; f < 8; ++f) EXPECT_EQ(ItemActive(scaling[f], c, 0), expect_scaling[f]) << f;
  const auto& dims = MenuItems(MenuId::kDimensions);
  const bool expect_dims[8] = {true, true, true, true, false, true, false, false};
  for (int f = 0; f < 8; ++f) EXPECT_EQ(ItemActive(dims[f], c, 0), expect_dims[f]) << f;
  // joint jog: the selected joint only
  const auto& joints = MenuItems(MenuId::kJointJog);
  for (int f = 0; f < 8; ++f) EXPECT_EQ(ItemActive(joints[f], c, 3), f == 3) << f;
}

TEST_F(ModesTest, ImitationVelocityIsTheFilteredPoseChange) {
  Configure(TeleopMode::kImitation);
  Engage();
  const double a = Alpha(2.0);
  // the first frame after engaging is the reference: nothing moves
  MotionRequest r = Step(Hands(kOrigin));
  EXPECT_EQ(r.kind, MotionKind::kTwist);
  EXPECT_EQ(r.twist, Vector6d::Zero());
  // 1 mm toward the user in one 4 ms cycle: raw 0.25 m/s along robot X, filtered once
  r = Step(Hands(kOrigin + Vector3d(0.0, 0.0, 0.001)));
  EXPECT_DOUBLE_EQ(r.twist[0], a * 0.25);
  // a cycle without a fresh frame adds no motion: raw 0, the filter decays
  Gestures quiet = Hands(kOrigin + Vector3d(0.0, 0.0, 0.001));
  quiet.frame_fresh = false;
  r = Step(quiet);
  EXPECT_DOUBLE_EQ(r.twist[0], a * 0.25 - a * (a * 0.25));
  // hands up 1 mm: robot Z; X raw stays zero
  const double x_prev = r.twist[0];
  r = Step(Hands(kOrigin + Vector3d(0.0, 0.001, 0.001)));
  EXPECT_DOUBLE_EQ(r.twist[0], x_prev - a * x_prev);
  EXPECT_DOUBLE_EQ(r.twist[2], a * (((0.2 + 0.001) - 0.2) / 0.004));
}

TEST_F(ModesTest, ImitationRotationMapsWithItsSign) {
  Configure(TeleopMode::kImitation);
  Engage();
  Step(Hands(kOrigin));
  // yaw +0.01 rad in one 4 ms cycle: raw -2.5 rad/s about robot Z
  const MotionRequest r = Step(Hands(kOrigin, Vector3d(0.0, 0.01, 0.0)));
  EXPECT_DOUBLE_EQ(r.twist[5], Alpha(2.0) * -0.01 / 0.004);
  EXPECT_EQ(r.twist[4], 0.0);
}

// 200 Hz frames in 250 Hz cycles, the sphere jittering +-0.3 mm along sensor z (robot
// X) around a 12 mm move: the commanded displacement (sum of twist * dt) is the hands'
// net displacement from the reference frame to the last one, to rounding, once the
// filter has settled. Holding each frame's velocity for the 1 or 2 cycles it spans
// instead ends 0.03 mm short here, an error that grows as a random walk with time.
TEST_F(ModesTest, ImitationDisplacementSumsToTheHandsDisplacement) {
  Configure(TeleopMode::kImitation);
  TimeNs now = 0;
  auto pose = [](int k) -> Vector3d {
    const double jitter = (k % 2 == 0 ? 0.0003 : -0.0003) * (k % 3 == 0 ? 1.0 : -0.5);
    const double move = k < 60 ? 0.0002 * k : 0.012;
    return kOrigin + Vector3d(0.0, 0.0, move + jitter);
  };
  // engaging clap on the cycle of frame 0; then one cycle every 4 ms, and the latest
  // 5 ms frame since the last cycle, if any, arrives with it
  Gestures g = Hands(pose(0));
  g.clap = true;
  teleop_.Update(g, now, false);
  ASSERT_TRUE(teleop_.engaged());
  int last_frame = 0;
  double sum_x = 0.0, sum_other = 0.0;
  for (int c = 1; c <= 1000; ++c) {
    now += kCycleNs;
    const int frame = static_cast<int>(now / kFrameNs);
    Gestures h = Hands(pose(std::min(frame, 80)));
    h.frame_fresh = frame != last_frame;
    last_frame = frame;
    const MotionRequest r = teleop_.Update(h, now, false);
    sum_x += r.twist[0] * 0.004;
    sum_other += std::abs(r.twist[1]) + std::abs(r.twist[2]);
  }
  // the reference is frame 0 (the clap); the last frame is 80
  EXPECT_NEAR(sum_x, pose(80).z() - pose(0).z(), 1e-12);
  EXPECT_EQ(sum_other, 0.0);
}

TEST_F(ModesTest, ImitationScalingAndModulation) {
  config_.scaling = ImitationScaling::kPrecise;
  Configure(TeleopMode::kImitation);
  Engage();
  Step(Hands(kOrigin));
  MotionRequest r = Step(Hands(kOrigin + Vector3d(0.001, 0.0, 0.0)));
  EXPECT_DOUBLE_EQ(r.twist[1], Alpha(2.0) * 0.25 * 0.5);
  EXPECT_EQ(teleop_.speed_scale(), 0.5);
  config_.scaling = ImitationScaling::kBig;
  config_.sphere_modulation = true;
  config_.imitation_cutoff_hz = 5.0;
  Configure(TeleopMode::kImitation);
  Engage();
  Step(Hands(kOrigin, Vector3d::Zero(), 0.3));
  r = Step(Hands(kOrigin + Vector3d(0.001, 0.0, 0.0), Vector3d::Zero(), 0.3));
  // Big 1.3 times modulation 0.3 / 0.15 = 2 on translation
  EXPECT_DOUBLE_EQ(r.twist[1], Alpha(5.0) * 0.25 * 1.3 * 2.0);
  EXPECT_DOUBLE_EQ(teleop_.speed_scale(), 2.6);
}

TEST_F(ModesTest, RightFistClutchFreezesAndReReferences) {
  Configure(TeleopMode::kImitation);
  Engage();
  Step(Hands(kOrigin));
  EXPECT_GT(Step(Hands(kOrigin + Vector3d(0.0, 0.0, 0.001))).twist[0], 0.0);
  // clutch: frozen while the hands move far
  Gestures g = Hands(kOrigin + Vector3d(0.0, 0.0, 0.05));
  g.right_fist = true;
  MotionRequest r = Step(g);
  EXPECT_EQ(r.kind, MotionKind::kTwist);
  EXPECT_EQ(r.twist, Vector6d::Zero());
  EXPECT_TRUE(teleop_.clutched());
  g.sphere.center = kOrigin + Vector3d(0.0, 0.0, -0.05);
  EXPECT_EQ(Step(g).twist, Vector6d::Zero());
  // release: the first frame is the new reference, no jump; then motion resumes
  r = Step(Hands(kOrigin + Vector3d(0.0, 0.0, -0.04)));
  EXPECT_FALSE(teleop_.clutched());
  EXPECT_EQ(r.twist, Vector6d::Zero());
  r = Step(Hands(kOrigin + Vector3d(0.0, 0.0, -0.039)));
  EXPECT_DOUBLE_EQ(r.twist[0], Alpha(2.0) * ((-0.039 - -0.04) / 0.004));
  EXPECT_TRUE(teleop_.engaged());
}

TEST_F(ModesTest, ImitationReReferencesAfterTrackingLoss) {
  Configure(TeleopMode::kImitation);
  Engage();
  Step(Hands(kOrigin));
  Gestures lost;
  lost.frame_fresh = true;
  EXPECT_EQ(Step(lost).kind, MotionKind::kHold);
  // the hands come back 80 mm away: no jump
  EXPECT_EQ(Step(Hands(kOrigin + Vector3d(0.0, 0.0, 0.08))).twist, Vector6d::Zero());
}

TEST_F(ModesTest, GripperGrabsAndReleasesWithTheRightTilt) {
  Configure(TeleopMode::kLinear);
  Engage(kOrigin);
  Gestures g = Hands(kOrigin + Vector3d(0.0, 0.0, 0.2));  // would jog +X
  g.left_fist = true;
  g.hand_rotation[1] = Vector3d(0.6, 0.0, 0.0);
  MotionRequest r = Step(g);
  EXPECT_EQ(r.kind, MotionKind::kTwist);
  EXPECT_EQ(r.twist, Vector6d::Zero());
  EXPECT_EQ(r.gripper, GripperCommand::kGrab);
  g.hand_rotation[1] = Vector3d(-0.6, 0.0, 0.0);
  r = Step(g);
  EXPECT_EQ(r.gripper, GripperCommand::kRelease);
  g.hand_rotation[1] = Vector3d(0.4, 0.0, 0.0);
  EXPECT_EQ(Step(g).gripper, GripperCommand::kNone);
  // the tilt is relative to the right hand's pitch at the origin
  teleop_.Disengage();
  Gestures c = Hands(kOrigin);
  c.clap = true;
  c.hand_rotation[1] = Vector3d(0.3, 0.0, 0.0);
  Step(c);
  ASSERT_TRUE(teleop_.engaged());
  g.hand_rotation[1] = Vector3d(0.6, 0.0, 0.0);
  EXPECT_EQ(Step(g).gripper, GripperCommand::kNone);
  g.hand_rotation[1] = Vector3d(0.81, 0.0, 0.0);
  EXPECT_EQ(Step(g).gripper, GripperCommand::kGrab);
}

TEST_F(ModesTest, GripperWorksInImitationButNotInJointMode) {
  Configure(TeleopMode::kImitation);
  Engage();
  Gestures g = Hands(kOrigin);
  g.left_fist = true;
  g.hand_rotation[1] = Vector3d(0.6, 0.0, 0.0);
  MotionRequest r = Step(g);
  EXPECT_EQ(r.gripper, GripperCommand::kGrab);
  Configure(TeleopMode::kJoint, 2);
  Engage();
  r = Step(g);
  EXPECT_EQ(r.kind, MotionKind::kHold);
  EXPECT_EQ(r.gripper, GripperCommand::kNone);
  EXPECT_EQ(teleop_.notice(), Notice::kNoGripperInJointMode);
  g.left_fist = false;
  Step(g);
  EXPECT_EQ(teleop_.notice(), Notice::kNone);
}

TEST_F(ModesTest, SingleDimensionLockKeepsTheStrongestAxis) {
  config_.single_dimension_lock = true;
  Configure(TeleopMode::kLinear);
  Engage();
  // robot X offset 150 mm (1.5 bands), robot Z offset 120 mm (1.2 bands)
  Gestures g = Hands(kOrigin + Vector3d(0.0, 0.12, 0.15));
  MotionRequest r = Step(g);
  EXPECT_EQ(r.twist[0], 0.040);
  EXPECT_EQ(r.twist[2], 0.040);
  g.right_thumb_shift = true;
  r = Step(g);
  Vector6d expected = Vector6d::Zero();
  expected[0] = 0.040;
  EXPECT_EQ(r.twist, expected);
  // a rotation 0.9 rad (1.8 bands) is stronger than both
  g.sphere.rotation = Vector3d(0.9, 0.0, 0.0);
  r = Step(g);
  expected.setZero();
  expected[4] = 0.1;
  EXPECT_EQ(r.twist, expected);
  // the left thumb does not lock
  g.right_thumb_shift = false;
  g.left_thumb_shift = true;
  EXPECT_EQ(Step(g).twist[0], 0.040);
}

TEST_F(ModesTest, PlaneControlDropsRotationsAndTheWeakestTranslation) {
  config_.plane_control = true;
  Configure(TeleopMode::kLinear);
  Engage();
  // robot X 150 mm, robot Y 130 mm, robot Z 120 mm, rotX 0.6 rad
  Gestures g = Hands(kOrigin + Vector3d(0.13, 0.12, 0.15), Vector3d(0.0, 0.0, 0.6));
  MotionRequest r = Step(g);
  EXPECT_EQ(r.twist[3], 0.1);
  g.left_thumb_shift = true;
  r = Step(g);
  Vector6d expected = Vector6d::Zero();
  expected[0] = 0.040;
  expected[1] = 0.040;
  EXPECT_EQ(r.twist, expected);
}

TEST_F(ModesTest, ThumbGesturesSwitchedOffAreIgnored) {
  config_.single_dimension_lock = true;
  config_.plane_control = true;
  config_.thumb_gestures = false;
  Configure(TeleopMode::kLinear);
  Engage();
  Gestures g = Hands(kOrigin + Vector3d(0.13, 0.12, 0.15), Vector3d(0.0, 0.0, 0.6));
  g.left_thumb_shift = true;
  g.right_thumb_shift = true;
  const MotionRequest r = Step(g);
  Vector6d expected;
  expected << 0.040, 0.040, 0.040, 0.1, 0.0, 0.0;
  EXPECT_EQ(r.twist, expected);
}

TEST_F(ModesTest, NeglectAppliesToImitationToo) {
  config_.dimension_enabled[0] = false;
  Configure(TeleopMode::kImitation);
  Engage();
  Step(Hands(kOrigin));
  const MotionRequest r = Step(Hands(kOrigin + Vector3d(0.001, 0.0, 0.001)));
  EXPECT_EQ(r.twist[0], 0.0);
  EXPECT_DOUBLE_EQ(r.twist[1], Alpha(2.0) * 0.25);
}

TEST_F(ModesTest, TrackingLossOverTheLimitRaisesANotice) {
  Configure(TeleopMode::kLinear);
  Engage();
  Gestures lost;
  lost.frame_fresh = true;
  Step(lost);
  now_ += SecondsToNs(2.6);
  Step(lost);
  EXPECT_FALSE(teleop_.engaged());
  EXPECT_EQ(teleop_.notice(), Notice::kDisengagedByLoss);
  Engage();
  EXPECT_EQ(teleop_.notice(), Notice::kNone);
}

TEST_F(ModesTest, ConfigureRejectsABadCutoffNamingIt) {
  TeleopConfig bad;
  bad.imitation_cutoff_hz = 0.0;
  try {
    teleop_.Configure(bad, TeleopMode::kImitation, 0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "TeleopConfig.imitation_cutoff_hz must be a positive finite number, got 0.000000");
  }
}

}  // namespace
}  // namespace handjog::teleop
