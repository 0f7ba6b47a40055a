// Proves SafetyFilter::Filter never touches the heap: global operator new and delete
// are replaced for this test binary by versions that count calls.

#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>

#include <gtest/gtest.h>

#include "safety/safety_filter.h"

namespace {
std::atomic<long> g_allocations{0};

void* CountedAlloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return CountedAlloc(size); }
void* operator new[](std::size_t size) { return CountedAlloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace handjog::safety {
namespace {

static_assert(noexcept(std::declval<SafetyFilter&>().Filter(
    std::declval<const MotionRequest&>(), 1.0, 0, nullptr, nullptr)));

TEST(SafetyAllocationTest, CounterSeesAllocations) {
  const long before = g_allocations.load();
  auto* p = new std::array<double, 64>();
  delete p;
  EXPECT_EQ(g_allocations.load() - before, 1);
}

TEST(SafetyAllocationTest, FilterDoesNotAllocate) {
  const std::string src = HANDJOG_SOURCE_DIR;
  SafetyFilter filter;
  filter.Configure(kinematics::RobotModel::FromUrdfFile(src + "/models/irb140.urdf"),
                   LoadSafetyConfig(src + "/models/cell_safety.yaml"), 0.004);
  RobotState s;
  s.position << 0.2, 0.3, -0.4, 0.5, 0.05, 1.2;   // joint 5 in its band: crossing runs
  filter.Reset(s);
  JointCommand cmd;
  const long before = g_allocations.load();
  for (int i = 0; i < 3000; ++i) {
    MotionRequest r;
    switch (i % 4) {
      case 0: r.kind = MotionKind::kTwist; r.twist << 0.3, -0.2, -0.25, 0.1, 0.0, 0.2; break;
      case 1: r.kind = MotionKind::kJointVelocity; r.joint_velocity << 1, -1, 1, 2, 2, 3; break;
      case 2: r.kind = MotionKind::kTwist; r.twist[1] = std::nan(""); break;
      default: break;  // hold
    }
    StepStatus st;
    filter.Filter(r, (i % 7) / 6.0, i, &cmd, &st);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace handjog::safety
