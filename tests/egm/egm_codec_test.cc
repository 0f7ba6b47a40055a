// The EGM codec both ends share: SI in, degrees on the wire, back to SI; the header
// each direction carries; every refusal reason, each from a datagram made to break
// exactly one rule.

#include "egm/egm_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace handjog::egm {
namespace {

std::vector<std::uint8_t> Bytes(const google::protobuf::MessageLite& m) {
  std::vector<std::uint8_t> b(m.ByteSizeLong());
  EXPECT_TRUE(m.SerializeToArray(b.data(), static_cast<int>(b.size())));
  return b;
}

// a controller's message at a known pose (deg on the wire)
abb::egm::EgmRobot RobotAt(const std::vector<double>& deg) {
  abb::egm::EgmRobot r;
  r.mutable_header()->set_seqno(7);
  r.mutable_header()->set_tm(1234);
  r.mutable_header()->set_mtype(abb::egm::EgmHeader::MSGTYPE_DATA);
  for (const double d : deg) r.mutable_feedback()->mutable_joints()->add_joints(d);
  r.mutable_motorstate()->set_state(abb::egm::EgmMotorState::MOTORS_ON);
  r.mutable_mcistate()->set_state(abb::egm::EgmMCIState::MCI_RUNNING);
  r.mutable_rapidexecstate()->set_state(abb::egm::EgmRapidCtrlExecState::RAPID_RUNNING);
  return r;
}

abb::egm::EgmSensor SensorAt(const std::vector<double>& deg) {
  abb::egm::EgmSensor s;
  s.mutable_header()->set_seqno(7);
  s.mutable_header()->set_mtype(abb::egm::EgmHeader::MSGTYPE_CORRECTION);
  for (const double d : deg) s.mutable_planned()->mutable_joints()->add_joints(d);
  return s;
}

EgmRefusal RobotRefusal(const std::vector<std::uint8_t>& b) {
  abb::egm::EgmRobot msg;
  EgmFeedback out;
  out.seqno = 99;
  EgmRefusal why = EgmRefusal::kCount;
  EXPECT_FALSE(ReadEgmRobot(b.data(), b.size(), &msg, &out, &why));
  EXPECT_EQ(out.seqno, 99u) << "a refused message leaves the output alone";
  return why;
}

EgmRefusal SensorRefusal(const std::vector<std::uint8_t>& b) {
  abb::egm::EgmSensor msg;
  EgmReference out;
  EgmRefusal why = EgmRefusal::kCount;
  EXPECT_FALSE(ReadEgmSensor(b.data(), b.size(), &msg, &out, &why));
  return why;
}

const std::vector<double> kPoseDeg = {10, -20, 30, -45, 90, 180};

TEST(EgmCodec, DegreesAndRadians) {
  EXPECT_DOUBLE_EQ(RadFromDeg(180.0), M_PI);
  EXPECT_DOUBLE_EQ(DegFromRad(M_PI), 180.0);
  EXPECT_EQ(RadFromDeg(0.0), 0.0);
  EXPECT_DOUBLE_EQ(RadFromDeg(90.0), M_PI / 2);
  EXPECT_DOUBLE_EQ(DegFromRad(RadFromDeg(-33.25)), -33.25);
}

TEST(EgmCodec, SequenceNumbersWrapAround) {
  EXPECT_TRUE(SeqAfter(1, 0));
  EXPECT_FALSE(SeqAfter(0, 0)) << "a repeat is not after";
  EXPECT_FALSE(SeqAfter(5, 6));
  EXPECT_TRUE(SeqAfter(0, 0xFFFFFFFFu)) << "0 follows the largest uint32";
  EXPECT_TRUE(SeqAfter(3, 0xFFFFFFF0u));
  EXPECT_TRUE(SeqAfter(0x7FFFFFFFu, 0));
  EXPECT_FALSE(SeqAfter(0x80000000u, 0)) << "half the circle ahead is behind";
}

TEST(EgmCodec, ReadsTheControllersMessageInSi) {
  abb::egm::EgmRobot r = RobotAt(kPoseDeg);
  for (int i = 0; i < 6; ++i) r.mutable_planned()->mutable_joints()->add_joints(1.0 + i);
  r.set_mciconvergencemet(true);
  r.set_utilizationrate(12.5);
  const std::vector<std::uint8_t> b = Bytes(r);
  abb::egm::EgmRobot msg;
  EgmFeedback f;
  EgmRefusal why{};
  ASSERT_TRUE(ReadEgmRobot(b.data(), b.size(), &msg, &f, &why)) << EgmRefusalName(why);
  EXPECT_EQ(f.seqno, 7u);
  EXPECT_EQ(f.tm_ms, 1234u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(f.position[i], kPoseDeg[i] * kRadPerDeg) << i;
    EXPECT_EQ(f.planned[i], (1.0 + i) * kRadPerDeg) << i;
  }
  EXPECT_TRUE(f.has_planned);
  EXPECT_EQ(f.motors, MotorState::kOn);
  EXPECT_EQ(f.mci, MciState::kRunning);
  EXPECT_EQ(f.rapid, RapidState::kRunning);
  EXPECT_TRUE(f.convergence_met);
  EXPECT_EQ(f.utilization_rate, 12.5);
}

TEST(EgmCodec, MissingStatesReadAsUndefined) {
  abb::egm::EgmRobot r = RobotAt(kPoseDeg);
  r.clear_motorstate();
  r.clear_mcistate();
  r.clear_rapidexecstate();
  const std::vector<std::uint8_t> b = Bytes(r);
  abb::egm::EgmRobot msg;
  EgmFeedback f;
  EgmRefusal why{};
  ASSERT_TRUE(ReadEgmRobot(b.data(), b.size(), &msg, &f, &why));
  EXPECT_EQ(f.motors, MotorState::kUndefined);
  EXPECT_EQ(f.mci, MciState::kUndefined);
  EXPECT_EQ(f.rapid, RapidState::kUndefined);
  EXPECT_FALSE(f.has_planned);
  EXPECT_STREQ(MotorStateName(f.motors), "undefined");
  EXPECT_STREQ(MciStateName(MciState::kStopped), "stopped");
  EXPECT_STREQ(RapidStateName(RapidState::kRunning), "running");
}

TEST(EgmCodec, TheSensorAnswerEchoesTheSeqnoInDegrees) {
  JointCommand c;
  c.position << 0.1, -0.2, 0.3, -0.4, 0.5, M_PI;
  c.velocity << 1.0, 0, 0, 0, 0, -0.5;
  abb::egm::EgmSensor s;
  FillEgmSensor(c, 4242, 77, &s);
  EXPECT_EQ(s.header().seqno(), 4242u);
  EXPECT_EQ(s.header().tm(), 77u);
  EXPECT_EQ(s.header().mtype(), abb::egm::EgmHeader::MSGTYPE_CORRECTION);
  ASSERT_EQ(s.planned().joints().joints_size(), 6);
  ASSERT_EQ(s.speedref().joints().joints_size(), 6);
  EXPECT_DOUBLE_EQ(s.planned().joints().joints(5), 180.0);
  EXPECT_EQ(s.planned().joints().joints(0), 0.1 * kDegPerRad);
  EXPECT_EQ(s.speedref().joints().joints(0), kDegPerRad);
  EXPECT_EQ(s.speedref().joints().joints(5), -0.5 * kDegPerRad);
  EXPECT_FALSE(s.planned().has_cartesian()) << "joint mode only";
  // filled again, the fields keep six values (no growth)
  FillEgmSensor(c, 4243, 78, &s);
  EXPECT_EQ(s.planned().joints().joints_size(), 6);

  // and the robot side reads it back to SI
  const std::vector<std::uint8_t> b = Bytes(s);
  abb::egm::EgmSensor msg;
  EgmReference r;
  EgmRefusal why{};
  ASSERT_TRUE(ReadEgmSensor(b.data(), b.size(), &msg, &r, &why)) << EgmRefusalName(why);
  EXPECT_EQ(r.seqno, 4243u);
  EXPECT_TRUE(r.has_velocity);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(r.position[i], c.position[i], 1e-15) << i;
    EXPECT_NEAR(r.velocity[i], c.velocity[i], 1e-15) << i;
  }
}

