#include "egm/udp_socket.h"

#include <gtest/gtest.h>

#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/errors.h"
#include "egm/egm.pb.h"

namespace handjog::egm {
namespace {

TEST(UdpAddress, ParsesPortAndHostPort) {
  EXPECT_EQ(ParseUdpAddress("", "--backend").port, kDefaultEgmPort);
  const UdpAddress a = ParseUdpAddress("7000", "--backend");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 7000);
  const UdpAddress b = ParseUdpAddress("192.168.125.1:6511", "--backend");
  EXPECT_EQ(b.host, "192.168.125.1");
  EXPECT_EQ(b.port, 6511);
  EXPECT_EQ(ParseUdpAddress("localhost:1", "x").host, "localhost");
}

// every text in `bad` makes `parse(text, what)` throw an InputError that starts "what: "
void ExpectRefused(UdpAddress (*parse)(const std::string&, const std::string&),
                   std::initializer_list<const char*> bad, const std::string& what) {
  for (const char* text : bad) {
    try {
      parse(text, what);
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(what + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(UdpAddress, RefusesWhatIsNotAnAddressNamingIt) {
  ExpectRefused(ParseUdpAddress, {"70000", "port", ":6510", "1.2.3:6510", "host.example:6510", "6510x", "-1"},
                "--backend egm");
}

TEST(UdpAddress, ParsesAPeersHostWithOrWithoutItsPort) {
  const UdpAddress a = ParseUdpHost("192.168.125.1", "--egm-robot");
  EXPECT_EQ(a.host, "192.168.125.1");
  EXPECT_EQ(a.port, 0) << "no port: any";
  const UdpAddress b = ParseUdpHost("192.168.125.1:6511", "--egm-robot");
  EXPECT_EQ(b.port, 6511);
  ExpectRefused(ParseUdpHost, {"", "6510", "robot.lab", "1.2.3", ":6510", "1.2.3.4:x"}, "--egm-robot");
}

TEST(UdpEndpoint, ResolvesAndPrints) {
  const UdpEndpoint e = ResolveUdpEndpoint({"192.168.125.1", 6510}, "x");
  EXPECT_EQ(e.ip, 0xC0A87D01u);
  EXPECT_EQ(e.port, 6510);
  EXPECT_EQ(UdpEndpointText(e), "192.168.125.1:6510");
  EXPECT_EQ(ResolveUdpEndpoint({"localhost", 1}, "x").ip, 0x7F000001u);
  EXPECT_THROW(ResolveUdpEndpoint({"robot.lab", 1}, "x"), InputError);
}

// A bound socket reports each sender and answers only the peer it is given: a
// second sender speaking last does not redirect the answer.
TEST(UdpSocket, BoundSocketReportsTheSenderAndAnswersItsPeerOnly) {
  UdpSocket pc = UdpSocket::Bind({"127.0.0.1", 0});
  ASSERT_NE(pc.port(), 0);
  EXPECT_FALSE(pc.has_peer());
  std::uint8_t buf[64];
  std::size_t n = 0;
  EXPECT_EQ(pc.Receive(buf, sizeof buf, &n), ReceiveResult::kNone);
  EXPECT_FALSE(pc.Send(buf, 1)) << "nobody to answer yet";

  UdpSocket robot = UdpSocket::Connect({"127.0.0.1", pc.port()});
  UdpSocket other = UdpSocket::Connect({"127.0.0.1", pc.port()});
  const std::uint8_t hello[] = {1, 2, 3};
  ASSERT_TRUE(robot.Send(hello, sizeof hello));
  ASSERT_TRUE(pc.WaitReadable(1.0));
  UdpEndpoint from{};
  ASSERT_EQ(pc.Receive(buf, sizeof buf, &n, &from), ReceiveResult::kDatagram);
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(std::memcmp(buf, hello, 3), 0);
  EXPECT_EQ(from, (UdpEndpoint{0x7F000001u, robot.port()}));
  EXPECT_FALSE(pc.has_peer()) << "receiving chooses no peer";
  pc.SetPeer(from);
  EXPECT_EQ(pc.peer(), from);
  EXPECT_EQ(pc.peer_text(), "127.0.0.1:" + std::to_string(robot.port()));

  ASSERT_TRUE(other.Send(hello, 1));
  ASSERT_TRUE(pc.WaitReadable(1.0));
  ASSERT_EQ(pc.Receive(buf, sizeof buf, &n, &from), ReceiveResult::kDatagram);
  EXPECT_EQ(from.port, other.port());
  EXPECT_EQ(pc.peer().port, robot.port()) << "the peer stays";
  const std::uint8_t reply[] = {9};
  ASSERT_TRUE(pc.Send(reply, 1));
  ASSERT_TRUE(robot.WaitReadable(1.0));
  ASSERT_EQ(robot.Receive(buf, sizeof buf, &n), ReceiveResult::kDatagram);
  EXPECT_EQ(n, 1u);
  EXPECT_EQ(buf[0], 9);
  EXPECT_FALSE(other.WaitReadable(0.05));
}

// A connected socket hears only its remote: the kernel drops a stranger's datagram
// (what keeps egm-sim's references the PC's own).
TEST(UdpSocket, ConnectedSocketHearsOnlyItsRemote) {
  UdpSocket pc = UdpSocket::Bind({"127.0.0.1", 0});
  UdpSocket robot = UdpSocket::Connect({"127.0.0.1", pc.port()});
  UdpSocket stranger = UdpSocket::Bind({"127.0.0.1", 0});
  const std::uint8_t spoof[] = {7};
  ASSERT_TRUE(stranger.SendTo({"127.0.0.1", robot.port()}, spoof, 1));
  std::uint8_t buf[64];
  std::size_t n = 0;
  EXPECT_FALSE(robot.WaitReadable(0.05));
  EXPECT_EQ(robot.Receive(buf, sizeof buf, &n), ReceiveResult::kNone);
  // its remote is heard
  ASSERT_TRUE(robot.Send(spoof, 1));
  ASSERT_TRUE(pc.WaitReadable(1.0));
  UdpEndpoint from{};
  ASSERT_EQ(pc.Receive(buf, sizeof buf, &n, &from), ReceiveResult::kDatagram);
  pc.SetPeer(from);
  ASSERT_TRUE(pc.Send(spoof, 1));
  ASSERT_TRUE(robot.WaitReadable(1.0));
  UdpEndpoint back{};
  ASSERT_EQ(robot.Receive(buf, sizeof buf, &n, &back), ReceiveResult::kDatagram);
  EXPECT_EQ(back.port, pc.port());
}

TEST(UdpSocket, OversizedDatagramIsReportedNotCut) {
  UdpSocket pc = UdpSocket::Bind({"127.0.0.1", 0});
  UdpSocket robot = UdpSocket::Connect({"127.0.0.1", pc.port()});
  const std::vector<std::uint8_t> big(60000, 0x55);
  ASSERT_TRUE(robot.Send(big.data(), big.size()));
  ASSERT_TRUE(pc.WaitReadable(1.0));
  std::uint8_t buf[512];
  std::size_t n = 99;
  EXPECT_EQ(pc.Receive(buf, sizeof buf, &n), ReceiveResult::kTruncated);
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(pc.Receive(buf, sizeof buf, &n), ReceiveResult::kNone) << "dropped whole";
}

TEST(UdpSocket, BindingATakenPortIsAnEnvironmentError) {
  UdpSocket a = UdpSocket::Bind({"127.0.0.1", 0});
  EXPECT_THROW(UdpSocket::Bind({"127.0.0.1", a.port()}), EnvironmentError);
}

// The field numbers are the interface: these bytes are what a controller sends
// for a header {seqno 7, tm 1000, mtype DATA} and feedBack.joints {10, -20}.
TEST(EgmProto, FieldNumbersAreTheControllersOnTheWire) {
  abb::egm::EgmRobot robot;
  robot.mutable_header()->set_seqno(7);
  robot.mutable_header()->set_tm(1000);
  robot.mutable_header()->set_mtype(abb::egm::EgmHeader::MSGTYPE_DATA);
  robot.mutable_feedback()->mutable_joints()->add_joints(10.0);
  robot.mutable_feedback()->mutable_joints()->add_joints(-20.0);
  const std::string wire = robot.SerializeAsString();
  // header = field 1, length-delimited: 0x0a len; seqno 1 varint 7; tm 2 varint 1000
  // (0xe8 0x07); mtype 3 varint 2. feedBack = field 2 (0x12), joints = field 1 (0x0a),
  // EgmJoints.joints = field 1, double (0x09) twice, unpacked as proto2 writes it
  const std::uint8_t header[] = {0x0a, 0x07, 0x08, 0x07, 0x10, 0xe8, 0x07, 0x18, 0x02};
  ASSERT_GE(wire.size(), sizeof header);
  EXPECT_EQ(std::memcmp(wire.data(), header, sizeof header), 0);
  const std::uint8_t feedback_start[] = {0x12, 0x14, 0x0a, 0x12, 0x09};
  EXPECT_EQ(std::memcmp(wire.data() + sizeof header, feedback_start, sizeof feedback_start), 0);
  EXPECT_EQ(wire.size(), sizeof header + 2 + 2 + 2 * 9);

  abb::egm::EgmSensor sensor;
  sensor.mutable_header()->set_seqno(7);
  sensor.mutable_planned()->mutable_joints()->add_joints(1.0);
  sensor.mutable_speedref()->mutable_joints()->add_joints(2.0);
  const std::string s = sensor.SerializeAsString();
  // planned = field 2 (0x12), speedRef = field 3 (0x1a)
  EXPECT_NE(s.find('\x12'), std::string::npos);
  abb::egm::EgmSensor back;
  ASSERT_TRUE(back.ParseFromString(s));
  EXPECT_EQ(back.planned().joints().joints(0), 1.0);
  EXPECT_EQ(back.speedref().joints().joints(0), 2.0);
  EXPECT_EQ(static_cast<std::uint8_t>(s[s.size() - 13]), 0x1a);
}

}  // namespace
}  // namespace handjog::egm
