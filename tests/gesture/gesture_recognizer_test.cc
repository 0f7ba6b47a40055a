#include "gesture/gesture_recognizer.h"

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "test_frames.h"

namespace handjog::gesture {
namespace {

using testing::kFramePeriodNs;
using testing::ThumbDirection;
using testing::TwoHands;

// a frame in which both hands move fast and touch: a clap on an idle recogniser
HandFrame ClapFrame(TimeNs t) {
  HandFrame f = TwoHands(t, 0.01);
  f.left().palm_velocity = Vector3d(0.8, 0.0, 0.0);
  f.right().palm_velocity = Vector3d(-0.8, 0.0, 0.0);
  return f;
}

TEST(GestureRecognizerTest, NothingSeenYet) {
  GestureRecognizer r;
  const Gestures& g = r.Update(nullptr);
  EXPECT_FALSE(g.frame_fresh);
  EXPECT_FALSE(g.tracking);
  EXPECT_FALSE(g.clap);
  EXPECT_EQ(g.tap, -1);
  EXPECT_FALSE(g.sphere.valid);
  EXPECT_EQ(r.last_verdict(), FrameVerdict::kOk);
  EXPECT_EQ(r.dropped_frames(), 0u);
}

TEST(GestureRecognizerTest, AcceptedFrameFillsEverything) {
  GestureRecognizer r;
  HandFrame f = TwoHands(0, 0.1);
  f.left().grab_strength = 1.0;
  f.right().fingers[0].direction = ThumbDirection(65.0);
  const Gestures& g = r.Update(&f);
  EXPECT_TRUE(g.frame_fresh);
  EXPECT_TRUE(g.tracking);
  EXPECT_TRUE(g.left_fist);
  EXPECT_FALSE(g.right_fist);
  EXPECT_FALSE(g.left_thumb_shift);
  EXPECT_TRUE(g.right_thumb_shift);
  EXPECT_TRUE(g.sphere.valid);
  EXPECT_DOUBLE_EQ(g.sphere.size, 0.2);
  EXPECT_EQ(g.sphere.center, Vector3d(0.0, 0.2, 0.0));
}

TEST(GestureRecognizerTest, NullFrameClearsEventsAndKeepsStates) {
  GestureRecognizer r;
  HandFrame f = ClapFrame(0);
  f.right().grab_strength = 0.9;
  const Gestures& first = r.Update(&f);
  EXPECT_TRUE(first.clap);
  EXPECT_TRUE(first.right_fist);
  const Gestures& g = r.Update(nullptr);
  EXPECT_FALSE(g.frame_fresh);
  EXPECT_FALSE(g.clap);
  EXPECT_TRUE(g.right_fist);
  EXPECT_TRUE(g.tracking);
  EXPECT_TRUE(g.sphere.valid);
  EXPECT_DOUBLE_EQ(g.sphere.size, 0.02);
}

TEST(GestureRecognizerTest, TapEventLastsOneCycle) {
  GestureRecognizer r;
  int taps = 0;
  int tap_cycles_with_null = 0;
  for (int i = 0; i < 100; ++i) {
    HandFrame f = TwoHands(i * kFramePeriodNs);
    f.right().fingers[3].extended = !(i >= 20 && i < 50);
    const Gestures& g = r.Update(&f);
    if (g.tap >= 0) {
      EXPECT_EQ(g.tap, 6);
      ++taps;
    }
    // a control cycle without a frame in between
    if (r.Update(nullptr).tap >= 0) ++tap_cycles_with_null;
  }
  EXPECT_EQ(taps, 1);
  EXPECT_EQ(tap_cycles_with_null, 0);
}

TEST(GestureRecognizerTest, InsaneFrameIsDroppedAndActsLikeNoFrame) {
  GestureRecognizer r;
  HandFrame good = TwoHands(0);
  good.left().grab_strength = 1.0;
  ASSERT_TRUE(r.Update(&good).left_fist);

  HandFrame bad = TwoHands(kFramePeriodNs);
  bad.right().present = false;
  bad.left().palm_position.y() = std::numeric_limits<double>::quiet_NaN();
  const Gestures& g = r.Update(&bad);
  EXPECT_EQ(r.last_verdict(), FrameVerdict::kNonFinite);
  EXPECT_EQ(r.dropped_frames(), 1u);
  EXPECT_FALSE(g.frame_fresh);
  EXPECT_TRUE(g.tracking);   // from the last accepted frame
  EXPECT_TRUE(g.left_fist);  // state kept

  HandFrame far = TwoHands(2 * kFramePeriodNs);
  far.right().palm_position.z() = 3.0;
  r.Update(&far);
  EXPECT_EQ(r.last_verdict(), FrameVerdict::kAbsurd);
  HandFrame old = TwoHands(0);
  r.Update(&old);
  EXPECT_EQ(r.last_verdict(), FrameVerdict::kNotMonotonic);
  EXPECT_EQ(r.dropped_frames(), 3u);

  // nullptr keeps the verdict; the next good frame clears it
  r.Update(nullptr);
  EXPECT_EQ(r.last_verdict(), FrameVerdict::kNotMonotonic);
  HandFrame next = TwoHands(3 * kFramePeriodNs);
  EXPECT_TRUE(r.Update(&next).frame_fresh);
  EXPECT_EQ(r.last_verdict(), FrameVerdict::kOk);
  EXPECT_EQ(r.dropped_frames(), 3u);
}

TEST(GestureRecognizerTest, DroppedClapFrameGivesNoClap) {
  GestureRecognizer r;
  HandFrame f = ClapFrame(0);
  f.left().palm_velocity.x() = 25.0;  // absurd speed
  EXPECT_FALSE(r.Update(&f).clap);
  EXPECT_EQ(r.last_verdict(), FrameVerdict::kAbsurd);
}

TEST(GestureRecognizerTest, TrackingNeedsBothHands) {
  GestureRecognizer r;
  HandFrame f = TwoHands(0);
  f.left().present = false;
  const Gestures& g = r.Update(&f);
  EXPECT_TRUE(g.frame_fresh);
  EXPECT_FALSE(g.tracking);
  EXPECT_FALSE(g.sphere.valid);
}

TEST(GestureRecognizerTest, ConfigureResetsAndValidates) {
  GestureRecognizer r;
  HandFrame bad = TwoHands(0);
  bad.left().palm_velocity.x() = 30.0;
  r.Update(&bad);
  ASSERT_EQ(r.dropped_frames(), 1u);
  GestureConfig c;
  c.thumb_shift.enabled = false;
  r.Configure(c);
  EXPECT_EQ(r.dropped_frames(), 0u);
  EXPECT_FALSE(r.gestures().tracking);
  HandFrame f = TwoHands(0);
  f.left().fingers[0].direction = ThumbDirection(65.0);
  EXPECT_FALSE(r.Update(&f).left_thumb_shift);

  c.clap.distance_threshold_m = -0.05;
  EXPECT_THROW(r.Configure(c), std::invalid_argument);
  c = GestureConfig{};
  c.fist.on_above = 0.3;
  EXPECT_THROW(r.Configure(c), std::invalid_argument);
}

}  // namespace
}  // namespace handjog::gesture

