// EgmBackend against a fake controller on loopback (tests/common/fake_egm_controller.h):
// feedback becomes the state in radians, each reply answers the newest EgmRobot once
// and echoes its seqno, hostile datagrams are refused by reason without touching the
// state, and motors off, EGM stopped or silence make the state invalid until a valid
// stream comes back.

#include "backend/egm/egm_backend.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "common/fake_egm_controller.h"
#include "core/errors.h"

namespace handjog::backend {
namespace {

using testing::FakeEgmController;

EgmLinkOptions Lockstep() {
  EgmLinkOptions o;
  o.timeout_s = 0.0;
  return o;
}

std::unique_ptr<EgmBackend> Loopback(const EgmLinkOptions& o) {
  return MakeEgmBackend("egm:127.0.0.1:0", o);
}

void SetPoseDeg(FakeEgmController* c, const std::vector<double>& deg) {
  for (int i = 0; i < 6; ++i) c->feedback().position[i] = egm::RadFromDeg(deg[i]);
}

// sends the controller's next message and waits until the backend has it
void Stream(FakeEgmController* c, EgmBackend* pc) {
  ASSERT_TRUE(c->Send());
  ASSERT_TRUE(pc->WaitState(2.0)) << pc->reason();
}

// waits until the backend has read `n` datagrams in all
void WaitReceived(EgmBackend* pc, std::int64_t n) {
  for (int i = 0; i < 400 && pc->received() < n; ++i) {
    pc->ReadState();
    if (pc->received() < n) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(pc->received(), n);
}

TEST(EgmBackend, StatesFlowAndRepliesEchoTheSeqnoInDegrees) {
  auto pc = Loopback(Lockstep());
  ASSERT_NE(pc->port(), 0);
  EXPECT_FALSE(pc->ReadState().valid) << "nothing yet";
  EXPECT_EQ(pc->state(), EgmLinkState::kWaiting);
  FakeEgmController robot(pc->port());
  robot.feedback().seqno = 41;
  SetPoseDeg(&robot, {10, -20, 30, -45, 90, 180});
  Stream(&robot, pc.get());
  const RobotState s = pc->ReadState();
  ASSERT_TRUE(s.valid) << pc->reason();
  EXPECT_EQ(pc->state(), EgmLinkState::kRunning);
  EXPECT_NEAR(s.position[0], 10 * M_PI / 180, 1e-12);
  EXPECT_NEAR(s.position[3], -45 * M_PI / 180, 1e-12);
  EXPECT_NEAR(s.position[5], M_PI, 1e-12);
  EXPECT_EQ(s.stamp, 4 * 1'000'000) << "header.tm (ms) as ns";
  EXPECT_EQ(s.velocity, Vector6d::Zero()) << "a session's first message has no velocity";

  JointCommand c;
  c.position = s.position;
  c.position[0] += 0.01;
  c.velocity << 0.25, 0, 0, 0, 0, 0;
  c.gripper = 1.0;
  pc->WriteCommand(c);
  ASSERT_TRUE(robot.Receive(2.0)) << egm::EgmRefusalName(robot.refusal());
  EXPECT_EQ(robot.sensor().header().seqno(), 42u) << "the robot's seqno, echoed";
  EXPECT_EQ(robot.sensor().header().mtype(), abb::egm::EgmHeader::MSGTYPE_CORRECTION);
  EXPECT_NEAR(robot.sensor().planned().joints().joints(0), 10.0 + 0.01 * 180 / M_PI, 1e-12);
  EXPECT_NEAR(robot.sensor().planned().joints().joints(4), 90.0, 1e-12);
  EXPECT_NEAR(robot.sensor().planned().joints().joints(5), 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(robot.sensor().speedref().joints().joints(0), 0.25 * 180 / M_PI);
  EXPECT_EQ(pc->replies(), 1);
  // one answer per EgmRobot: a second command before the next message sends nothing
  pc->WriteCommand(c);
  EXPECT_FALSE(robot.Pending(0.05));
  EXPECT_EQ(pc->replies(), 1);
  EXPECT_EQ(pc->ReadState().gripper, 1.0) << "EGM has no gripper: the last reference";

  // the robot follows; the next feedback carries the move and its velocity
  robot.Follow();
  Stream(&robot, pc.get());
  const RobotState s2 = pc->ReadState();
  EXPECT_NEAR(s2.position[0], c.position[0], 1e-12);
  EXPECT_NEAR(s2.velocity[0], 0.01 / 0.004, 1e-9) << "over 4 ms of header.tm";
  pc->WriteCommand(c);
  ASSERT_TRUE(robot.Receive(2.0));
  EXPECT_EQ(robot.sensor().header().seqno(), 43u);
  EXPECT_EQ(pc->accepted(), 2);
  EXPECT_EQ(pc->refused(), 0);
  EXPECT_FALSE(pc->link_was_lost());
}

TEST(EgmBackend, TheNewestOfABurstIsTheStateAndTheOneAnswered) {
  auto pc = Loopback(Lockstep());
  FakeEgmController robot(pc->port());
  for (int i = 0; i < 5; ++i) {
    robot.feedback().position[0] = 0.001 * i;
    ASSERT_TRUE(robot.Send());
  }
  WaitReceived(pc.get(), 5);
  EXPECT_NEAR(pc->ReadState().position[0], 0.004, 1e-12);
  pc->WriteCommand(JointCommand{});
  ASSERT_TRUE(robot.Receive(2.0));
  EXPECT_EQ(robot.sensor().header().seqno(), 5u);
  EXPECT_FALSE(robot.Pending(0.05)) << "one reply for the burst";
  EXPECT_EQ(pc->accepted(), 5);
}

TEST(EgmBackend, SeqnoWrapsAroundButNeverGoesBack) {
  auto pc = Loopback(Lockstep());
  FakeEgmController robot(pc->port());
  robot.feedback().seqno = 0xFFFFFFFEu;
  Stream(&robot, pc.get());                 // 0xFFFFFFFF
  Stream(&robot, pc.get());                 // 0: after it
  EXPECT_EQ(pc->feedback().seqno, 0u);
  EXPECT_EQ(pc->refused(EgmRefusal::kSeqBackwards), 0);
  // the controller repeats itself, then goes back
  robot.feedback().seqno = 0xFFFFFFFFu;     // Send() makes it 0 again
  ASSERT_TRUE(robot.Send());
  robot.feedback().seqno = 0xFFFFFFF0u;
  ASSERT_TRUE(robot.Send());
  WaitReceived(pc.get(), 4);
  EXPECT_EQ(pc->refused(EgmRefusal::kSeqBackwards), 2);
  EXPECT_EQ(pc->feedback().seqno, 0u);
  EXPECT_NE(std::string(pc->reason()).find("seq_backwards"), std::string::npos) << pc->reason();
}

// Each hostile datagram from the robot's own (pinned) address is refused with its
// counted reason; the state, the answered seqno and the validity stay as they were.
// (From any other address it is refused unread: the tests after this one.)
TEST(EgmBackend, HostileDatagramsAreRefusedByReasonAndNeverChangeTheState) {
  auto pc = Loopback(Lockstep());
  FakeEgmController robot(pc->port());
  SetPoseDeg(&robot, {5, 10, 15, 20, 25, 30});
  robot.feedback().seqno = 99;  // Send() counts first: 100
  Stream(&robot, pc.get());
  const RobotState before = pc->ReadState();
  ASSERT_TRUE(before.valid);
  pc->WriteCommand(JointCommand{});
  ASSERT_TRUE(robot.Receive(2.0));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  // well-formed EgmRobots that lie, each the next seqno after 100
  std::vector<std::pair<std::string, EgmRefusal>> sent;
  const egm::EgmFeedback honest = robot.feedback();
  auto lie = [&](const std::vector<double>& deg, EgmRefusal r, const char* what) {
    SetPoseDeg(&robot, deg);
    ASSERT_TRUE(robot.Send());
    robot.feedback() = honest;
    sent.emplace_back(what, r);
  };
  lie({5, 10, nan, 20, 25, 30}, EgmRefusal::kNonFinite, "NaN joint");
  lie({5, 10, 15, 20, 25, std::numeric_limits<double>::infinity()}, EgmRefusal::kNonFinite, "inf joint");
  lie({5, 10, 15, 20, 1e7, 30}, EgmRefusal::kOutOfRange, "absurd joint");
  lie({5 + 170, 10, 15, 20, 25, 30}, EgmRefusal::kJointJump, "joint 1 170 deg on in a cycle");
  // a truncated message, garbage, an EgmSensor, a 64 KiB datagram, five joints
  std::uint8_t buf[egm::kMaxEgmMessage];
  abb::egm::EgmRobot full;
  egm::FillEgmRobot(robot.feedback(), &full);
  const std::size_t n = egm::SerializeEgm(full, buf, sizeof buf);
  ASSERT_TRUE(robot.SendBytes(buf, n - 5));
  sent.emplace_back("truncated", EgmRefusal::kTruncated);
  const std::uint8_t garbage[] = {0x0A, 0xFF, 0xFF, 0xFF, 0x0F};
  ASSERT_TRUE(robot.SendBytes(garbage, sizeof garbage));
  sent.emplace_back("garbage", EgmRefusal::kTruncated);
  abb::egm::EgmSensor sensor;
  JointCommand far;
  far.position.setConstant(1.0);
  egm::FillEgmSensor(far, 101, 0, &sensor);
  ASSERT_TRUE(robot.SendMessage(sensor));
  sent.emplace_back("an EgmSensor", EgmRefusal::kNotEgmRobot);
  abb::egm::EgmRobot not_data = full;
  not_data.mutable_header()->set_mtype(abb::egm::EgmHeader::MSGTYPE_COMMAND);
  not_data.mutable_header()->set_seqno(600);
  ASSERT_TRUE(robot.SendMessage(not_data));
  sent.emplace_back("mtype COMMAND", EgmRefusal::kNotEgmRobot);
  const std::vector<std::uint8_t> giant(65507, 0x08);  // the largest IPv4 UDP payload
  ASSERT_TRUE(robot.SendBytes(giant.data(), giant.size()));
  sent.emplace_back("64 KiB", EgmRefusal::kOversized);
  abb::egm::EgmRobot five = full;
  five.mutable_feedback()->mutable_joints()->mutable_joints()->RemoveLast();
  five.mutable_header()->set_seqno(700);
  ASSERT_TRUE(robot.SendMessage(five));
  sent.emplace_back("five joints", EgmRefusal::kWrongCount);
  // and the robot's own address, going back in seqno with a new pose
  abb::egm::EgmRobot old = full;
  old.mutable_header()->set_seqno(99);
  old.mutable_feedback()->mutable_joints()->set_joints(0, 6.0);
  ASSERT_TRUE(robot.SendMessage(old));
  sent.emplace_back("seqno 99 after 100", EgmRefusal::kSeqBackwards);

  WaitReceived(pc.get(), 1 + static_cast<std::int64_t>(sent.size()));
  std::array<std::int64_t, egm::kNumEgmRefusals> expected{};
  for (const auto& [what, r] : sent) ++expected[static_cast<int>(r)];
  for (int r = 0; r < egm::kNumEgmRefusals; ++r)
    EXPECT_EQ(pc->refused(static_cast<EgmRefusal>(r)), expected[r])
        << egm::EgmRefusalName(static_cast<EgmRefusal>(r));
  EXPECT_EQ(pc->refused(), static_cast<std::int64_t>(sent.size()));
  EXPECT_EQ(pc->accepted(), 1);
  const RobotState after = pc->ReadState();
  EXPECT_TRUE(after.valid);
  EXPECT_EQ(after.position, before.position);
  EXPECT_EQ(after.velocity, before.velocity);
  EXPECT_EQ(after.stamp, before.stamp);
  EXPECT_EQ(pc->feedback().seqno, 100u);
  EXPECT_EQ(pc->state(), EgmLinkState::kRunning);
  // nothing new to answer, and nobody but the robot is ever answered
  pc->WriteCommand(far);
  EXPECT_FALSE(robot.Pending(0.05));
  EXPECT_FALSE(robot.Pending(0.0));

  // the robot's next message is taken and answered as if nothing happened
  Stream(&robot, pc.get());
  pc->WriteCommand(far);
  ASSERT_TRUE(robot.Receive(2.0));
  EXPECT_EQ(robot.sensor().header().seqno(), 101u);
}

// The first accepted EgmRobot pins the robot. A well-formed, plausible EgmRobot
// from another port of its host, or from another host, is refused unread
// (foreign_peer): the state, validity and seqno stay the robot's, nothing is sent to
// the stranger, and the robot's own message is still the one answered, even when the
// stranger spoke last.
TEST(EgmBackend, AForeignPeersValidEgmRobotIsRefusedCountedAndNeverAnswered) {
  auto pc = Loopback(Lockstep());
  FakeEgmController robot(pc->port());
  FakeEgmController neighbour(pc->port());              // the robot's host, another port
  FakeEgmController stranger(pc->port(), "127.0.0.2");  // another host
  SetPoseDeg(&robot, {5, 10, 15, 20, 25, 30});
  robot.feedback().seqno = 9;
  Stream(&robot, pc.get());
  const RobotState before = pc->ReadState();
  ASSERT_TRUE(before.valid);
  EXPECT_TRUE(pc->robot_pinned());
  EXPECT_EQ(pc->peer_text(), "127.0.0.1:" + std::to_string(robot.port()));

  // spoofs one cycle on: the next seqnos, a pose 0.1 deg away, motors off for one
  for (FakeEgmController* spoof : {&neighbour, &stranger}) {
    spoof->feedback().seqno = 10;
    SetPoseDeg(spoof, {5.1, 10, 15, 20, 25, 30});
    ASSERT_TRUE(spoof->Send());
  }
  neighbour.feedback().motors = egm::MotorState::kOff;
  ASSERT_TRUE(neighbour.Send());
  WaitReceived(pc.get(), 4);
  EXPECT_EQ(pc->refused(EgmRefusal::kForeignPeer), 3);
  EXPECT_EQ(pc->refused(), 3);
  EXPECT_EQ(pc->accepted(), 1);
  EXPECT_EQ(std::string(pc->reason()),
            "refused an EGM datagram: foreign_peer (from 127.0.0.1:" + std::to_string(neighbour.port()) +
                "; the robot is 127.0.0.1:" + std::to_string(robot.port()) + ")");
  const RobotState after = pc->ReadState();
  EXPECT_TRUE(after.valid) << "the spoofed motors off changed nothing";
  EXPECT_EQ(pc->state(), EgmLinkState::kRunning);
  EXPECT_EQ(after.position, before.position);
  EXPECT_EQ(after.velocity, before.velocity);
  EXPECT_EQ(after.stamp, before.stamp);
  EXPECT_EQ(pc->feedback().seqno, 10u);
  EXPECT_EQ(pc->links_lost(), 0);

  // the robot's message (seqno 10) is the one answered, though a stranger spoke last
  JointCommand c;
  c.position = before.position;
  pc->WriteCommand(c);
  ASSERT_TRUE(robot.Receive(2.0));
  EXPECT_EQ(robot.sensor().header().seqno(), 10u);
  EXPECT_EQ(pc->replies(), 1);
  EXPECT_FALSE(neighbour.Pending(0.05));
  EXPECT_FALSE(stranger.Pending(0.0));

  // the robot goes on; a stranger's message between two of its own changes nothing
  Stream(&robot, pc.get());
  ASSERT_TRUE(stranger.Send());
  WaitReceived(pc.get(), 6);
  pc->WriteCommand(c);
  ASSERT_TRUE(robot.Receive(2.0));
  EXPECT_EQ(robot.sensor().header().seqno(), 11u);
  EXPECT_EQ(pc->refused(EgmRefusal::kForeignPeer), 4);
  EXPECT_NE(std::string(pc->reason()).find("from 127.0.0.2:"), std::string::npos) << pc->reason();
  EXPECT_FALSE(stranger.Pending(0.05));
  EXPECT_FALSE(neighbour.Pending(0.0));
}

// Before anything is accepted nothing is pinned: a stranger's junk pins nothing, and
// the first valid EgmRobot, whoever sends it, pins its sender.
TEST(EgmBackend, OnlyAnAcceptedEgmRobotPinsTheRobot) {
  auto pc = Loopback(Lockstep());
  FakeEgmController stranger(pc->port(), "127.0.0.2");
  FakeEgmController robot(pc->port());
  const std::uint8_t junk[] = {0xFF};
  ASSERT_TRUE(stranger.SendBytes(junk, 1));
  WaitReceived(pc.get(), 1);
  EXPECT_EQ(pc->refused(EgmRefusal::kTruncated), 1);
  EXPECT_FALSE(pc->robot_pinned());
  EXPECT_EQ(pc->peer_text(), "");
  Stream(&robot, pc.get());
  EXPECT_EQ(pc->peer_text(), "127.0.0.1:" + std::to_string(robot.port()));
  ASSERT_TRUE(stranger.Send());
  WaitReceived(pc.get(), 3);
  EXPECT_EQ(pc->refused(EgmRefusal::kForeignPeer), 1);
  EXPECT_EQ(pc->accepted(), 1);
}

// A joint jump is held on; the same pose is believed once enough time has passed for
// the joint to get there at its top speed (x the tolerance).
TEST(EgmBackend, AJointJumpIsHeldUntilTheTopSpeedExplainsIt) {
  auto pc = Loopback(Lockstep());
  FakeEgmController robot(pc->port());
  Stream(&robot, pc.get());
  // 170 deg on joint 1 at once: it would take 340 ms at 250 deg/s x 2
  robot.feedback().position[0] = egm::RadFromDeg(170);
  ASSERT_TRUE(robot.Send());
  WaitReceived(pc.get(), 2);
  EXPECT_EQ(pc->refused(EgmRefusal::kJointJump), 1);
  EXPECT_EQ(pc->ReadState().position[0], 0.0);
  EXPECT_TRUE(pc->ReadState().valid) << "one odd message is ignored, not a lost link";
  EXPECT_NE(std::string(pc->reason()).find("joint 1 moved"), std::string::npos) << pc->reason();
  // after 0.5 s (250 deg at the limit) the robot may well be there
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  Stream(&robot, pc.get());
  EXPECT_NEAR(pc->ReadState().position[0], egm::RadFromDeg(170), 1e-12);
  EXPECT_EQ(pc->refused(EgmRefusal::kJointJump), 1);
}

TEST(EgmBackend, MotorsOffOrEgmStoppedMakeTheStateInvalidUntilItRunsAgain) {
  auto pc = Loopback(Lockstep());
  FakeEgmController robot(pc->port());
  Stream(&robot, pc.get());
  ASSERT_TRUE(pc->ReadState().valid);

  robot.feedback().motors = egm::MotorState::kOff;
  Stream(&robot, pc.get());
  EXPECT_FALSE(pc->ReadState().valid);
  EXPECT_EQ(pc->state(), EgmLinkState::kMotorsOff);
  EXPECT_EQ(pc->links_lost(), 1);
  EXPECT_STREQ(pc->reason(), "the robot reports motors off");
  // still answered: the controller expects a reply to every message
  pc->WriteCommand(JointCommand{});
  ASSERT_TRUE(robot.Receive(2.0));

  robot.feedback().motors = egm::MotorState::kOn;
  Stream(&robot, pc.get());
  EXPECT_TRUE(pc->ReadState().valid);
  EXPECT_EQ(pc->state(), EgmLinkState::kRunning);

  robot.feedback().mci = egm::MciState::kStopped;
  robot.feedback().rapid = egm::RapidState::kStopped;
  Stream(&robot, pc.get());
  EXPECT_FALSE(pc->ReadState().valid);
  EXPECT_EQ(pc->state(), EgmLinkState::kNotRunning);
  EXPECT_STREQ(pc->reason(), "the robot reports EGM stopped (mciState), RAPID stopped");
  EXPECT_FALSE(pc->ReadState().valid) << "stays invalid, counted once";
  EXPECT_EQ(pc->links_lost(), 2);

  robot.feedback().mci = egm::MciState::kRunning;
  Stream(&robot, pc.get());
  EXPECT_TRUE(pc->ReadState().valid);
  EXPECT_TRUE(pc->link_was_lost());
  EXPECT_EQ(pc->links_lost(), 2);
  EXPECT_EQ(pc->refused(), 0) << "states are not refusals";
}

// Silence past the timeout makes the state invalid and ends the session: a
// controller that comes back counting from 1 at another pose is believed at once.
TEST(EgmBackend, SilenceMakesTheStateInvalidAndANewStreamValidAgain) {
  EgmLinkOptions o;
  o.timeout_s = 0.25;  // long enough that a loaded machine does not time out early
  auto pc = Loopback(o);
  FakeEgmController robot(pc->port());
  robot.feedback().seqno = 1000;
  Stream(&robot, pc.get());
  ASSERT_TRUE(pc->ReadState().valid);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const RobotState silent = pc->ReadState();
  EXPECT_FALSE(silent.valid);
  EXPECT_EQ(pc->state(), EgmLinkState::kSilent);
  EXPECT_STREQ(pc->reason(), "no EgmRobot for 250 ms");
  EXPECT_EQ(pc->links_lost(), 1);

  FakeEgmController restarted(pc->port());  // a new controller session, new port too
  SetPoseDeg(&restarted, {90, 0, 0, 0, 0, 0});
  Stream(&restarted, pc.get());
  const RobotState back = pc->ReadState();
  EXPECT_TRUE(back.valid);
  EXPECT_NEAR(back.position[0], M_PI / 2, 1e-12);
  EXPECT_EQ(pc->feedback().seqno, 1u);
  EXPECT_EQ(pc->refused(), 0);
  EXPECT_EQ(pc->links_lost(), 1);
}

// The same through WaitState alone: the silence is judged before the new message, so
// the restarted controller's seqno 1 is not "backwards" from the old session's.
TEST(EgmBackend, AfterASilenceWaitStateTakesARestartedController) {
  EgmLinkOptions o;
  o.timeout_s = 0.25;
  auto pc = Loopback(o);
  FakeEgmController robot(pc->port());
  robot.feedback().seqno = 1000;
  Stream(&robot, pc.get());
  ASSERT_TRUE(pc->ReadState().valid);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  FakeEgmController restarted(pc->port());
  Stream(&restarted, pc.get());
  EXPECT_EQ(pc->refused(), 0) << pc->reason();
  EXPECT_EQ(pc->feedback().seqno, 1u);
  EXPECT_TRUE(pc->ReadState().valid);
  EXPECT_EQ(pc->links_lost(), 1) << "the silence was a loss";
}

// The port is pinned for a session, the host for good. During the session another
// port of the robot's host is a stranger; after a silence (a RAPID restart) the
// pinned host's fresh handshake from a new port starts the next session and pins that
// port, while another host is still refused.
TEST(EgmBackend, AfterALinkLossThePinnedHostRestartsFromANewPort) {
  EgmLinkOptions o;
  o.timeout_s = 0.25;
  auto pc = Loopback(o);
  FakeEgmController robot(pc->port());
  FakeEgmController restarted(pc->port());  // RAPID restarted: a new port
  FakeEgmController stranger(pc->port(), "127.0.0.2");
  robot.feedback().seqno = 1000;
  Stream(&robot, pc.get());
  ASSERT_TRUE(restarted.Send());
  WaitReceived(pc.get(), 2);
  EXPECT_EQ(pc->refused(EgmRefusal::kForeignPeer), 1) << "a new port mid-session";

  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  EXPECT_FALSE(pc->ReadState().valid);
  EXPECT_EQ(pc->links_lost(), 1);
  ASSERT_TRUE(stranger.Send());
  WaitReceived(pc.get(), 3);
  EXPECT_EQ(pc->refused(EgmRefusal::kForeignPeer), 2) << "another host, even after the loss";
  EXPECT_NE(std::string(pc->reason()).find("the robot is 127.0.0.1, any port"), std::string::npos)
      << pc->reason();
  EXPECT_EQ(pc->accepted(), 1);

  SetPoseDeg(&restarted, {45, 0, 0, 0, 0, 0});
  Stream(&restarted, pc.get());
  EXPECT_TRUE(pc->ReadState().valid);
  EXPECT_NEAR(pc->ReadState().position[0], M_PI / 4, 1e-12);
  EXPECT_EQ(pc->peer_text(), "127.0.0.1:" + std::to_string(restarted.port()));
  pc->WriteCommand(JointCommand{});
  ASSERT_TRUE(restarted.Receive(2.0));
  EXPECT_EQ(restarted.sensor().header().seqno(), 2u);
  // now the old port is the stranger
  ASSERT_TRUE(robot.Send());
  WaitReceived(pc.get(), 5);
  EXPECT_EQ(pc->refused(EgmRefusal::kForeignPeer), 3);
  EXPECT_FALSE(robot.Pending(0.05));
}

// options.robot_host pins the host before anything arrives, so no stranger can be
// first; robot_port pins the port for good, across sessions too.
TEST(EgmBackend, AGivenRobotAddressIsPinnedFromTheStart) {
  EgmLinkOptions o;
  o.timeout_s = 0.25;
  o.robot_host = "127.0.0.2";
  auto pc = Loopback(o);
  EXPECT_TRUE(pc->robot_pinned());
  FakeEgmController first(pc->port());  // 127.0.0.1: first, but not the robot
  FakeEgmController robot(pc->port(), "127.0.0.2");
  ASSERT_TRUE(first.Send());
  WaitReceived(pc.get(), 1);
  EXPECT_EQ(pc->refused(EgmRefusal::kForeignPeer), 1);
  EXPECT_FALSE(pc->ReadState().valid);
  EXPECT_EQ(pc->state(), EgmLinkState::kWaiting);
  Stream(&robot, pc.get());
  EXPECT_TRUE(pc->ReadState().valid);
  EXPECT_EQ(pc->peer_text(), "127.0.0.2:" + std::to_string(robot.port()));

  EgmLinkOptions fixed = o;
  fixed.robot_port = robot.port();
  auto pc2 = Loopback(fixed);
  FakeEgmController other_port(pc2->port(), "127.0.0.2");
  ASSERT_TRUE(other_port.Send());
  WaitReceived(pc2.get(), 1);
  EXPECT_EQ(pc2->refused(EgmRefusal::kForeignPeer), 1);
  EXPECT_NE(std::string(pc2->reason()).find("the robot is 127.0.0.2:" + std::to_string(robot.port())),
            std::string::npos)
      << pc2->reason();

  for (const auto& [host, port] : std::vector<std::pair<std::string, int>>{{"robot.lab", 0}, {"", 6510}}) {
    EgmLinkOptions bad;
    bad.robot_host = host;
    bad.robot_port = static_cast<std::uint16_t>(port);
    try {
      Loopback(bad);
      ADD_FAILURE() << host << ":" << port << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("egm: ", 0), 0u) << e.what();
    }
  }
}

TEST(EgmBackend, LockstepNeverTimesOut) {
  auto pc = Loopback(Lockstep());
  FakeEgmController robot(pc->port());
  Stream(&robot, pc.get());
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_TRUE(pc->ReadState().valid);
  EXPECT_FALSE(pc->WaitState(0.01)) << "nothing new";
  EXPECT_FALSE(pc->link_was_lost());
}

TEST(EgmBackend, SpecsAndTheirErrors) {
  auto a = MakeEgmBackend("egm:127.0.0.1:0", Lockstep());
  EXPECT_NE(a->port(), 0);
  auto b = MakeEgmBackend("egm:0", Lockstep());
  EXPECT_NE(b->port(), 0);
  for (const std::string bad : {"egm:", "egm:70000", "egm:x", "egm:host.example:6510",
                                "egm:1.2.3:6510", "egmx", "udp:6510", "egm:6510:1"}) {
    try {
      MakeEgmBackend(bad, Lockstep());
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--backend", 0), 0u) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  // a port in use is the environment's fault
  EXPECT_THROW(MakeEgmBackend("egm:127.0.0.1:" + std::to_string(a->port()), Lockstep()),
               EnvironmentError);
  EgmLinkOptions o;
  o.speed_tolerance = 0.0;
  EXPECT_THROW(MakeEgmBackend("egm:127.0.0.1:0", o), InputError);
}

}  // namespace
}  // namespace handjog::backend
