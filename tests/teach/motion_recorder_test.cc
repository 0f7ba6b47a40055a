// MotionRecorder: one sample per cycle of the filtered command, a buffer sized once
// that stops the recording when it is full.

#include "teach/motion_recorder.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace handjog::teach {
namespace {

JointCommand Command(double q0, double qd0, double gripper) {
  JointCommand c;
  c.position[0] = q0;
  c.velocity[0] = qd0;
  c.gripper = gripper;
  return c;
}

TEST(MotionRecorder, RecordsEachCommandAtThePeriod) {
  MotionRecorder r;
  r.Configure(0.004, 1.0);
  EXPECT_FALSE(r.recording());
  r.Append(Command(9.0, 9.0, 1.0));   // not recording: ignored
  EXPECT_EQ(r.size(), 0u);
  r.Start();
  for (int k = 0; k < 3; ++k) r.Append(Command(0.1 * k, 0.5, k == 2 ? 1.0 : 0.0));
  r.Stop();
  r.Append(Command(7.0, 7.0, 0.0));   // stopped: ignored
  EXPECT_FALSE(r.recording());
  const Action a = r.TakeAction();
  EXPECT_EQ(a.period_s, 0.004);
  ASSERT_EQ(a.samples.size(), 3u);
  EXPECT_EQ(a.samples[0].t, 0.0);
  EXPECT_EQ(a.samples[1].t, 0.004);
  EXPECT_EQ(a.samples[2].t, 0.008);
  EXPECT_EQ(a.samples[1].q[0], 0.1);
  EXPECT_EQ(a.samples[2].qd[0], 0.5);
  EXPECT_EQ(a.samples[1].gripper, 0.0);
  EXPECT_EQ(a.samples[2].gripper, 1.0);
  // a new recording drops the old one
  r.Start();
  r.Append(Command(3.0, 0.0, 0.0));
  ASSERT_EQ(r.TakeAction().samples.size(), 1u);
  EXPECT_EQ(r.TakeAction().samples[0].q[0], 3.0);
}

TEST(MotionRecorder, StopsByItselfWhenTheBufferIsFull) {
  MotionRecorder r;
  // 0.02 s at 4 ms: 5 periods, 6 samples
  r.Configure(0.004, 0.02);
  r.Start();
  for (int k = 0; k < 5; ++k) r.Append(Command(k, 0.0, 0.0));
  EXPECT_TRUE(r.recording());
  EXPECT_FALSE(r.full());
  r.Append(Command(5, 0.0, 0.0));
  EXPECT_FALSE(r.recording());
  EXPECT_TRUE(r.full());
  r.Append(Command(6, 0.0, 0.0));
  EXPECT_EQ(r.size(), 6u);
  EXPECT_EQ(r.TakeAction().samples.back().q[0], 5.0);
}

TEST(MotionRecorder, ABadSizeIsRefused) {
  MotionRecorder r;
  try {
    r.Configure(0.0, 1.0);
    FAIL() << "period 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "recorder period and length must be positive");
  }
  EXPECT_THROW(r.Configure(0.004, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace handjog::teach
