// The EGM robot side (EgmTwin) against a PC played by the test over loopback UDP:
// what it sends, how it follows, the hostile datagrams it refuses (each counted by
// reason, the twin's MuJoCo ground truth unmoved), and the stop and restart after
// EGM's communication timeout. Every run is lockstep on the twin's clock.

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "backend/egm/egm_twin.h"
#include "backend/labcomm/extctrl_twin.h"
#include "backend/labcomm/link_backend.h"
#include "backend/sim/sim_backend.h"
#include "common/files.h"
#include "core/errors.h"
#include "egm/egm.pb.h"
#include "egm/udp_socket.h"

namespace handjog::backend {
namespace {

const std::string kCell = handjog::testing::kRoot + "/models/lab_cell.xml";
constexpr double kPeriod = 0.004;
constexpr double kDeg = 180.0 / M_PI;

Vector6d StartPose() {
  Vector6d q;
  q << 0.1, 0.2, -0.1, 0.3, 1.2, -0.2;
  return q;
}

// The PC: a bound socket that reads EgmRobot and answers EgmSensor (or anything) to
// the robot's address.
struct Pc {
  egm::UdpSocket socket = egm::UdpSocket::Bind(egm::UdpAddress{"127.0.0.1", 0});
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(egm::kMaxDatagram);
  abb::egm::EgmRobot robot;

