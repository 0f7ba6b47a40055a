#include "gesture/fist_detector.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "test_frames.h"

namespace handjog::gesture {
namespace {

using testing::OpenHand;

Hand Grab(double strength) {
  Hand h = OpenHand(Vector3d(0.0, 0.2, 0.0));
  h.grab_strength = strength;
  return h;
}

TEST(FistDetectorTest, HysteresisOnAbove08OffBelow04) {
  FistDetector d;
  EXPECT_FALSE(d.Update(Grab(0.0)));
  EXPECT_FALSE(d.Update(Grab(0.5)));
  EXPECT_FALSE(d.Update(Grab(0.8)));  // strict: not above 0.8
  EXPECT_TRUE(d.Update(Grab(0.81)));
  EXPECT_TRUE(d.Update(Grab(0.5)));   // inside the band: stays a fist
  EXPECT_TRUE(d.Update(Grab(0.4)));   // strict: not below 0.4
  EXPECT_FALSE(d.Update(Grab(0.39)));
  EXPECT_FALSE(d.Update(Grab(0.79)));  // inside the band: stays open
  EXPECT_TRUE(d.Update(Grab(1.0)));
  EXPECT_TRUE(d.fist());
}

TEST(FistDetectorTest, AbsentHandIsNoFist) {
  FistDetector d;
  EXPECT_TRUE(d.Update(Grab(1.0)));
  Hand gone = Grab(1.0);
  gone.present = false;
  EXPECT_FALSE(d.Update(gone));
  // hysteresis restarts from open
  EXPECT_FALSE(d.Update(Grab(0.6)));
}

TEST(FistDetectorTest, CustomBandAndValidation) {
  FistDetector d;
  FistConfig c;
  c.on_above = 0.6;
  c.off_below = 0.2;
  d.Configure(c);
  EXPECT_TRUE(d.Update(Grab(0.7)));
  EXPECT_TRUE(d.Update(Grab(0.3)));
  EXPECT_FALSE(d.Update(Grab(0.1)));
  c.off_below = 0.7;
  EXPECT_THROW(d.Configure(c), std::invalid_argument);
  c = FistConfig{};
  c.on_above = 1.2;
  EXPECT_THROW(d.Configure(c), std::invalid_argument);
}

}  // namespace
}  // namespace handjog::gesture
