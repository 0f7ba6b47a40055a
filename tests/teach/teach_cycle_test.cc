// TeachCycle: the teaching mode inside the control cycle. Record arms, claps start
// and end a recording of the filtered commands; a playback started between cycles
// supplies the request until it ends, a clap or a lost link stops it.

#include "teach/teach_cycle.h"

#include <gtest/gtest.h>

#include "core/allocation_counter.h"  // replaces operator new: this binary only
#include "core/errors.h"
#include "teach_fixture.h"

namespace handjog::teach {
namespace {

using testing::Cell;
using testing::Deg;
using testing::Home;
using testing::Robot;

constexpr TeachRequest kNothing{};
constexpr TeachRequest kRecord{TeachAction::kRecord, -1};

JointCommand At(double q0) {
  JointCommand c;
  c.position = Home();
  c.position[0] = q0;
  return c;
}

class TeachCycleTest : public ::testing::Test {
 protected:
  void SetUp() override { cycle_.Configure(Robot(), Cell(), 0.004, 1.0); }
  // one cycle: before the filter (the request left as teleop made it: a hold), then
  // the filter's command `c`
  const TeachStatus& Cycle(const TeachRequest& ask, bool clap, const JointCommand& c,
                           bool link_lost = false) {
    request_ = MotionRequest{};
    played_ = cycle_.BeforeFilter(ask, clap, link_lost, c.position, &request_);
    cycle_.AfterFilter(c, c.position);
    return cycle_.status();
  }