  // The next EgmRobot (false when none comes within a second or it does not parse).
  bool Receive() {
    std::size_t size = 0;
    egm::UdpEndpoint from{};
    if (!socket.WaitReadable(1.0)) return false;
    if (socket.Receive(buffer.data(), buffer.size(), &size, &from) != egm::ReceiveResult::kDatagram)
      return false;
    socket.SetPeer(from);
    return robot.ParseFromArray(buffer.data(), static_cast<int>(size));
  }
  // A reference (rad, rad/s) answering `seqno`.
  static abb::egm::EgmSensor Sensor(std::uint32_t seqno, const Vector6d& q, const Vector6d& qd) {
    abb::egm::EgmSensor s;
    s.mutable_header()->set_seqno(seqno);
    s.mutable_header()->set_tm(seqno * 4);
    s.mutable_header()->set_mtype(abb::egm::EgmHeader::MSGTYPE_CORRECTION);
    for (int i = 0; i < kNumJoints; ++i) {
      s.mutable_planned()->mutable_joints()->add_joints(q[i] * kDeg);
      s.mutable_speedref()->mutable_joints()->add_joints(qd[i] * kDeg);
    }
    return s;
  }
  void SendBytes(const std::string& bytes) {
    ASSERT_TRUE(socket.Send(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }
  void Send(const abb::egm::EgmSensor& s) { SendBytes(s.SerializeAsString()); }
  // Answers the EgmRobot just received with a reference.
  void Answer(const Vector6d& q, const Vector6d& qd) { Send(Sensor(robot.header().seqno(), q, qd)); }
};

struct Rig {
  std::unique_ptr<SimBackend> sim;
  Pc pc;
  std::unique_ptr<EgmTwin> twin;
  explicit Rig(EgmTwinOptions o = {}) {
    sim = SimBackend::Load(kCell);
    sim->Reset(StartPose(), 0.0);
    o.pc = egm::UdpAddress{"127.0.0.1", pc.socket.port()};
    twin = std::make_unique<EgmTwin>(*sim, o);
  }
  // One EGM cycle without a PC answer: send, (no reference), tick, physics.
  void Cycle() {
    twin->SendRobot();
    EXPECT_TRUE(pc.Receive());
    twin->Poll();
    twin->Tick();
    Steps();
  }
  // One EGM cycle with the PC answering the reference q (+ qd).
  void Cycle(const Vector6d& q, const Vector6d& qd) {
    twin->SendRobot();
    ASSERT_TRUE(pc.Receive());
    pc.Answer(q, qd);
    ASSERT_TRUE(twin->ReceiveSensor(1.0));
    twin->Tick();
    Steps();
  }
  void Steps() {
    for (int k = 0; k < 4; ++k) sim->Step();
  }
  Vector6d q() { return sim->ReadState().position; }
};

TEST(EgmTwin, SendsEgmRobotInDegreesWithItsStates) {
  Rig r;
  r.twin->SendRobot();
  ASSERT_TRUE(r.pc.Receive());
  const abb::egm::EgmRobot& m = r.pc.robot;
  EXPECT_EQ(m.header().seqno(), 1u);
  EXPECT_EQ(m.header().mtype(), abb::egm::EgmHeader::MSGTYPE_DATA);
  ASSERT_EQ(m.feedback().joints().joints_size(), kNumJoints);
  ASSERT_EQ(m.planned().joints().joints_size(), kNumJoints);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_NEAR(m.feedback().joints().joints(i), StartPose()[i] * kDeg, 1e-9) << i;
    EXPECT_NEAR(m.planned().joints().joints(i), StartPose()[i] * kDeg, 1e-9) << i;
  }
  EXPECT_EQ(m.motorstate().state(), abb::egm::EgmMotorState::MOTORS_ON);
  EXPECT_EQ(m.mcistate().state(), abb::egm::EgmMCIState::MCI_RUNNING);
  EXPECT_EQ(m.rapidexecstate().state(), abb::egm::EgmRapidCtrlExecState::RAPID_RUNNING);
  EXPECT_TRUE(m.mciconvergencemet());
  r.twin->SendRobot();
  ASSERT_TRUE(r.pc.Receive());
  EXPECT_EQ(r.pc.robot.header().seqno(), 2u) << "seqno counts up";
}

TEST(EgmTwin, FollowsTheReferenceThroughTheLowPass) {
  EgmTwinOptions o;
  o.lp_filter_hz = 20.0;
  Rig r(o);
  const double alpha = 1.0 - std::exp(-2.0 * M_PI * 20.0 * kPeriod);
  Vector6d target = StartPose();
  target[0] += 0.004;  // 1 rad/s for one cycle: inside every limit
  Vector6d speed = Vector6d::Zero();
  speed[0] = 0.5;
  r.Cycle(target, speed);
  EXPECT_EQ(r.twin->accepted(), 1);
  // one cycle of y += alpha (r - y), position and speed alike
  EXPECT_NEAR(r.twin->last_command().position[0], StartPose()[0] + alpha * 0.004, 1e-12);
  EXPECT_NEAR(r.twin->last_command().velocity[0], alpha * 0.5, 1e-12);
  EXPECT_NEAR(r.twin->last_command().position[1], StartPose()[1], 1e-12);
  // unfiltered (LpFilter 0) the drives get the reference itself
  EgmTwinOptions raw;
  raw.lp_filter_hz = 0.0;
  Rig u(raw);
  u.Cycle(target, speed);
  EXPECT_NEAR(u.twin->last_command().position[0], target[0], 1e-12);
  EXPECT_NEAR(u.twin->last_command().velocity[0], 0.5, 1e-12);
}

// The ground truth must not move: the twin at rest, fed one hostile datagram after
// another, stays where it stands (1e-6 rad: the drives' rest jitter is far below).
void ExpectUnmoved(Rig& r, const Vector6d& q0, const std::string& what) {
  for (int k = 0; k < 25; ++k) r.Cycle();
  const double drift = (r.q() - q0).cwiseAbs().maxCoeff();
  EXPECT_LT(drift, 1e-6) << what << ": the twin moved " << drift << " rad";
}

TEST(EgmTwin, HostileDatagramsAreRefusedByReasonAndNeverMoveTheTwin) {
  Rig r;
  // a valid reference first, so the sequence has somewhere to go backwards from
  r.Cycle(StartPose(), Vector6d::Zero());
  r.Cycle(StartPose(), Vector6d::Zero());
  ASSERT_EQ(r.twin->accepted(), 2);
  const std::uint32_t answered = r.pc.robot.header().seqno();
  const Vector6d q0 = r.q();

  // each hostile datagram answers the EgmRobot just received (`seq`), so only its
  // own flaw can be what refuses it
  struct Case {
    const char* what;
    EgmTwinRefusal reason;
    std::function<std::string(std::uint32_t seq)> bytes;
  };
  Vector6d far = StartPose();
  far[0] += 0.5;
  Vector6d nan = StartPose();
  nan[2] = NAN;
  const auto sensor = [](std::uint32_t seq, const Vector6d& q) {
    return Pc::Sensor(seq, q, Vector6d::Zero()).SerializeAsString();
  };
  const std::vector<Case> cases = {
      // cut inside the planned joints' last double: no protobuf message
      {"truncated protobuf", EgmTwinRefusal::kTruncated,
       [&](std::uint32_t seq) {
         const std::string whole = sensor(seq, far);
         return whole.substr(0, whole.size() - 13);
       }},
      // an EgmRobot sent to the robot: what the controller itself sends
      {"an EgmRobot", EgmTwinRefusal::kNotEgmSensor, [&](std::uint32_t) { return r.pc.robot.SerializeAsString(); }},
      {"a 64 KiB datagram", EgmTwinRefusal::kOversized, [](std::uint32_t) { return std::string(65507, '\x0a'); }},
      {"seqno backwards", EgmTwinRefusal::kSeqBackwards,
       [&](std::uint32_t) { return sensor(answered - 1, StartPose()); }},
      {"seqno of no EgmRobot", EgmTwinRefusal::kSeqUnknown,
       [&](std::uint32_t seq) { return sensor(seq + 100, StartPose()); }},
      {"NaN joints", EgmTwinRefusal::kNonFinite, [&](std::uint32_t seq) { return sensor(seq, nan); }},
      {"five joints", EgmTwinRefusal::kWrongCount,
       [&](std::uint32_t seq) {
         abb::egm::EgmSensor five = Pc::Sensor(seq, StartPose(), Vector6d::Zero());
         five.mutable_planned()->mutable_joints()->mutable_joints()->RemoveLast();
         return five.SerializeAsString();
       }},
      {"a 29 deg jump", EgmTwinRefusal::kTooFast, [&](std::uint32_t seq) { return sensor(seq, far); }},
  };
  for (const Case& c : cases) {
    const std::int64_t before = r.twin->refused(c.reason);
    const std::int64_t accepted = r.twin->accepted();
    r.twin->SendRobot();
    ASSERT_TRUE(r.pc.Receive());
    r.pc.SendBytes(c.bytes(r.pc.robot.header().seqno()));
    ASSERT_TRUE(r.twin->ReceiveSensor(1.0)) << c.what;
    EXPECT_EQ(r.twin->refused(c.reason), before + 1) << c.what << ": " << r.twin->last_refusal();
    EXPECT_EQ(r.twin->accepted(), accepted) << c.what;
    ExpectUnmoved(r, q0, c.what);
  }
  EXPECT_EQ(r.twin->refused(), static_cast<std::int64_t>(cases.size()));
  // and a sane reference is followed again
  Vector6d step = r.q();
  step[0] += 0.002;
  r.Cycle(step, Vector6d::Zero());
  EXPECT_EQ(r.twin->accepted(), 3);
  EXPECT_FALSE(r.twin->holding());
}

// The twin's socket is connected to the PC's address: a valid, plausible EgmSensor
// answering the twin's own seqno from any other address (another port, another host)
// never reaches it. The kernel drops it, so it is neither accepted nor counted, and
// the twin does not move; the PC's own answer is followed as before.
TEST(EgmTwin, AnEgmSensorFromAnyAddressButThePcsNeverReachesTheTwin) {
  Rig r;
  r.Cycle(StartPose(), Vector6d::Zero());
  const Vector6d q0 = r.q();
  egm::UdpSocket neighbour = egm::UdpSocket::Bind(egm::UdpAddress{"127.0.0.1", 0});
  egm::UdpSocket stranger = egm::UdpSocket::Bind(egm::UdpAddress{"127.0.0.2", 0});
  Vector6d lure = StartPose();
  lure[0] += 0.002;  // a step the twin would take from the PC
  r.twin->SendRobot();
  ASSERT_TRUE(r.pc.Receive());
  const std::string spoof = Pc::Sensor(r.pc.robot.header().seqno(), lure, Vector6d::Zero()).SerializeAsString();
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(spoof.data());
  for (egm::UdpSocket* s : {&neighbour, &stranger})
    ASSERT_TRUE(s->SendTo({"127.0.0.1", r.twin->port()}, bytes, spoof.size()));
  EXPECT_FALSE(r.twin->ReceiveSensor(0.1));
  EXPECT_EQ(r.twin->Poll(), 0);
  EXPECT_EQ(r.twin->accepted(), 1);
  EXPECT_EQ(r.twin->refused(), 0) << "dropped by the kernel, never seen";
  ExpectUnmoved(r, q0, "a stranger's EgmSensor");
  // the same reference from the PC is taken
  r.pc.Answer(lure, Vector6d::Zero());
  ASSERT_TRUE(r.twin->ReceiveSensor(1.0));
  EXPECT_EQ(r.twin->accepted(), 2);
}

TEST(EgmTwin, ReferencesOutsideTheRangesOrTheDeviationAreRefused) {
  Rig r;
  Vector6d out = StartPose();
  out[4] = 3.0;  // joint 5's range is about +-2.1 rad
  r.Cycle(out, Vector6d::Zero());
  EXPECT_EQ(r.twin->refused(EgmTwinRefusal::kOutOfRange), 1) << r.twin->last_refusal();
  EXPECT_TRUE(r.twin->holding());
  Vector6d fast = Vector6d::Zero();
  fast[0] = 100.0;
  r.Cycle(StartPose(), fast);
  EXPECT_EQ(r.twin->refused(EgmTwinRefusal::kTooFast), 1) << r.twin->last_refusal();
  // the step limit is loose enough for a slow approach to a far point: the
  // position deviation limit refuses it when it strays from the measured pose
  EgmTwinOptions o;
  o.speed_tolerance = 1000.0;
  o.max_position_deviation = 0.1;
  Rig d(o);
  Vector6d away = StartPose();
  away[1] += 0.2;
  d.Cycle(away, Vector6d::Zero());
  EXPECT_EQ(d.twin->refused(EgmTwinRefusal::kPositionDeviation), 1) << d.twin->last_refusal();
  EXPECT_EQ(std::string(d.twin->last_refusal()).find("joint 2's reference"), 0u) << d.twin->last_refusal();
}

TEST(EgmTwin, StopsAfterItsTimeoutAndRestartsOnlyOnAFreshHandshake) {
  EgmTwinOptions o;
  o.comm_timeout_s = 0.2;
  Rig r(o);
  r.Cycle(StartPose(), Vector6d::Zero());
  // silence: running until the timeout, then STOPPED in the EgmRobot
  int cycles = 0;
  while (r.twin->running() && cycles < 200) {
    r.Cycle();
    ++cycles;
  }
  ASSERT_FALSE(r.twin->running());
  EXPECT_EQ(r.twin->timeouts(), 1);
  // 0.2 s after the last reference (time is the twin's clock): 50 or 51 cycles
  EXPECT_NEAR(cycles * kPeriod, 0.2, kPeriod + 1e-9);
  r.twin->SendRobot();
  ASSERT_TRUE(r.pc.Receive());
  EXPECT_EQ(r.pc.robot.mcistate().state(), abb::egm::EgmMCIState::MCI_STOPPED);
  const std::uint32_t stopped_seq = r.pc.robot.header().seqno();
  // a late answer to a message from before the stop does not restart it
  r.pc.Send(Pc::Sensor(stopped_seq - 2, StartPose(), Vector6d::Zero()));
  ASSERT_TRUE(r.twin->ReceiveSensor(1.0));
  EXPECT_EQ(r.twin->refused(EgmTwinRefusal::kStopped), 1) << r.twin->last_refusal();
  EXPECT_FALSE(r.twin->running());
  // past the stop ramp, an answer to a STOPPED message restarts EGM
  for (int k = 0; k < 30; ++k) r.Cycle();
  r.Cycle(r.q(), Vector6d::Zero());
  EXPECT_TRUE(r.twin->running());
  EXPECT_EQ(r.twin->restarts(), 1);
  r.twin->SendRobot();
  ASSERT_TRUE(r.pc.Receive());
  EXPECT_EQ(r.pc.robot.mcistate().state(), abb::egm::EgmMCIState::MCI_RUNNING);
}

TEST(EgmTwin, BadOptionsAreOneClearError) {
  auto sim = SimBackend::Load(kCell);
  sim->Reset(StartPose(), 0.0);
  EgmTwinOptions o;
  o.comm_timeout_s = -1.0;
  try {
    EgmTwin twin(*sim, o);
    FAIL() << "a negative timeout was taken";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "egm-sim: the communication timeout must be 0 (never) or positive");
  }
  o = EgmTwinOptions{};
  o.lp_filter_hz = NAN;
  EXPECT_THROW(EgmTwin(*sim, o), InputError);
}

// The PC goes silent mid-motion. Joint 1 jogs at 0.3 rad/s for 0.5 s, then the
// controller stops answering. Over EGM the twin coasts on the last reference (its
// speedRef carried on) until EGM's communication timeout (1 s, EGM's default),
// then ramps to standstill; over LabComm the drives' watchdog (3 cycles, 12 ms)
// stops it. Both stops ramp the reference speed linearly to zero in 0.1 s (EGM:
// stop_ramp_s, LabComm: the drives' watchdog ramp), and the 10 Hz critically damped
// drives settle the rest with a time constant of 1 / (2 pi 10 Hz) = 16 ms, so
// standstill (|qd| < 1e-3 rad/s) comes within silence limit + 0.1 s ramp + 0.1 s
// (six time constants). Judged on the twin's MuJoCo ground truth, simulated time.
constexpr double kJog = 0.3;        // rad/s
constexpr double kStill = 1e-3;     // rad/s
constexpr double kRampS = 0.1;
constexpr double kSettleS = 0.1;

struct Coast {
  double moving_until_s = 0;        // last instant after the silence at >= 90 % of the jog speed
  double still_after_s = -1;        // first instant after which it stays below kStill
  double distance_rad = 0;          // joint 1's travel after the silence
};

// Follows joint 1 after the silence, one sample per cycle, for `span_s`.
template <typename CycleFn>
Coast Watch(SimBackend& sim, double span_s, CycleFn silent_cycle) {
  Coast c;
  const double q0 = sim.ReadState().position[0];
  const int cycles = static_cast<int>(std::lround(span_s / kPeriod));
  for (int k = 1; k <= cycles; ++k) {
    silent_cycle();
    const double t = k * kPeriod;
    const double qd = sim.ReadState().velocity[0];
    if (qd >= 0.9 * kJog) c.moving_until_s = t;
    if (std::abs(qd) >= kStill) c.still_after_s = -1;
    else if (c.still_after_s < 0) c.still_after_s = t;
  }
  c.distance_rad = sim.ReadState().position[0] - q0;
  return c;
}

TEST(EgmCoast, ThePcGoesSilentMidMotionTheTwinCoastsUntilEgmsTimeoutLabcommStopsOnItsWatchdog) {
  // EGM: the PC answers every EgmRobot with the jog, then stops answering
  EgmTwinOptions o;
  ASSERT_EQ(o.comm_timeout_s, 1.0) << "EGM's default \\CommTimeout";
  Rig r(o);
  Vector6d q = StartPose();
  Vector6d qd = Vector6d::Zero();
  qd[0] = kJog;
  for (int k = 0; k < 125; ++k) {
    q[0] += kJog * kPeriod;
    r.Cycle(q, qd);
  }
  ASSERT_NEAR(r.sim->ReadState().velocity[0], kJog, 0.01) << "it jogs at full speed when the PC goes silent";
  const Coast egm = Watch(*r.sim, 2.0, [&] { r.Cycle(); });
  EXPECT_EQ(r.twin->timeouts(), 1);
  EXPECT_FALSE(r.twin->running());
  // moving at full speed right up to the timeout, standstill within the bound after it
  EXPECT_GE(egm.moving_until_s, o.comm_timeout_s - kPeriod);
  EXPECT_LE(egm.moving_until_s, o.comm_timeout_s + kRampS);
  ASSERT_GT(egm.still_after_s, 0) << "never stopped";
  EXPECT_LE(egm.still_after_s, o.comm_timeout_s + kRampS + kSettleS);

  // LabComm: the same jog from the controller's LinkBackend, lockstep, then silence
  DriveConfig drive;
  ASSERT_NEAR(drive.watchdog_s, 3 * kPeriod, 1e-12);
  auto sim = SimBackend::Load(kCell, drive);
  sim->Reset(StartPose(), 0.0);
  LinkOptions lo;
  lo.timeout_s = 0.0;
  LinkBackend link(LinkEndpoint{true, "127.0.0.1", 0}, lo);
  TwinOptions to;
  to.endpoint = LinkEndpoint{false, "127.0.0.1", link.port()};
  to.timeout_s = 0.0;
  ExtctrlTwin twin(*sim, to);
  for (int i = 0; i < 500 && !(link.WaitConnected(0.004) && twin.state() == LinkState::kConnected); ++i)
    twin.Poll();
  ASSERT_EQ(twin.state(), LinkState::kConnected);
  JointCommand c;
  c.position = StartPose();
  c.velocity[0] = kJog;
  for (int k = 0; k < 125; ++k) {
    twin.SendState();
    ASSERT_TRUE(link.WaitState(5.0));
    c.position[0] += kJog * kPeriod;
    link.WriteCommand(c);
    ASSERT_TRUE(twin.ReceiveCommand(5.0));
    for (int s = 0; s < 4; ++s) sim->Step();
  }
  ASSERT_NEAR(sim->ReadState().velocity[0], kJog, 0.01);
  const Coast labcomm = Watch(*sim, 2.0, [&] {
    twin.SendState();
    twin.Poll();
    for (int s = 0; s < 4; ++s) sim->Step();
  });
  EXPECT_LE(labcomm.moving_until_s, drive.watchdog_s + kRampS);
  ASSERT_GT(labcomm.still_after_s, 0) << "never stopped";
  EXPECT_LE(labcomm.still_after_s, drive.watchdog_s + kRampS + kSettleS);

  std::printf("[ figures ] PC silent mid-jog (joint 1 at %.2f rad/s): EGM twin coasts %.3f s at full speed, "
              "standstill after %.3f s, %.1f deg travelled (CommTimeout %.1f s); LabComm %.3f s at full speed, "
              "standstill after %.3f s, %.1f deg (drive watchdog %.0f ms)\n",
              kJog, egm.moving_until_s, egm.still_after_s, egm.distance_rad * kDeg, o.comm_timeout_s,
              labcomm.moving_until_s, labcomm.still_after_s, labcomm.distance_rad * kDeg, drive.watchdog_s * 1e3);
}

}  // namespace
}  // namespace handjog::backend
