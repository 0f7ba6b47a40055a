#include "gesture/clap_recognizer.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "test_frames.h"

namespace handjog::gesture {
namespace {

using testing::kFramePeriodNs;
using testing::TwoHands;

// Both palms approach symmetrically along x: each palm at +-half_distance(t) with
// speed `hand_speed` (m/s) toward the other until they touch at `contact_m`, then
// they rest. Frames at 200 Hz from `t0`.
struct Approach {
  double start_half_m = 0.2;
  double hand_speed_mps = 0.8;
  double contact_half_m = 0.01;
};

HandFrame ApproachFrame(const Approach& a, TimeNs t0, int i) {
  const double dt = static_cast<double>(kFramePeriodNs) * 1e-9;
  double half = a.start_half_m - a.hand_speed_mps * dt * i;
  double speed = a.hand_speed_mps;
  if (half <= a.contact_half_m) {
    half = a.contact_half_m;
    speed = 0.0;
  }
  HandFrame f = TwoHands(t0 + i * kFramePeriodNs, half);
  f.left().palm_velocity = Vector3d(speed, 0.0, 0.0);
  f.right().palm_velocity = Vector3d(-speed, 0.0, 0.0);
  return f;
}

// feeds `frames` frames of an approach; returns the number of claps and the index of
// the first one (-1 if none)
int CountClaps(ClapRecognizer* r, const Approach& a, int frames, TimeNs t0 = 0,
               int* first = nullptr) {
  int claps = 0;
  if (first != nullptr) *first = -1;
  for (int i = 0; i < frames; ++i) {
    if (r->Update(ApproachFrame(a, t0, i))) {
      if (claps == 0 && first != nullptr) *first = i;
      ++claps;
    }
  }
  return claps;
}

TEST(ClapRecognizerTest, RealClapFiresOnceOnContact) {
  ClapRecognizer r;
  // 0.4 m apart, 0.8 m/s each (1.6 m/s combined): distance 0.4 - 0.008 i
  int first = -1;
  EXPECT_EQ(CountClaps(&r, Approach{}, 400, 0, &first), 1);
  // first frame with 0.4 - 0.008 i < 0.05: i = 44 (distance 0.048)
  EXPECT_EQ(first, 44);
}

TEST(ClapRecognizerTest, ArmsOnSpeedThenWaitsForContact) {
  ClapRecognizer r;
  EXPECT_EQ(r.state(), ClapRecognizer::State::kWatching);
  EXPECT_FALSE(r.Update(ApproachFrame(Approach{}, 0, 0)));
  EXPECT_EQ(r.state(), ClapRecognizer::State::kArmed);
}

TEST(ClapRecognizerTest, RefractoryIgnoresASecondClapWithinHalfASecond) {
  ClapRecognizer r;
  // hands together and moving fast: arming and contact in one frame
  auto together = [](TimeNs t) {
    HandFrame f = TwoHands(t, 0.01);
    f.left().palm_velocity = Vector3d(0.6, 0.0, 0.0);
    f.right().palm_velocity = Vector3d(-0.6, 0.0, 0.0);
    return f;
  };
  EXPECT_TRUE(r.Update(together(SecondsToNs(1.0))));
  EXPECT_FALSE(r.Update(together(SecondsToNs(1.3))));
  EXPECT_FALSE(r.Update(together(SecondsToNs(1.499))));
  EXPECT_TRUE(r.Update(together(SecondsToNs(1.5))));
}

TEST(ClapRecognizerTest, TwoRealClapsAPartCountTwice) {
  ClapRecognizer r;
  EXPECT_EQ(CountClaps(&r, Approach{}, 100, 0), 1);
  EXPECT_EQ(CountClaps(&r, Approach{}, 100, SecondsToNs(1.0)), 1);
}

TEST(ClapRecognizerTest, FastMotionFarApartDoesNotClap) {
  ClapRecognizer r;
  // both hands sweep sideways at 2 m/s each, 0.3 m apart, for 2 s
  int claps = 0;
  for (int i = 0; i < 400; ++i) {
    HandFrame f = TwoHands(i * kFramePeriodNs, 0.15);
    const double x = (i % 40 < 20 ? 0.01 : -0.01) * (i % 20);
    f.left().palm_position.x() += x;
    f.right().palm_position.x() += x;
    f.left().palm_velocity = Vector3d(2.0, 0.0, 0.0);
    f.right().palm_velocity = Vector3d(2.0, 0.0, 0.0);
    claps += r.Update(f) ? 1 : 0;
  }
  EXPECT_EQ(claps, 0);
}

TEST(ClapRecognizerTest, SlowApproachDoesNotClap) {
  ClapRecognizer r;
  Approach slow;
  slow.hand_speed_mps = 0.3;  // 0.6 m/s combined, below 1.0
  EXPECT_EQ(CountClaps(&r, slow, 600), 0);
}

TEST(ClapRecognizerTest, ContactAfterTheWindowDoesNotClap) {
  ClapRecognizer r;
  // a burst of speed far apart arms the recogniser ...
  HandFrame burst = TwoHands(0, 0.2);
  burst.left().palm_velocity = Vector3d(1.2, 0.0, 0.0);
  EXPECT_FALSE(r.Update(burst));
  ASSERT_EQ(r.state(), ClapRecognizer::State::kArmed);
  // ... then a slow approach touches 0.45 s later
  HandFrame contact = TwoHands(SecondsToNs(0.45), 0.01);
  contact.left().palm_velocity = Vector3d(0.1, 0.0, 0.0);
  EXPECT_FALSE(r.Update(contact));
  EXPECT_EQ(r.state(), ClapRecognizer::State::kWatching);
}

TEST(ClapRecognizerTest, ContactAtTheEndOfTheWindowClaps) {
  ClapRecognizer r;
  HandFrame burst = TwoHands(0, 0.2);
  burst.left().palm_velocity = Vector3d(1.1, 0.0, 0.0);
  EXPECT_FALSE(r.Update(burst));
  HandFrame contact = TwoHands(SecondsToNs(0.4), 0.01);
  EXPECT_TRUE(r.Update(contact));
}

TEST(ClapRecognizerTest, OneHandMissingNeverClaps) {
  ClapRecognizer r;
  int claps = 0;
  for (int i = 0; i < 200; ++i) {
    HandFrame f = ApproachFrame(Approach{}, 0, i);
    f.right().present = false;
    claps += r.Update(f) ? 1 : 0;
  }
  EXPECT_EQ(claps, 0);
}

TEST(ClapRecognizerTest, LosingAHandDisarms) {
  ClapRecognizer r;
  HandFrame burst = TwoHands(0, 0.2);
  burst.left().palm_velocity = Vector3d(1.5, 0.0, 0.0);
  EXPECT_FALSE(r.Update(burst));
  HandFrame one = TwoHands(kFramePeriodNs, 0.1);
  one.right().present = false;
  EXPECT_FALSE(r.Update(one));
  EXPECT_EQ(r.state(), ClapRecognizer::State::kWatching);
  // slow contact right after: not a clap
  EXPECT_FALSE(r.Update(TwoHands(2 * kFramePeriodNs, 0.01)));
}

TEST(ClapRecognizerTest, ThresholdsAreStrict) {
  ClapRecognizer r;
  // combined speed exactly 1.0 does not arm
  HandFrame f = TwoHands(0, 0.01);
  f.left().palm_velocity = Vector3d(0.5, 0.0, 0.0);
  f.right().palm_velocity = Vector3d(-0.5, 0.0, 0.0);
  EXPECT_FALSE(r.Update(f));
  EXPECT_EQ(r.state(), ClapRecognizer::State::kWatching);
}

TEST(ClapRecognizerTest, BadConfigThrowsNamingTheField) {
  ClapRecognizer r;
  ClapConfig c;
  c.window_s = 0.0;
  try {
    r.Configure(c);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ClapConfig.window_s must be a positive"),
              std::string::npos)
        << e.what();
  }
  c = ClapConfig{};
  c.refractory_s = -0.1;
  EXPECT_THROW(r.Configure(c), std::invalid_argument);
  c.refractory_s = 0.0;
  EXPECT_NO_THROW(r.Configure(c));
}

}  // namespace
}  // namespace handjog::gesture
