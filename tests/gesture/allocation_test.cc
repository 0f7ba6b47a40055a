// The gesture stage of the control cycle allocates nothing: global operator new is
// replaced by a counting one for this test executable.

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "core/allocation_counter.h"  // replaces operator new: this binary only
#include "gesture/gesture_recognizer.h"
#include "test_frames.h"

namespace handjog::gesture {
namespace {

using testing::kFramePeriodNs;
using testing::TwoHands;

TEST(GestureAllocationTest, CounterSeesAllocations) {
  const long before = AllocationCount();
  std::vector<int> v(100, 1);
  EXPECT_GT(AllocationCount(), before);
  EXPECT_EQ(v[99], 1);
}

TEST(GestureAllocationTest, UpdateAllocatesNothing) {
  GestureRecognizer r;
  r.Configure(GestureConfig{});
  // frames prepared up front: a clap, taps, fists, thumbs, dropped frames, gaps
  constexpr int kFrames = 400;
  static HandFrame frames[kFrames];
  for (int i = 0; i < kFrames; ++i) {
    HandFrame& f = frames[i];
    f = TwoHands(i * kFramePeriodNs, i < 50 ? 0.2 - 0.004 * i : 0.1);
    if (i < 50) {
      f.left().palm_velocity = Vector3d(0.8, 0.0, 0.0);
      f.right().palm_velocity = Vector3d(-0.8, 0.0, 0.0);
    }
    f.left().fingers[1].extended = !(i >= 100 && i < 130);
    f.right().grab_strength = i >= 150 && i < 250 ? 1.0 : 0.0;
    f.left().fingers[0].direction = testing::ThumbDirection(i >= 260 && i < 300 ? 65.0 : 20.0);
    if (i % 97 == 0) f.right().palm_velocity.x() = 50.0;  // dropped
  }

  const long before = AllocationCount();
  int claps = 0;
  int taps = 0;
  for (int i = 0; i < kFrames; ++i) {
    const Gestures& g = r.Update(&frames[i]);
    claps += g.clap ? 1 : 0;
    taps += g.tap >= 0 ? 1 : 0;
    r.Update(nullptr);
  }
  const long after = AllocationCount();
  EXPECT_EQ(after - before, 0u);
  EXPECT_EQ(claps, 1);
  EXPECT_EQ(taps, 1);
  EXPECT_EQ(r.dropped_frames(), 5u);  // i = 0, 97, 194, 291, 388
}

}  // namespace
}  // namespace handjog::gesture
