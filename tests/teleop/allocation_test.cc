// The teleop stage of the control cycle allocates nothing: global operator new is
// replaced by a counting one for this test executable.

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "core/allocation_counter.h"  // replaces operator new: this binary only
#include "teleop/teleop.h"

namespace handjog::teleop {
namespace {

constexpr TimeNs kCycleNs = 4'000'000;

TEST(TeleopAllocationTest, CounterSeesAllocations) {
  const long before = AllocationCount();
  std::vector<int> v(100, 1);
  EXPECT_GT(AllocationCount(), before);
  EXPECT_EQ(v[99], 1);
}

TEST(TeleopAllocationTest, UpdateAllocatesNothingInEitherMode) {
  for (TeleopMode mode : {TeleopMode::kLinear, TeleopMode::kJoint}) {
    Teleop t;
    t.Configure(TeleopConfig{}, mode, 3);
    const long before = AllocationCount();
    TimeNs now = 0;
    int moving = 0;
    for (int i = 0; i < 2000; ++i) {
      now += kCycleNs;
      Gestures g;
      g.frame_fresh = i % 5 != 0;
      g.tracking = i < 1200 || i > 1900;
      g.clap = i == 10 || i == 1950;
      g.left_fist = i > 600 && i < 700;
      g.sphere.valid = g.tracking;
      g.sphere.size = 0.2;
      g.sphere.center = Vector3d(0.0, 0.2, 0.0005 * (i % 400));
      g.sphere.rotation = Vector3d(0.002 * (i % 400), 0.0, 0.0);
      const MotionRequest r = t.Update(g, now, i > 1500 && i < 1520);
      moving += r.kind != MotionKind::kHold ? 1 : 0;
    }
    EXPECT_EQ(AllocationCount() - before, 0);
    EXPECT_GT(moving, 0);
  }
}

}  // namespace
}  // namespace handjog::teleop