namespace handjog::gesture {
namespace {

TEST(GestureRecognizerTest, FrameTimestampAndPerHandAngles) {
  GestureRecognizer g;
  g.Configure(GestureConfig{});
  HandFrame f = testing::TwoHands(7 * testing::kFramePeriodNs, 0.1);
  // right hand tilted up 30 deg: direction (0, sin, -cos)
  const double a = testing::DegToRad(30.0);
  f.right().direction = Vector3d(0.0, std::sin(a), -std::cos(a));
  f.right().palm_normal = Vector3d(0.0, -std::cos(a), -std::sin(a));
  const Gestures& out = g.Update(&f);
  EXPECT_EQ(out.frame_timestamp, 35'000'000);
  EXPECT_EQ(out.hand_rotation[0], Vector3d::Zero());
  EXPECT_DOUBLE_EQ(out.hand_rotation[1].x(), a);
  EXPECT_DOUBLE_EQ(out.sphere.rotation.x(), a / 2.0);
  // one hand missing: no sphere, no tracking, that hand's angles are zero
  HandFrame one = testing::TwoHands(8 * testing::kFramePeriodNs, 0.1);
  one.left() = Hand{};
  one.right().direction = f.right().direction;
  one.right().palm_normal = f.right().palm_normal;
  const Gestures& o2 = g.Update(&one);
  EXPECT_FALSE(o2.tracking);
  EXPECT_FALSE(o2.sphere.valid);
  EXPECT_EQ(o2.sphere.size, 0.0);
  EXPECT_EQ(o2.hand_rotation[0], Vector3d::Zero());
  EXPECT_DOUBLE_EQ(o2.hand_rotation[1].x(), a);
}

}  // namespace
}  // namespace handjog::gesture
