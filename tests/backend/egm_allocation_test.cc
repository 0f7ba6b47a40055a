// The EGM path allocates nothing once warm: 1000 cycles of a controller's EgmRobot
// (filled and serialized), the backend's ReadState + WriteCommand (parsed into its
// kept message, answered from its kept EgmSensor) and the controller reading the
// answer, with a truncated datagram refused every tenth cycle and a stranger's valid
// EgmRobot (foreign_peer) every tenth, count 0 heap allocations. protobuf reuses sub-messages and repeated-field capacity after the
// first message, which the warm-up cycles provide.

#include <gtest/gtest.h>

#include <vector>

#include "backend/egm/egm_backend.h"
#include "common/fake_egm_controller.h"
#include "core/allocation_counter.h"  // replaces operator new: this binary only

namespace handjog::backend {
namespace {

TEST(EgmAllocation, ReceiveAndReplyCyclesAllocateNothingAfterWarmUp) {
  EgmLinkOptions o;
  o.timeout_s = 0.0;  // lockstep: the loop's pace is the test's, not the wall clock's
  auto pc = MakeEgmBackend("egm:127.0.0.1:0", o);
  testing::FakeEgmController robot(pc->port());
  testing::FakeEgmController stranger(pc->port(), "127.0.0.2");
  // a message cut short, refused (truncated) on the robot's own address
  std::vector<std::uint8_t> cut(egm::kMaxEgmMessage);
  {
    abb::egm::EgmRobot m;
    egm::FillEgmRobot(robot.feedback(), &m);
    cut.resize(egm::SerializeEgm(m, cut.data(), cut.size()) - 4);
  }
  int ok = 0, replies_seen = 0;
  auto cycle = [&](int i) {
    if (i % 10 == 0) robot.SendBytes(cut.data(), cut.size());
    if (i % 10 == 5) stranger.Send();
    robot.feedback().position[0] = 0.0001 * i;  // a slow move, well inside the jump check
    robot.Send();
    if (!pc->WaitState(2.0)) return;
    const RobotState s = pc->ReadState();
    JointCommand c;
    c.position = s.position;
    c.velocity[0] = 0.025;
    c.stamp = s.stamp;
    pc->WriteCommand(c);
    if (robot.Receive(2.0)) ++replies_seen;
    if (s.valid) ++ok;
  };
  for (int i = 0; i < 20; ++i) cycle(i);
  ok = replies_seen = 0;
  const std::int64_t refused_before = pc->refused();
  const long before = AllocationCount();
  for (int i = 20; i < 1020; ++i) cycle(i);
  const long allocations = AllocationCount() - before;
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(ok, 1000);
  EXPECT_EQ(replies_seen, 1000);
  EXPECT_EQ(pc->refused() - refused_before, 200);
  EXPECT_EQ(pc->refused(EgmRefusal::kTruncated), 102);
  EXPECT_EQ(pc->refused(EgmRefusal::kForeignPeer), 102);
  EXPECT_EQ(pc->refused(), 204) << pc->reason();

  // the proof the count can fail: a fresh message per cycle allocates its parts
  const long fresh_before = AllocationCount();
  {
    abb::egm::EgmRobot fresh;
    egm::FillEgmRobot(robot.feedback(), &fresh);
  }
  EXPECT_GT(AllocationCount() - fresh_before, 0) << "the counter sees protobuf's allocations";
}

}  // namespace
}  // namespace handjog::backend
