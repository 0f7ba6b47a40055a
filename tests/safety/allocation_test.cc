// Proves SafetyFilter::Filter never touches the heap: global operator new and delete
// are replaced for this test binary by versions that count calls.

#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>

#include <gtest/gtest.h>

#include "common/files.h"
#include "core/allocation_counter.h"  // replaces operator new: this binary only
#include "safety/safety_config_yaml.h"
#include "safety/safety_filter.h"

namespace handjog::safety {
namespace {

static_assert(noexcept(std::declval<SafetyFilter&>().Filter(
    std::declval<const MotionRequest&>(), 1.0, 0, nullptr, nullptr)));

TEST(SafetyAllocationTest, CounterSeesAllocations) {
  const long before = AllocationCount();
  // the pointer escapes through a volatile, so the compiler may not elide the
  // new/delete pair (C++14 allows that for an unobserved allocation; GCC 12 does)
  static std::array<double, 64>* volatile escaped = nullptr;
  escaped = new std::array<double, 64>();
  delete escaped;
  EXPECT_EQ(AllocationCount() - before, 1);
}

// the IRB 140 in the lab cell, at the 4 ms cycle
void ConfigureForTheCell(SafetyFilter* filter) {
  const std::string& src = handjog::testing::kRoot;
  filter->Configure(kinematics::RobotModel::FromUrdfFile(src + "/models/irb140.urdf"),
                    LoadSafetyConfig(src + "/models/cell_safety.yaml"), 0.004);
}

TEST(SafetyAllocationTest, FilterDoesNotAllocate) {
  SafetyFilter filter;
  ConfigureForTheCell(&filter);
  RobotState s;
  s.position << 0.2, 0.3, -0.4, 0.5, 0.05, 1.2;   // joint 5 in its band: crossing runs
  filter.Reset(s);
  JointCommand cmd;
  const long before = AllocationCount();
  for (int i = 0; i < 3000; ++i) {
    MotionRequest r;
    switch (i % 4) {
      case 0: r.kind = MotionKind::kTwist; r.twist << 0.3, -0.2, -0.25, 0.1, 0.0, 0.2; break;
      case 1: r.kind = MotionKind::kJointVelocity; r.joint_velocity << 1, -1, 1, 2, 2, 3; break;
      case 2: r.kind = MotionKind::kTwist; r.twist[1] = std::nan(""); break;
      default: break;  // hold
    }
    // grab and release in turn: the grip rules' holding update runs too
    r.gripper = (i / 8) % 2 == 0 ? GripperCommand::kGrab : GripperCommand::kRelease;
    StepStatus st;
    filter.Filter(r, (i % 7) / 6.0, i, &cmd, &st);
  }
  EXPECT_EQ(AllocationCount() - before, 0);
}

TEST(SafetyAllocationTest, RestingAtTheTableDoesNotAllocate) {
  // the wall_stop route: tool down, jogged onto the table guard and held there, then
  // at rest: the fingers over the table box's top face (its exact face distance, the
  // constraints it shares with the guard plane skipped) and the cycles that keep the
  // last build
  SafetyFilter filter;
  ConfigureForTheCell(&filter);
  RobotState s;
  s.position << 0.0, 0.0, 0.0, 0.0, M_PI / 2, 0.0;
  filter.Reset(s);
  JointCommand cmd;
  const long before = AllocationCount();
  for (int i = 0; i < 1500; ++i) {
    MotionRequest r;
    if (i < 1000) {
      r.kind = MotionKind::kTwist;
      r.twist << 0.0, 0.0, -0.25, 0.0, 0.0, 0.0;
    }
    StepStatus st;
    filter.Filter(r, 1.0, i, &cmd, &st);
  }
  EXPECT_EQ(AllocationCount() - before, 0);
  // it did come to rest over the table: the last cycles kept their build
  EXPECT_EQ(filter.scratch().prepared_for.q_ref, filter.reference());
  EXPECT_GT(filter.num_constraints(), 0);
}

}  // namespace
}  // namespace handjog::safety