TEST(EgmCodec, TheRobotMessageRoundTrips) {
  EgmFeedback f;
  f.seqno = 0xFFFFFFFFu;
  f.tm_ms = 5;
  f.position << 0.5, -0.25, 1.0, 2.0, -1.5, 3.0;
  f.has_planned = true;
  f.planned = f.position * 0.5;
  f.motors = MotorState::kOff;
  f.mci = MciState::kStopped;
  f.rapid = RapidState::kStopped;
  f.utilization_rate = 40.0;
  abb::egm::EgmRobot m;
  FillEgmRobot(f, &m);
  EXPECT_EQ(m.header().mtype(), abb::egm::EgmHeader::MSGTYPE_DATA);
  EXPECT_EQ(m.feedback().joints().joints(0), 0.5 * kDegPerRad);
  std::vector<std::uint8_t> buf(kMaxEgmMessage);
  const std::size_t n = SerializeEgm(m, buf.data(), buf.size());
  ASSERT_GT(n, 0u);
  abb::egm::EgmRobot msg;
  EgmFeedback back;
  EgmRefusal why{};
  ASSERT_TRUE(ReadEgmRobot(buf.data(), n, &msg, &back, &why)) << EgmRefusalName(why);
  EXPECT_EQ(back.seqno, f.seqno);
  EXPECT_EQ(back.motors, MotorState::kOff);
  EXPECT_EQ(back.mci, MciState::kStopped);
  EXPECT_EQ(back.rapid, RapidState::kStopped);
  EXPECT_TRUE(back.has_planned);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(back.position[i], f.position[i], 1e-15);
    EXPECT_NEAR(back.planned[i], f.planned[i], 1e-15);
  }
  // without planned the next message carries none
  f.has_planned = false;
  FillEgmRobot(f, &m);
  EXPECT_FALSE(m.has_planned());
  // a buffer too small is written nothing
  EXPECT_EQ(SerializeEgm(m, buf.data(), 8), 0u);
}

