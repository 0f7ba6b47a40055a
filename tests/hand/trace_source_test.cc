// TraceSource: the newest due frame, once, on the caller's clock; no allocation.
#include "hand/trace_source.h"

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "core/allocation_counter.h"  // replaces operator new: this binary only

namespace handjog::hand {
namespace {

constexpr TimeNs kStart = 1'000'000'000;  // the clock time of the trace's t = 0

Trace OneSecond() {
  return LoadTraceString(
      "version: 1\nduration_s: 1\nhands:\n  right:\n    start: {palm_mm: [0, 200, 0]}\n", "x");
}

TEST(TraceSourceTest, NewestDueFrameOnce) {
  const Trace trace = OneSecond();
  ASSERT_EQ(trace.frames.size(), 201u);
  TraceSource source(trace, kStart);
  HandFrame f;

  // nothing before the start
  EXPECT_FALSE(source.Poll(0, &f));
  EXPECT_FALSE(source.Poll(kStart - 1, &f));
  // the first frame exactly at the start, then not again
  ASSERT_TRUE(source.Poll(kStart, &f));
  EXPECT_EQ(f.id, 1);
  EXPECT_EQ(f.timestamp, 0);
  EXPECT_TRUE(f.right().present);
  EXPECT_FALSE(source.Poll(kStart, &f));
  EXPECT_FALSE(source.Poll(kStart + 4'999'999, &f));
  // the next frame when it is due
  ASSERT_TRUE(source.Poll(kStart + 5'000'000, &f));
  EXPECT_EQ(f.id, 2);
  // a late poll skips to the newest due frame
  ASSERT_TRUE(source.Poll(kStart + 52'000'000, &f));
  EXPECT_EQ(f.id, 11);
  EXPECT_EQ(f.timestamp, 50'000'000);
  // a clock going back returns nothing and loses nothing
  EXPECT_FALSE(source.Poll(kStart, &f));
  ASSERT_TRUE(source.Poll(kStart + 55'000'000, &f));
  EXPECT_EQ(f.id, 12);
  // past the end: the last frame once, then nothing
  ASSERT_TRUE(source.Poll(kStart + 10 * kNsPerSecond, &f));
  EXPECT_EQ(f.id, 201);
  EXPECT_FALSE(source.Poll(kStart + 20 * kNsPerSecond, &f));
  EXPECT_EQ(f.id, 201);  // untouched
}

TEST(TraceSourceTest, EmptyTraceNeverReturns) {
  const Trace empty;
  TraceSource source(empty);
  HandFrame f;
  EXPECT_FALSE(source.Poll(kNsPerSecond, &f));
}

TEST(TraceSourceTest, PollNeverAllocates) {
  const Trace trace = OneSecond();
  TraceSource source(trace, kStart);
  HandFrame f;
  int returned = 0;
  const long before = AllocationCount();
  // a 250 Hz control cycle against 200 Hz frames
  for (TimeNs now = kStart; now <= kStart + kNsPerSecond; now += 4'000'000) {
    if (source.Poll(now, &f)) ++returned;
  }
  EXPECT_EQ(AllocationCount(), before);
  EXPECT_EQ(returned, 201);
  EXPECT_EQ(f.id, 201);
}

}  // namespace
}  // namespace handjog::hand
