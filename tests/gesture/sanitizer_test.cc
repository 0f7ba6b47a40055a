#include "gesture/sanitizer.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "test_frames.h"

namespace handjog::gesture {
namespace {

using testing::TwoHands;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(SanitizerTest, SaneFrameIsOk) {
  EXPECT_EQ(CheckFrameContents(TwoHands(0), SanitizerConfig{}), FrameVerdict::kOk);
}

TEST(SanitizerTest, EmptyFrameIsOk) {
  EXPECT_EQ(CheckFrameContents(HandFrame{}, SanitizerConfig{}), FrameVerdict::kOk);
}

TEST(SanitizerTest, NonFiniteAnywhereInAPresentHand) {
  const SanitizerConfig c;
  HandFrame f = TwoHands(0);
  f.left().palm_position.x() = kNaN;
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kNonFinite);
  f = TwoHands(0);
  f.right().fingers[3].tip_position.z() = kInf;
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kNonFinite);
  f = TwoHands(0);
  f.right().palm_velocity.y() = -kInf;
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kNonFinite);
  f = TwoHands(0);
  f.left().grab_strength = kNaN;
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kNonFinite);
  f = TwoHands(0);
  f.left().fingers[0].direction.x() = kNaN;
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kNonFinite);
}

TEST(SanitizerTest, GarbageInAnAbsentHandIsIgnored) {
  HandFrame f = TwoHands(0);
  f.right().present = false;
  f.right().palm_position.x() = kNaN;
  f.right().palm_velocity.x() = 100.0;
  EXPECT_EQ(CheckFrameContents(f, SanitizerConfig{}), FrameVerdict::kOk);
}

TEST(SanitizerTest, NonFiniteOutranksAbsurd) {
  HandFrame f = TwoHands(0);
  f.left().palm_position.x() = 5.0;
  f.right().palm_normal.y() = kNaN;
  EXPECT_EQ(CheckFrameContents(f, SanitizerConfig{}), FrameVerdict::kNonFinite);
}

TEST(SanitizerTest, PositionsBeyondMaxDistanceAreAbsurd) {
  const SanitizerConfig c;
  HandFrame f = TwoHands(0);
  f.left().palm_position = Vector3d(0.0, 1.99, 0.0);
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kOk);
  f.left().palm_position = Vector3d(0.0, 2.01, 0.0);
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kAbsurd);
  f = TwoHands(0);
  f.right().fingers[2].tip_position = Vector3d(-2.01, 0.0, 0.0);
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kAbsurd);
}

TEST(SanitizerTest, PalmSpeedAbove20IsAbsurd) {
  const SanitizerConfig c;
  HandFrame f = TwoHands(0);
  f.left().palm_velocity = Vector3d(0.0, 0.0, 19.9);
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kOk);
  f.left().palm_velocity = Vector3d(12.0, 0.0, 16.1);  // |v| = 20.08
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kAbsurd);
}

TEST(SanitizerTest, NonUnitVectorsAreAbsurd) {
  const SanitizerConfig c;
  HandFrame f = TwoHands(0);
  f.left().palm_normal = Vector3d(0.0, -1.04, 0.0);
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kOk);
  f.left().palm_normal = Vector3d(0.0, -1.1, 0.0);
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kAbsurd);
  f = TwoHands(0);
  f.right().direction = Vector3d::Zero();
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kAbsurd);
  f = TwoHands(0);
  f.right().fingers[1].direction = Vector3d(0.0, 0.0, -0.5);
  EXPECT_EQ(CheckFrameContents(f, c), FrameVerdict::kAbsurd);
}

TEST(SanitizerTest, StrengthOutsideUnitIntervalIsAbsurd) {
  HandFrame f = TwoHands(0);
  f.left().grab_strength = 1.0;
  f.left().pinch_strength = 0.0;
  EXPECT_EQ(CheckFrameContents(f, SanitizerConfig{}), FrameVerdict::kOk);
  f.left().grab_strength = 1.5;
  EXPECT_EQ(CheckFrameContents(f, SanitizerConfig{}), FrameVerdict::kAbsurd);
  f.left().grab_strength = 0.0;
  f.left().pinch_strength = -0.1;
  EXPECT_EQ(CheckFrameContents(f, SanitizerConfig{}), FrameVerdict::kAbsurd);
}

TEST(SanitizerTest, TimestampsMustIncreaseStrictly) {
  Sanitizer s;
  EXPECT_FALSE(s.has_last_accepted());
  EXPECT_EQ(s.Check(TwoHands(100)), FrameVerdict::kOk);
  EXPECT_EQ(s.last_accepted_timestamp(), 100);
  EXPECT_EQ(s.Check(TwoHands(100)), FrameVerdict::kNotMonotonic);
  EXPECT_EQ(s.Check(TwoHands(99)), FrameVerdict::kNotMonotonic);
  EXPECT_EQ(s.Check(TwoHands(101)), FrameVerdict::kOk);
  EXPECT_EQ(s.last_accepted_timestamp(), 101);
}

TEST(SanitizerTest, RejectedFrameDoesNotAdvanceTime) {
  Sanitizer s;
  ASSERT_EQ(s.Check(TwoHands(100)), FrameVerdict::kOk);
  HandFrame bad = TwoHands(500);
  bad.left().palm_position.x() = kNaN;
  EXPECT_EQ(s.Check(bad), FrameVerdict::kNonFinite);
  EXPECT_EQ(s.last_accepted_timestamp(), 100);
  EXPECT_EQ(s.Check(TwoHands(200)), FrameVerdict::kOk);
}