TEST(EgmCodec, RefusesEachBrokenRobotMessageByReason) {
  // larger than any EgmRobot: refused unread
  EXPECT_EQ(RobotRefusal(std::vector<std::uint8_t>(kMaxEgmMessage + 1, 0)), EgmRefusal::kOversized);
  // cut short in the middle of a joint
  std::vector<std::uint8_t> cut = Bytes(RobotAt(kPoseDeg));
  cut.resize(cut.size() / 2);
  EXPECT_EQ(RobotRefusal(cut), EgmRefusal::kTruncated);
  // not protobuf at all
  EXPECT_EQ(RobotRefusal({0xFF, 0xFF, 0xFF, 0xFF, 0xFF}), EgmRefusal::kTruncated);
  // a required field missing (motorState without its state)
  abb::egm::EgmRobot partial = RobotAt(kPoseDeg);
  partial.mutable_motorstate()->clear_state();
  std::vector<std::uint8_t> pb(partial.ByteSizeLong());
  ASSERT_TRUE(partial.SerializePartialToArray(pb.data(), static_cast<int>(pb.size())));
  EXPECT_EQ(RobotRefusal(pb), EgmRefusal::kTruncated);
  // a sensor's message (it parses as an EgmRobot: its mtype gives it away)
  EXPECT_EQ(RobotRefusal(Bytes(SensorAt(kPoseDeg))), EgmRefusal::kNotEgmRobot);
  // no header at all; an empty datagram is an empty message
  abb::egm::EgmRobot headless = RobotAt(kPoseDeg);
  headless.clear_header();
  EXPECT_EQ(RobotRefusal(Bytes(headless)), EgmRefusal::kNotEgmRobot);
  EXPECT_EQ(RobotRefusal({}), EgmRefusal::kNotEgmRobot);
  // joints: five, seven, none
  EXPECT_EQ(RobotRefusal(Bytes(RobotAt({1, 2, 3, 4, 5}))), EgmRefusal::kWrongCount);
  EXPECT_EQ(RobotRefusal(Bytes(RobotAt({1, 2, 3, 4, 5, 6, 7}))), EgmRefusal::kWrongCount);
  abb::egm::EgmRobot blind = RobotAt(kPoseDeg);
  blind.clear_feedback();
  EXPECT_EQ(RobotRefusal(Bytes(blind)), EgmRefusal::kWrongCount);
  // NaN, infinity, absurd
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(RobotRefusal(Bytes(RobotAt({0, 0, nan, 0, 0, 0}))), EgmRefusal::kNonFinite);
  EXPECT_EQ(RobotRefusal(Bytes(RobotAt({0, 0, 0, 0, 0, -inf}))), EgmRefusal::kNonFinite);
  EXPECT_EQ(RobotRefusal(Bytes(RobotAt({1e6, 0, 0, 0, 0, nan}))), EgmRefusal::kNonFinite)
      << "NaN anywhere is named before a range";
  EXPECT_EQ(RobotRefusal(Bytes(RobotAt({0, 0, 0, 1e6, 0, 0}))), EgmRefusal::kOutOfRange);
}

