// The LabComm link end to end over loopback: controller LinkBackend <-> robot-side
// ExtctrlTwin in front of the MuJoCo twin, both wire contracts, all versions.

#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "backend/labcomm/extctrl_twin.h"
#include "backend/labcomm/link_backend.h"
#include "backend/sim/sim_backend.h"
#include "common/files.h"
#include "core/errors.h"

namespace handjog::backend {
namespace {

const std::string kCell = handjog::testing::kRoot + "/models/lab_cell.xml";

Vector6d StartPose() {
  Vector6d q;
  q << 0.1, 0.2, -0.1, 0.3, 1.2, -0.2;
  return q;
}

// The twist of joint velocity qd at q, from MuJoCo (a stand-in for the
// controller's URDF kinematics in this test).
class MujocoTwist final : public TwistMap {
 public:
  explicit MujocoTwist(const SimBackend& sim) : sim_(sim), d_(mj_makeData(sim.model())) {}
  ~MujocoTwist() override { mj_deleteData(d_); }
  Vector6d Twist(const Vector6d& q, const Vector6d& qd) const noexcept override {
    const mjModel* m = sim_.model();
    std::vector<mjtNum> jp(3 * m->nv), jr(3 * m->nv);
    for (int i = 0; i < kNumJoints; ++i) d_->qpos[m->jnt_qposadr[i]] = q[i];
    mj_kinematics(m, d_);
    mj_comPos(m, d_);
    mj_jacSite(m, d_, jp.data(), jr.data(), sim_.tcp_site());
    Vector6d t = Vector6d::Zero();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < kNumJoints; ++c) {
        t[r] += jp[r * m->nv + m->jnt_dofadr[c]] * qd[c];
        t[r + 3] += jr[r * m->nv + m->jnt_dofadr[c]] * qd[c];
      }
    return t;
  }