  TeachCycle cycle_;
  MotionRequest request_;
  bool played_ = false;
};

TEST_F(TeachCycleTest, RecordArmsAndTheClapsFrameTheRecording) {
  // a clap before Record does nothing
  EXPECT_FALSE(Cycle(kNothing, true, At(0.0)).recording);
  const TeachStatus& armed = Cycle(kRecord, false, At(0.0));
  EXPECT_TRUE(armed.armed);
  EXPECT_EQ(armed.request.action, TeachAction::kRecord);
  EXPECT_FALSE(armed.recording);
  // the next clap starts it: that cycle's command is the first sample
  const TeachStatus& started = Cycle(kNothing, true, At(0.01));
  EXPECT_FALSE(started.armed);
  EXPECT_TRUE(started.recording);
  EXPECT_EQ(started.record_samples, 1);
  EXPECT_EQ(started.request.action, TeachAction::kNone);
  Cycle(kNothing, false, At(0.02));
  Cycle(kNothing, false, At(0.03));
  // the following clap ends it: its command is not recorded
  const TeachStatus& ended = Cycle(kNothing, true, At(0.04));
  EXPECT_FALSE(ended.recording);
  EXPECT_TRUE(ended.recorded);
  EXPECT_EQ(ended.record_samples, 3);
  // `recorded` holds for that one cycle only
  EXPECT_FALSE(Cycle(kNothing, false, At(0.05)).recorded);
  const Action a = cycle_.TakeRecording();
  ASSERT_EQ(a.samples.size(), 3u);
  EXPECT_EQ(a.samples[0].q[0], 0.01);
  EXPECT_EQ(a.samples[2].q[0], 0.03);
  EXPECT_EQ(a.samples[2].t, 0.008);
  EXPECT_FALSE(played_);
}

TEST_F(TeachCycleTest, AFullBufferEndsTheRecording) {
  // 1 s at 4 ms: 251 samples
  Cycle(kRecord, false, At(0.0));
  Cycle(kNothing, true, At(0.0));
  long cycles = 1;
  while (!cycle_.status().recorded) {
    ASSERT_LT(cycles, 300);
    Cycle(kNothing, false, At(0.0));
    ++cycles;
  }
  EXPECT_EQ(cycles, 251);
  EXPECT_EQ(cycle_.status().record_samples, 251);
  EXPECT_FALSE(cycle_.status().recording);
}

// a 0.4 s action that turns joint 1 by 0.1 rad within the planning limits
Action Turn() {
  Action a;
  a.name = "turn";
  a.period_s = 0.004;
  a.samples = JointBlend(Robot(), Home(), Home() + Deg(5.73, 0, 0, 0, 0, 0), 0.0,
                         PlanningLimits(Robot(), Cell()), 0.004);
  return a;
}

TEST_F(TeachCycleTest, APlaybackStartsFromTheReferenceAndSuppliesTheRequest) {
  const Action a = Turn();
  // the reference the last filter left: Home, so no approach is needed
  Cycle(kNothing, false, At(0.0));
  cycle_.StartPlayback(a);
  EXPECT_EQ(cycle_.player().approach_samples(), 0u);
  EXPECT_EQ(cycle_.player().plan().size(), a.samples.size());
  // each cycle commands the next sample: 0, 1, ... up to the second last
  for (std::size_t k = 0; k + 1 < a.samples.size(); ++k) {
    JointCommand c;
    c.position = a.samples[k].q;
    const TeachStatus& s = Cycle(kNothing, false, c);
    ASSERT_TRUE(played_) << k;
    EXPECT_TRUE(s.playing);
    EXPECT_EQ(s.play_sample, static_cast<long>(k));
    EXPECT_EQ(request_.kind, MotionKind::kJointVelocity);
    // on the path: the feed-forward of the samples' difference, no pull back
    const Vector6d want = (a.samples[k + 1].q - a.samples[k].q) / 0.004;
    EXPECT_EQ(request_.joint_velocity, want) << k;
  }
  // past the last sample: done by itself, the request left alone
  JointCommand end;
  end.position = a.samples.back().q;
  const TeachStatus& s = Cycle(kNothing, false, end);
  EXPECT_FALSE(played_);
  EXPECT_TRUE(s.play_done);
  EXPECT_FALSE(s.play_stopped);
  EXPECT_EQ(s.play_sample, -1);
  EXPECT_EQ(request_.kind, MotionKind::kHold);
}

TEST_F(TeachCycleTest, AnApproachComesFirstFromElsewhere) {
  const Action a = Turn();
  cycle_.StartPlayback(a, Deg(20, 0, 0, 0, 90, 0), 0.0);
  const std::size_t n0 = cycle_.player().approach_samples();
  ASSERT_GT(n0, 10u);
  for (std::size_t k = 0; k < n0; ++k) {
    const TeachStatus& s = Cycle(kNothing, false, At(0.0));
    EXPECT_TRUE(s.playing);
    EXPECT_EQ(s.play_sample, -1) << k;   // still approaching
  }
  EXPECT_EQ(Cycle(kNothing, false, At(0.0)).play_sample, 0);
}

TEST_F(TeachCycleTest, AClapOrALostLinkStopsAPlayback) {
  const Action a = Turn();
  for (const bool by_clap : {true, false}) {
    cycle_.StartPlayback(a, Home(), 0.0);
    Cycle(kNothing, false, At(0.0));
    const TeachStatus& s = Cycle(kNothing, by_clap, At(0.0), !by_clap);
    EXPECT_FALSE(played_);
    EXPECT_TRUE(s.play_done);
    EXPECT_TRUE(s.play_stopped);
    EXPECT_FALSE(s.playing);
    EXPECT_FALSE(cycle_.player().active());
  }
}

TEST_F(TeachCycleTest, ThePlaybackOfAnotherPeriodIsRefused) {
  Action a = Turn();
  a.period_s = 0.008;
  try {
    cycle_.StartPlayback(a);
    FAIL() << "played at another period";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "action \"turn\" was taught at period 0.008000 s, the control period "
                           "is 0.004000 s");
  }
}

TEST_F(TeachCycleTest, TheCycleAllocatesNothing) {
  const Action a = Turn();
  cycle_.StartPlayback(a, Home(), 0.0);
  const long before = AllocationCount();
  CountAllocations(true);
  // record while playing: every path of BeforeFilter and AfterFilter
  Cycle(kRecord, false, At(0.0));
  Cycle(kNothing, true, At(0.0));
  for (int k = 0; k < 200; ++k) Cycle(kNothing, false, At(0.001 * k));
  Cycle(kNothing, true, At(0.0));
  CountAllocations(false);
  EXPECT_EQ(AllocationCount() - before, 0);
}

}  // namespace
}  // namespace handjog::teach