TEST(EgmCodec, RefusesEachBrokenSensorMessageByReason) {
  EXPECT_EQ(SensorRefusal(std::vector<std::uint8_t>(kMaxEgmMessage + 1, 0)), EgmRefusal::kOversized);
  std::vector<std::uint8_t> cut = Bytes(SensorAt(kPoseDeg));
  cut.resize(cut.size() - 3);
  EXPECT_EQ(SensorRefusal(cut), EgmRefusal::kTruncated);
  EXPECT_EQ(SensorRefusal(Bytes(RobotAt(kPoseDeg))), EgmRefusal::kNotEgmSensor);
  EXPECT_EQ(SensorRefusal(Bytes(SensorAt({1, 2, 3}))), EgmRefusal::kWrongCount);
  abb::egm::EgmSensor no_planned = SensorAt(kPoseDeg);
  no_planned.clear_planned();
  EXPECT_EQ(SensorRefusal(Bytes(no_planned)), EgmRefusal::kWrongCount);
  abb::egm::EgmSensor short_speed = SensorAt(kPoseDeg);
  short_speed.mutable_speedref()->mutable_joints()->add_joints(1.0);
  EXPECT_EQ(SensorRefusal(Bytes(short_speed)), EgmRefusal::kWrongCount);
  EXPECT_EQ(SensorRefusal(Bytes(SensorAt({0, std::nan(""), 0, 0, 0, 0}))), EgmRefusal::kNonFinite);
  abb::egm::EgmSensor nan_speed = SensorAt(kPoseDeg);
  for (int i = 0; i < 6; ++i)
    nan_speed.mutable_speedref()->mutable_joints()->add_joints(i == 2 ? std::nan("") : 0.0);
  EXPECT_EQ(SensorRefusal(Bytes(nan_speed)), EgmRefusal::kNonFinite);
  EXPECT_EQ(SensorRefusal(Bytes(SensorAt({0, 0, 0, 0, 0, 1e9}))), EgmRefusal::kOutOfRange);
  // a reference without speedRef is a position reference
  const std::vector<std::uint8_t> b = Bytes(SensorAt(kPoseDeg));
  abb::egm::EgmSensor msg;
  EgmReference r;
  EgmRefusal why{};
  ASSERT_TRUE(ReadEgmSensor(b.data(), b.size(), &msg, &r, &why));
  EXPECT_FALSE(r.has_velocity);
  EXPECT_EQ(r.velocity, Vector6d::Zero());
}

TEST(EgmCodec, EveryRefusalHasAName) {
  const std::vector<std::string> names = {"truncated",    "not_egm_robot", "not_egm_sensor",
                                          "oversized",    "seq_backwards", "non_finite",
                                          "out_of_range", "wrong_count",   "joint_jump",
                                          "foreign_peer"};
  ASSERT_EQ(static_cast<int>(names.size()), kNumEgmRefusals);
  for (int r = 0; r < kNumEgmRefusals; ++r)
    EXPECT_EQ(EgmRefusalName(static_cast<EgmRefusal>(r)), names[r]);
}

}  // namespace
}  // namespace handjog::egm
