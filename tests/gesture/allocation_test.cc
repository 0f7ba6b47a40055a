// The gesture stage of the control cycle allocates nothing: global operator new is
// replaced by a counting one for this test executable.

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "gesture/gesture_recognizer.h"
#include "test_frames.h"

namespace {
std::size_t g_allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace handjog::gesture {
namespace {

using testing::kFramePeriodNs;
using testing::TwoHands;

TEST(GestureAllocationTest, CounterSeesAllocations) {
  const std::size_t before = g_allocations;
  std::vector<int> v(100, 1);
  EXPECT_GT(g_allocations, before);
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

  const std::size_t before = g_allocations;
  int claps = 0;
  int taps = 0;
  for (int i = 0; i < kFrames; ++i) {
    const Gestures& g = r.Update(&frames[i]);
    claps += g.clap ? 1 : 0;
    taps += g.tap >= 0 ? 1 : 0;
    r.Update(nullptr);
  }
  const std::size_t after = g_allocations;
  EXPECT_EQ(after - before, 0u);
  EXPECT_EQ(claps, 1);
  EXPECT_EQ(taps, 1);
  EXPECT_EQ(r.dropped_frames(), 5u);  // i = 0, 97, 194, 291, 388
}

}  // namespace
}  // namespace handjog::gesture
