#include "gesture/tap_detector.h"

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "test_frames.h"

namespace handjog::gesture {
namespace {

using testing::kFramePeriodNs;
using testing::TwoHands;

// One scripted press: finger `finger` (1..4) of `side` is bent on frames
// [down, up), frames at 200 Hz from 0; `fist_frames` marks the hand a fist on
// [fist_from, fist_to). Returns every (frame, tap) event over `frames` frames.
struct Press {
  HandSide side = HandSide::kLeft;
  int finger = 1;
  int down = 20;
  int up = 50;
  int fist_from = -1;
  int fist_to = -1;
};

struct Event {
  int frame;
  int tap;
};

std::vector<Event> RunPress(TapDetector* d, const Press& p, int frames = 200) {
  std::vector<Event> events;
  for (int i = 0; i < frames; ++i) {
    HandFrame f = TwoHands(i * kFramePeriodNs);
    const bool bent = i >= p.down && i < p.up;
    f.hands[static_cast<int>(p.side)].fingers[p.finger].extended = !bent;
    const bool fist = i >= p.fist_from && i < p.fist_to;
    const bool left_fist = fist && p.side == HandSide::kLeft;
    const bool right_fist = fist && p.side == HandSide::kRight;
    const std::int8_t tap = d->Update(f, left_fist, right_fist);
    if (tap >= 0) events.push_back({i, tap});
  }
  return events;
}

TEST(TapDetectorTest, NumberingOfTheEightFingers) {
  EXPECT_EQ(TapFingerNumber(HandSide::kLeft, FingerType::kIndex), 0);
  EXPECT_EQ(TapFingerNumber(HandSide::kLeft, FingerType::kMiddle), 1);
  EXPECT_EQ(TapFingerNumber(HandSide::kLeft, FingerType::kRing), 2);
  EXPECT_EQ(TapFingerNumber(HandSide::kLeft, FingerType::kPinky), 3);
  EXPECT_EQ(TapFingerNumber(HandSide::kRight, FingerType::kIndex), 4);
  EXPECT_EQ(TapFingerNumber(HandSide::kRight, FingerType::kMiddle), 5);
  EXPECT_EQ(TapFingerNumber(HandSide::kRight, FingerType::kRing), 6);
  EXPECT_EQ(TapFingerNumber(HandSide::kRight, FingerType::kPinky), 7);
  EXPECT_EQ(TapFingerNumber(HandSide::kRight, FingerType::kThumb), -1);
}

TEST(TapDetectorTest, EachFingerTapsItsNumberOnceOnRelease) {
  for (int side = 0; side < 2; ++side) {
    for (int finger = 1; finger <= 4; ++finger) {
      TapDetector d;
      Press p;
      p.side = static_cast<HandSide>(side);
      p.finger = finger;
      const std::vector<Event> e = RunPress(&d, p);  // bent 0.15 s
      ASSERT_EQ(e.size(), 1u) << "side " << side << " finger " << finger;
      EXPECT_EQ(e[0].frame, 50);
      EXPECT_EQ(e[0].tap, side * 4 + finger - 1);
    }
  }
}

TEST(TapDetectorTest, ThumbNeverTaps) {
  TapDetector d;
  Press p;
  p.finger = 0;
  EXPECT_TRUE(RunPress(&d, p).empty());
}

TEST(TapDetectorTest, PressDurationWindowIsInclusive) {
  auto taps = [](int frames_bent) {
    TapDetector d;
    Press p;
    p.down = 20;
    p.up = 20 + frames_bent;
    return RunPress(&d, p).size();
  };
  EXPECT_EQ(taps(9), 0u);   // 45 ms: flicker
  EXPECT_EQ(taps(10), 1u);  // 50 ms
  EXPECT_EQ(taps(80), 1u);  // 400 ms
  EXPECT_EQ(taps(81), 0u);  // 405 ms: held
  EXPECT_EQ(taps(1), 0u);
}

TEST(TapDetectorTest, NoTapWhileTheHandIsAFist) {
  TapDetector d;
  Press p;
  p.fist_from = 30;
  p.fist_to = 40;  // fist in the middle of the press
  EXPECT_TRUE(RunPress(&d, p).empty());
  // the other hand's fist does not matter
  TapDetector other;
  Press q;
  q.side = HandSide::kRight;
  q.finger = 2;
  std::vector<Event> events;
  for (int i = 0; i < 100; ++i) {
    HandFrame f = TwoHands(i * kFramePeriodNs);
    f.right().fingers[2].extended = !(i >= 20 && i < 50);
    const std::int8_t tap = other.Update(f, /*left_fist=*/true, /*right_fist=*/false);
    if (tap >= 0) events.push_back({i, tap});
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].tap, 5);
}

TEST(TapDetectorTest, FingerFirstSeenBentIsNoPress) {
  TapDetector d;
  Press p;
  p.down = 0;
  p.up = 30;
  EXPECT_TRUE(RunPress(&d, p).empty());
}

TEST(TapDetectorTest, HandVanishingMidPressCancelsIt) {
  TapDetector d;
  int taps = 0;
  for (int i = 0; i < 100; ++i) {
    HandFrame f = TwoHands(i * kFramePeriodNs);
    f.left().fingers[1].extended = !(i >= 20 && i < 50);
    if (i == 35) f.left().present = false;
    taps += d.Update(f, false, false) >= 0 ? 1 : 0;
  }
  EXPECT_EQ(taps, 0);
}

TEST(TapDetectorTest, TwoTapsInSequenceGiveTwoEvents) {
  TapDetector d;
  std::vector<int> taps;
  for (int i = 0; i < 200; ++i) {
    HandFrame f = TwoHands(i * kFramePeriodNs);
    f.left().fingers[2].extended = !(i >= 20 && i < 50);
    f.right().fingers[4].extended = !(i >= 100 && i < 130);
    const std::int8_t t = d.Update(f, false, false);
    if (t >= 0) taps.push_back(t);
  }
  EXPECT_EQ(taps, (std::vector<int>{1, 7}));  // left middle, right pinky
}

TEST(TapDetectorTest, SimultaneousReleasesReportTheLowestNumber) {
  TapDetector d;
  std::vector<int> taps;
  for (int i = 0; i < 100; ++i) {
    HandFrame f = TwoHands(i * kFramePeriodNs);
    const bool bent = i >= 20 && i < 50;
    f.left().fingers[3].extended = !bent;
    f.right().fingers[1].extended = !bent;
    const std::int8_t t = d.Update(f, false, false);
    if (t >= 0) taps.push_back(t);
  }
  EXPECT_EQ(taps, (std::vector<int>{2}));
}

TEST(TapDetectorTest, BadWindowThrows) {
  TapDetector d;
  TapConfig c;
  c.min_press_s = 0.5;
  EXPECT_THROW(d.Configure(c), std::invalid_argument);
}

}  // namespace
}  // namespace handjog::gesture