 private:
  const SimBackend& sim_;
  mjData* d_;
};

struct Pair {
  std::unique_ptr<SimBackend> sim;
  std::unique_ptr<MujocoTwist> twist;
  std::unique_ptr<LinkBackend> link;
  std::unique_ptr<ExtctrlTwin> twin;
};

Pair Connect(labcomm::Version v, WireContract wire, bool twin_listens) {
  Pair p;
  p.sim = SimBackend::Load(kCell);
  p.sim->Reset(StartPose(), 0.0);
  p.twist = std::make_unique<MujocoTwist>(*p.sim);
  LinkOptions lo;
  lo.version = v;
  lo.wire = wire;
  lo.twist = p.twist.get();
  lo.timeout_s = 0;
  lo.type_bindings = v == labcomm::Version::k2014Pre;
  TwinOptions to;
  to.version = v;
  to.wire = wire;
  to.timeout_s = 0;
  LinkEndpoint server{true, "127.0.0.1", 0};
  if (twin_listens) {
    to.endpoint = server;
    p.twin = std::make_unique<ExtctrlTwin>(*p.sim, to);
    p.link = std::make_unique<LinkBackend>(LinkEndpoint{false, "127.0.0.1", p.twin->port()}, lo);
  } else {
    p.link = std::make_unique<LinkBackend>(server, lo);
    to.endpoint = LinkEndpoint{false, "127.0.0.1", p.link->port()};
    p.twin = std::make_unique<ExtctrlTwin>(*p.sim, to);
  }
  for (int i = 0; i < 200 && (p.link->state() != LinkState::kConnected ||
                              p.twin->state() != LinkState::kConnected); ++i) {
    p.link->WaitConnected(0.01);
    p.twin->Poll();
  }
  EXPECT_EQ(p.link->state(), LinkState::kConnected);
  EXPECT_EQ(p.twin->state(), LinkState::kConnected);
  return p;
}

TEST(LabcommLink, JointContractPassesTheReferenceThroughEveryVersion) {
  for (labcomm::Version v : {labcomm::Version::k2014, labcomm::Version::k2014Pre,
                             labcomm::Version::k2013, labcomm::Version::k2006}) {
    Pair p = Connect(v, WireContract::kJoint, v == labcomm::Version::k2013);
    p.twin->SendState();
    ASSERT_TRUE(p.link->WaitState(2.0)) << labcomm::VersionName(v);
    const RobotState s = p.link->ReadState();
    EXPECT_TRUE(s.valid);
    EXPECT_EQ(s.position, p.sim->ReadState().position);
    JointCommand c;
    c.position = StartPose();
    c.velocity << 0.1, -0.2, 0.05, 0, 0.3, 0;
    c.gripper = 1.0;
    c.stamp = 42;
    for (int k = 0; k < 3; ++k) {
      p.link->WriteCommand(c);
      ASSERT_TRUE(p.twin->ReceiveCommand(2.0));
    }
    EXPECT_EQ(p.twin->last_command().position, c.position);
    EXPECT_EQ(p.twin->last_command().velocity, c.velocity);
    EXPECT_EQ(p.twin->last_command().gripper, 1.0);
    EXPECT_EQ(p.twin->last_sequence(), 3);
  }
}

TEST(LabcommLink, LegacySendsOneJointAsJogByJoint) {
  Pair p = Connect(labcomm::Version::k2013, WireContract::kLegacy, false);
  JointCommand c;
  c.position = StartPose();
  c.velocity[2] = -0.15;
  p.link->WriteCommand(c);
  ASSERT_TRUE(p.twin->ReceiveCommand(2.0));
  EXPECT_EQ(p.twin->last_command().position, StartPose());
  EXPECT_EQ(p.twin->last_command().velocity, c.velocity);
  // the twin integrates once per period: the next reference starts further on
  p.link->WriteCommand(c);
  ASSERT_TRUE(p.twin->ReceiveCommand(2.0));
  EXPECT_DOUBLE_EQ(p.twin->last_command().position[2], StartPose()[2] - 0.15 * 0.004);
}

TEST(LabcommLink, LegacyTwistComesBackAsTheSameJointVelocity) {
  Pair p = Connect(labcomm::Version::k2014, WireContract::kLegacy, true);
  JointCommand c;
  c.position = StartPose();
  c.velocity << 0.1, -0.2, 0.05, 0.02, 0.3, -0.1;
  c.gripper = 1.0;
  p.link->WriteCommand(c);
  ASSERT_TRUE(p.twin->ReceiveCommand(2.0));
  for (int i = 0; i < kNumJoints; ++i)
    EXPECT_NEAR(p.twin->last_command().velocity[i], c.velocity[i], 1e-9) << i;
  EXPECT_EQ(p.twin->last_command().gripper, 1.0);
  // feedback: joint positions and the gripper
  p.twin->SendState();
  ASSERT_TRUE(p.link->WaitState(2.0));
  const RobotState s = p.link->ReadState();
  EXPECT_TRUE(s.valid);
  EXPECT_EQ(s.position, p.sim->ReadState().position);
}

// The robot side supervises the references (issue 16, item 9): absurd ones are
// refused, counted by reason and held through; the next sane one is followed.
TEST(LabcommLink, TheTwinRefusesAbsurdReferencesHoldsAndRecovers) {
  Pair p = Connect(labcomm::Version::k2014, WireContract::kJoint, true);
  const Vector6d start = StartPose();
  JointCommand c;
  c.position = start;
  c.velocity << 0.1, 0, 0, 0, 0, 0;
  p.link->WriteCommand(c);
  ASSERT_TRUE(p.twin->ReceiveCommand(2.0));
  EXPECT_EQ(p.twin->commands(), 1);
  EXPECT_FALSE(p.twin->holding());
  const JointCommand accepted = p.twin->last_command();

  auto send = [&](const JointCommand& cmd) {
    p.link->WriteCommand(cmd);
    ASSERT_TRUE(p.twin->ReceiveCommand(2.0));
  };
  // where the twin holds: the last accepted reference one period on, at standstill
  auto expect_held = [&](const char* what) {
    EXPECT_TRUE(p.twin->holding()) << what;
    EXPECT_EQ(p.twin->commands(), 1) << what;
    EXPECT_EQ(p.twin->last_command().velocity, Vector6d::Zero()) << what;
    EXPECT_NEAR(p.twin->last_command().position[0], accepted.position[0] + 0.1 * 0.004, 1e-12) << what;
    for (int i = 1; i < kNumJoints; ++i) EXPECT_EQ(p.twin->last_command().position[i], start[i]) << what;
  };
  JointCommand bad = c;
  bad.position[0] = 1e300;
  send(bad);
  expect_held("1e300");
  EXPECT_EQ(p.twin->refused(Refusal::kOutOfRange), 1);
  EXPECT_STREQ(p.twin->last_refusal(), "joint 1 at 1e+300 rad is outside its range -3.142..3.142");
  bad = c;
  bad.position[2] = 0.8726646259971648 + 0.01;  // joint 3's upper limit (+50 deg) and a bit
  send(bad);
  expect_held("beyond joint 3's range");
  EXPECT_EQ(p.twin->refused(Refusal::kOutOfRange), 2);
  bad = c;
  bad.position[1] += 10 * Irb140MaxJointSpeed()[1] * 0.004;  // a step of 10x joint 2's top speed
  send(bad);
  expect_held("10x speed step");
  EXPECT_EQ(p.twin->refused(Refusal::kTooFast), 1);
  bad = c;
  bad.velocity[4] = 3 * Irb140MaxJointSpeed()[4];  // a velocity of 3x the top speed
  send(bad);
  expect_held("3x velocity");
  EXPECT_EQ(p.twin->refused(Refusal::kTooFast), 2);
  bad = c;
  bad.position[5] = NAN;
  send(bad);
  expect_held("NaN");
  EXPECT_EQ(p.twin->refused(Refusal::kNonFinite), 1);
  bad = c;
  bad.gripper = INFINITY;
  send(bad);
  EXPECT_EQ(p.twin->refused(Refusal::kNonFinite), 2);
  EXPECT_EQ(p.twin->refused(), 6);
  // the link stays up (a refused reference is not a protocol error) and the next
  // sane reference is followed; the sequence applied skips the refused ones
  EXPECT_EQ(p.twin->state(), LinkState::kConnected);
  JointCommand sane = c;
  sane.position[0] += 0.1 * 0.004;
  send(sane);
  EXPECT_FALSE(p.twin->holding());
  EXPECT_EQ(p.twin->commands(), 2);
  EXPECT_EQ(p.twin->last_command().position, sane.position);
  EXPECT_EQ(p.twin->last_command().velocity, sane.velocity);
  EXPECT_EQ(p.twin->last_sequence(), 8);
}

TEST(LabcommLink, TheLegacyTwinRefusesTooFastJogsAndStopsAtTheRange) {
  Pair p = Connect(labcomm::Version::k2006, WireContract::kLegacy, false);
  JointCommand c;
  c.position = StartPose();
  c.velocity[0] = 10 * Irb140MaxJointSpeed()[0];  // joint 1 jogged at 10x its top speed
  p.link->WriteCommand(c);
  ASSERT_TRUE(p.twin->ReceiveCommand(2.0));
  EXPECT_EQ(p.twin->refused(Refusal::kTooFast), 1);
  EXPECT_EQ(p.twin->commands(), 0);
  EXPECT_EQ(p.twin->last_command().position, StartPose());
  EXPECT_EQ(p.twin->last_command().velocity, Vector6d::Zero());
  // joint 5 jogged up at its top speed: the integrated reference stops at +115 deg
  c.velocity = Vector6d::Zero();
  c.velocity[4] = Irb140MaxJointSpeed()[4];
  const double upper = 2.007128639793479;
  int accepted = 0;
  for (int k = 0; k < 200; ++k) {
    p.link->WriteCommand(c);
    ASSERT_TRUE(p.twin->ReceiveCommand(2.0));
    accepted += !p.twin->holding();
    EXPECT_LE(p.twin->last_command().position[4] + p.twin->last_command().velocity[4] * 0.004, upper + 1e-12);
  }
  // (115 - 68.75) deg at 360 deg/s is 32 periods of 4 ms; then every jog is refused
  EXPECT_EQ(accepted, static_cast<int>((upper - StartPose()[4]) / (Irb140MaxJointSpeed()[4] * 0.004)));
  EXPECT_TRUE(p.twin->holding());
  EXPECT_EQ(p.twin->refused(Refusal::kOutOfRange), 200 - accepted);
  // and jogging back down is followed at once
  c.velocity[4] = -0.5;
  p.link->WriteCommand(c);
  ASSERT_TRUE(p.twin->ReceiveCommand(2.0));
  EXPECT_FALSE(p.twin->holding());
  EXPECT_EQ(p.twin->last_command().velocity[4], -0.5);
}

// `run` learns after the session whether the link failed during it, even when a
// new connection came back (the query the lead turns into run's exit code)
TEST(LabcommLink, TheBackendTellsThatTheLinkWasLostDuringTheSession) {
  Pair p = Connect(labcomm::Version::k2014, WireContract::kJoint, true);
  p.twin->SendState();
  ASSERT_TRUE(p.link->WaitState(2.0));
  EXPECT_FALSE(p.link->link_was_lost());
  EXPECT_EQ(p.link->links_lost(), 0);
  p.twin.reset();  // the robot side goes away
  for (int i = 0; i < 200 && p.link->state() != LinkState::kLost; ++i) p.link->WaitState(0.01);
  ASSERT_EQ(p.link->state(), LinkState::kLost);
  EXPECT_TRUE(p.link->link_was_lost());
  EXPECT_EQ(p.link->links_lost(), 1);
}

TEST(LabcommLink, WrongVersionIsOneClearErrorAndNothingMoves) {
  std::unique_ptr<SimBackend> sim = SimBackend::Load(kCell);
  sim->Reset(StartPose(), 0.0);
  LinkOptions lo;
  lo.version = labcomm::Version::k2014;
  lo.timeout_s = 0;
  LinkBackend link(LinkEndpoint{true, "127.0.0.1", 0}, lo);
  TwinOptions to;
  to.version = labcomm::Version::k2013;
  to.timeout_s = 0;
  to.endpoint = LinkEndpoint{false, "127.0.0.1", link.port()};
  ExtctrlTwin twin(*sim, to);
  for (int i = 0; i < 200 && link.state() != LinkState::kConnected; ++i) {
    twin.Poll();
    link.WaitConnected(0.01);
  }
  ASSERT_EQ(link.state(), LinkState::kConnected);
  JointCommand c;
  c.position = StartPose();
  c.velocity[0] = 0.5;
  for (int i = 0; i < 50 && twin.state() != LinkState::kLost; ++i) {
    link.WriteCommand(c);
    twin.ReceiveCommand(0.01);
  }
  EXPECT_EQ(twin.state(), LinkState::kLost);
  EXPECT_STREQ(twin.peer().reason(),
               "LabComm error: byte 0: wrong LabComm version: the peer speaks 2014, expected 2013");
  EXPECT_EQ(twin.commands(), 0);
  for (int i = 0; i < 50 && link.state() != LinkState::kLost; ++i) link.WaitState(0.01);
  EXPECT_FALSE(link.ReadState().valid);
}

TEST(LabcommLink, BackendSpecErrorsAreClear) {
  const LinkOptions lo;
  auto error_of = [&](const std::string& spec) {
    try {
      MakeLinkBackend(spec, lo);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("sim2"), "--backend: 'sim2' is not a link (labcomm, labcomm:listen:PORT or labcomm:connect:HOST:PORT)");
  EXPECT_EQ(error_of("labcomm:dial:1"), "--backend: 'dial:1' must be listen:PORT, listen:HOST:PORT or connect:HOST:PORT");
  EXPECT_EQ(error_of("labcomm:connect:9513"), "--backend: 'connect:9513' needs HOST:PORT after connect:");
  EXPECT_EQ(error_of("labcomm:listen:99999"), "--backend: port 99999 is out of range (1..65535)");
  EXPECT_EQ(error_of("labcomm:connect:127.0.0.1:x"), "--backend: 'x' is not a TCP port number");
  LinkOptions legacy;
  legacy.wire = WireContract::kLegacy;
  try {
    MakeLinkBackend("labcomm:listen:127.0.0.1:0", legacy);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "the legacy wire contract needs the controller's kinematics (TwistMap)");
  }
  EXPECT_THROW(ParseWireContract("both", "--wire"), InputError);
  EXPECT_EQ(ParseLabcommVersion("2014-pre", "--labcomm-version"), labcomm::Version::k2014Pre);
}

}  // namespace
}  // namespace handjog::backend