TEST(SanitizerTest, ConfigureAndResetForgetTheLastTimestamp) {
  Sanitizer s;
  ASSERT_EQ(s.Check(TwoHands(100)), FrameVerdict::kOk);
  s.Reset();
  EXPECT_EQ(s.Check(TwoHands(50)), FrameVerdict::kOk);
  s.Configure(SanitizerConfig{});
  EXPECT_EQ(s.Check(TwoHands(10)), FrameVerdict::kOk);
}

TEST(SanitizerTest, CustomLimitsApply) {
  SanitizerConfig c;
  c.max_distance_m = 0.5;
  Sanitizer s;
  s.Configure(c);
  HandFrame f = TwoHands(0);
  f.left().palm_position = Vector3d(0.0, 0.6, 0.0);
  EXPECT_EQ(s.Check(f), FrameVerdict::kAbsurd);
}

TEST(SanitizerTest, BadConfigThrowsNamingTheField) {
  SanitizerConfig c;
  c.max_palm_speed_mps = -1.0;
  try {
    ValidateSanitizerConfig(c);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SanitizerConfig.max_palm_speed_mps must be a positive"),
              std::string::npos)
        << e.what();
  }
  Sanitizer s;
  c = SanitizerConfig{};
  c.unit_tolerance = kNaN;
  EXPECT_THROW(s.Configure(c), std::invalid_argument);
}

double Up(double x) { return std::nextafter(x, kInf); }
double Down(double x) { return std::nextafter(x, 0.0); }

// the squared bounds sit exactly on the plain checks' edges: the bound passes, the
// next double beyond it fails
void ExpectExactEdges(const SanitizerConfig& c) {
  const internal::SquaredLimits l = internal::SquareLimits(c);
  const auto unit_ok = [&](double s) { return std::abs(std::sqrt(s) - 1.0) <= c.unit_tolerance; };
  EXPECT_LE(std::sqrt(l.distance_sq), c.max_distance_m) << c.max_distance_m;
  EXPECT_GT(std::sqrt(Up(l.distance_sq)), c.max_distance_m) << c.max_distance_m;
  EXPECT_LE(std::sqrt(l.speed_sq), c.max_palm_speed_mps) << c.max_palm_speed_mps;
  EXPECT_GT(std::sqrt(Up(l.speed_sq)), c.max_palm_speed_mps) << c.max_palm_speed_mps;
  EXPECT_TRUE(unit_ok(l.unit_hi_sq)) << c.unit_tolerance;
  EXPECT_FALSE(unit_ok(Up(l.unit_hi_sq))) << c.unit_tolerance;
  EXPECT_TRUE(unit_ok(l.unit_lo_sq)) << c.unit_tolerance;
  if (l.unit_lo_sq > 0.0) {
    EXPECT_FALSE(unit_ok(Down(l.unit_lo_sq))) << c.unit_tolerance;
  }
}

TEST(SanitizerTest, SquaredLimitsAreTheExactEdgesOfTheNormChecks) {
  ExpectExactEdges(SanitizerConfig{});
  // extremes: a tolerance that admits a zero vector, limits whose squares overflow
  // or underflow
  ExpectExactEdges(SanitizerConfig{1e-200, 1e200, 1.5});
  ExpectExactEdges(SanitizerConfig{1e300, 3e-160, 1e-300});
  EXPECT_EQ(internal::SquareLimits(SanitizerConfig{1.0, 1.0, 1.5}).unit_lo_sq, 0.0);
  // seeded random limits
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-6.0, 6.0);
  for (int i = 0; i < 2000; ++i) {
    ExpectExactEdges(SanitizerConfig{std::pow(10.0, exponent(rng)), std::pow(10.0, exponent(rng)),
                                     std::pow(10.0, -2.0 * std::abs(exponent(rng)))});
  }
}

TEST(SanitizerTest, QuickCheckClearsExactlyTheSaneHands) {
  // a hand on each edge, then one double past it
  const SanitizerConfig c;
  const internal::SquaredLimits l = internal::SquareLimits(c);
  Hand h = TwoHands(0).left();
  EXPECT_TRUE(internal::QuickSaneHand(h, l));
  h.palm_velocity = Vector3d(c.max_palm_speed_mps, 0.0, 0.0);
  EXPECT_TRUE(internal::QuickSaneHand(h, l));
  h.palm_velocity.x() = Up(h.palm_velocity.x());
  EXPECT_FALSE(internal::QuickSaneHand(h, l));
  h = TwoHands(0).left();
  h.fingers[4].tip_position = Vector3d(0.0, 0.0, -c.max_distance_m);
  EXPECT_TRUE(internal::QuickSaneHand(h, l));
  h.fingers[4].tip_position.z() = -Up(c.max_distance_m);
  EXPECT_FALSE(internal::QuickSaneHand(h, l));
  h = TwoHands(0).left();
  h.fingers[2].direction = Vector3d(0.0, 1.0 - c.unit_tolerance, 0.0);
  EXPECT_EQ(internal::QuickSaneHand(h, l), CheckFrameContents(HandFrame{0, 0, {h, Hand{}}}, c) == FrameVerdict::kOk);
  h.confidence = kInf;  // bounded by nothing but finiteness
  EXPECT_FALSE(internal::QuickSaneHand(h, l));
}

}  // namespace
}  // namespace handjog::gesture
