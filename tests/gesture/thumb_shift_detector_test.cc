#include "gesture/thumb_shift_detector.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "test_frames.h"

namespace handjog::gesture {
namespace {

using testing::DegToRad;
using testing::OpenHand;
using testing::ThumbDirection;

Hand ThumbAt(double deg) {
  Hand h = OpenHand(Vector3d(0.0, 0.2, 0.0));
  h.fingers[0].direction = ThumbDirection(deg);
  return h;
}

TEST(ThumbAngleTest, AngleBetweenThumbAndHand) {
  EXPECT_NEAR(ThumbAngle(ThumbAt(20.0)), DegToRad(20.0), 1e-12);
  EXPECT_NEAR(ThumbAngle(ThumbAt(65.0)), DegToRad(65.0), 1e-12);
  // independent of the hand's own orientation
  Hand h = OpenHand(Vector3d(0.0, 0.2, 0.0));
  h.direction = Vector3d(0.0, 1.0, 0.0);
  h.fingers[0].direction = Vector3d(1.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(ThumbAngle(h), DegToRad(90.0));
}

TEST(ThumbShiftDetectorTest, HysteresisOnAbove40OffBelow30) {
  ThumbShiftDetector d;
  EXPECT_FALSE(d.Update(ThumbAt(20.0)));  // neutral
  EXPECT_FALSE(d.Update(ThumbAt(39.0)));
  EXPECT_TRUE(d.Update(ThumbAt(41.0)));
  EXPECT_TRUE(d.Update(ThumbAt(65.0)));  // shifted
  EXPECT_TRUE(d.Update(ThumbAt(31.0)));  // inside the band: stays shifted
  EXPECT_FALSE(d.Update(ThumbAt(29.0)));
  EXPECT_FALSE(d.Update(ThumbAt(35.0)));  // inside the band: stays neutral
}

TEST(ThumbShiftDetectorTest, ThresholdsSitAt40And30Degrees) {
  // a micro-degree either side of each edge (acos rounding is ~1e-14 deg): on above
  // 40 deg, off below 30 deg, nothing changes in between
  ThumbShiftDetector d;
  EXPECT_FALSE(d.Update(ThumbAt(40.0 - 1e-6)));
  EXPECT_TRUE(d.Update(ThumbAt(40.0 + 1e-6)));
  EXPECT_TRUE(d.Update(ThumbAt(30.0 + 1e-6)));
  EXPECT_FALSE(d.Update(ThumbAt(30.0 - 1e-6)));
  EXPECT_FALSE(d.Update(ThumbAt(40.0 - 1e-6)));
  EXPECT_FALSE(d.shifted());
}

TEST(ThumbAngleTest, ZeroDirectionGivesZero) {
  Hand h = ThumbAt(65.0);
  h.fingers[0].direction = Vector3d::Zero();
  EXPECT_EQ(ThumbAngle(h), 0.0);
  h = ThumbAt(65.0);
  h.direction = Vector3d::Zero();
  EXPECT_EQ(ThumbAngle(h), 0.0);
}

TEST(ThumbShiftDetectorTest, AbsentHandOrDisabledIsNeverShifted) {
  ThumbShiftDetector d;
  EXPECT_TRUE(d.Update(ThumbAt(65.0)));
  Hand gone = ThumbAt(65.0);
  gone.present = false;
  EXPECT_FALSE(d.Update(gone));
  ThumbShiftConfig c;
  c.enabled = false;
  d.Configure(c);
  EXPECT_FALSE(d.Update(ThumbAt(65.0)));
}

TEST(ThumbShiftDetectorTest, BadBandThrows) {
  ThumbShiftDetector d;
  ThumbShiftConfig c;
  c.off_below_deg = 45.0;
  EXPECT_THROW(d.Configure(c), std::invalid_argument);
}

}  // namespace
}  // namespace handjog::gesture
