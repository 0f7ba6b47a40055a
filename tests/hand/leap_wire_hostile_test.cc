// The live Leap client against hostile peers: a fake service on loopback (a thread
// with a listening socket) answers every connection with one fixed byte string,
// either in place of the WebSocket upgrade or right after a real one. For each byte
// string the client must report why it stopped, in words naming what went wrong, and
// whether the failure is the peer's bytes (bad input) or the environment. Bounded:
// every wait has a deadline.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "fake_leap_service.h"
#include "hand/leap_frame_parser.h"
#include "hand/leap_websocket_source.h"

namespace handjog::hand {
namespace {

using testing::Answer;
using testing::FakeService;
using testing::FreePort;
using testing::ServerFrame;
using Clock = std::chrono::steady_clock;

struct Outcome {
  LeapError error;
  bool reached = false;
  long connects = 0;
  std::vector<std::string> messages;  // what on_message was given
};

// Connects a client to 127.0.0.1:port, waits for its first attempt to end (at most
// 10 s) and reports what it says.
Outcome Attempt(std::uint16_t port) {
  LeapSourceOptions o;
  o.endpoint.host = "127.0.0.1";
  o.endpoint.port = port;
  o.backoff_initial_s = 5.0;  // one attempt in the window we look at
  o.connect_timeout_s = 2.0;
  o.idle_timeout_s = 2.0;
  std::mutex mutex;
  Outcome out;
  o.on_message = [&](std::string_view m) {
    const std::lock_guard<std::mutex> lock(mutex);
    out.messages.emplace_back(m);
  };
  LeapWebSocketSource source(o);
  const auto end = Clock::now() + std::chrono::seconds(10);
  while (source.attempts_ended() == 0 && Clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  out.error = source.last_error();
  out.reached = source.ever_reached();
  out.connects = source.stats().connects;
  const std::lock_guard<std::mutex> lock(mutex);
  return out;
}

std::string Peer(std::uint16_t port) { return "127.0.0.1:" + std::to_string(port); }

TEST(LeapWireHostile, NothingListening) {
  const std::uint16_t port = FreePort();
  const Outcome o = Attempt(port);
  EXPECT_EQ(o.error.text, "cannot connect to " + Peer(port) + ": connection refused");
  EXPECT_EQ(o.error.failure, LeapFailure::kUnreachable);
  EXPECT_FALSE(IsBadInput(o.error.failure));
  EXPECT_FALSE(o.reached);
}

TEST(LeapWireHostile, PlainHttp200) {
  FakeService s("HTTP/1.1 200 OK\r\nContent-Type: text/plain\r\nContent-Length: 6\r\n\r\nhello\n",
                Answer::kInsteadOfUpgrade);
  const Outcome o = Attempt(s.port());
  EXPECT_EQ(o.error.text, "the server at " + Peer(s.port()) +
                              " answered HTTP 200, not a WebSocket upgrade (101)");
  EXPECT_EQ(o.error.failure, LeapFailure::kHandshake);
  EXPECT_TRUE(IsBadInput(o.error.failure));
  EXPECT_TRUE(o.reached);
  EXPECT_EQ(o.connects, 0);
}

TEST(LeapWireHostile, NotHttp) {
  FakeService s("SSH-2.0-OpenSSH_9.2p1 Debian-2\r\n\r\n", Answer::kInsteadOfUpgrade);
  const Outcome o = Attempt(s.port());
  EXPECT_EQ(o.error.failure, LeapFailure::kHandshake);
  EXPECT_EQ(o.error.text.rfind("the server at " + Peer(s.port()) + " answered something that is not HTTP (", 0), 0u)
      << o.error.text;
  EXPECT_TRUE(o.reached);
}

TEST(LeapWireHostile, WrongAcceptKey) {
  // the accept key of RFC 6455's example request, not of the client's own key
  FakeService s("HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                "Sec-WebSocket-Accept: s3pPLMBiTxaQ9kYGzzhZRbK+xOo=\r\n\r\n",
                Answer::kInsteadOfUpgrade);
  const Outcome o = Attempt(s.port());
  EXPECT_EQ(o.error.text, "the server at " + Peer(s.port()) +
                              " answered the upgrade with a wrong Sec-WebSocket-Accept");
  EXPECT_EQ(o.error.failure, LeapFailure::kHandshake);
}

TEST(LeapWireHostile, MaskedServerFrame) {
  // a text frame "{}" with the mask bit set and mask 01 02 03 04
  std::string f = "\x81\x82\x01\x02\x03\x04";
  f += static_cast<char>('{' ^ 0x01);
  f += static_cast<char>('}' ^ 0x02);
  FakeService s(f, Answer::kAfterUpgrade);
  const Outcome o = Attempt(s.port());
  EXPECT_EQ(o.error.text, "the service at " + Peer(s.port()) +
                              " sent a masked frame (a server must not mask its frames, RFC 6455 5.1)");
  EXPECT_EQ(o.error.failure, LeapFailure::kProtocol);
  EXPECT_EQ(o.connects, 1);
  EXPECT_TRUE(o.messages.empty());
}

TEST(LeapWireHostile, ReservedBitsSet) {
  FakeService s(ServerFrame(0x80 | 0x40 | 0x01, "{}"), Answer::kAfterUpgrade);  // FIN, RSV1, text
  const Outcome o = Attempt(s.port());
  EXPECT_EQ(o.error.text, "the service at " + Peer(s.port()) +
                              " sent a frame with RSV bits set (no extension was agreed)");
  EXPECT_EQ(o.error.failure, LeapFailure::kProtocol);
  EXPECT_TRUE(o.messages.empty());
}

TEST(LeapWireHostile, ReservedOpcode) {
  FakeService s(ServerFrame(0x80 | 0x03, "{}"), Answer::kAfterUpgrade);  // opcode 3: reserved
  const Outcome o = Attempt(s.port());
  EXPECT_EQ(o.error.text, "the service at " + Peer(s.port()) + " sent a frame with a reserved opcode");
  EXPECT_EQ(o.error.failure, LeapFailure::kProtocol);
}

TEST(LeapWireHostile, OversizeLengthHeader) {
  // a text frame announcing 30 MiB (64-bit length); no payload follows
  std::string f = "\x81\x7f";
  const std::uint64_t n = 30ull << 20;
  for (int shift = 56; shift >= 0; shift -= 8) f += static_cast<char>((n >> shift) & 0xff);
  FakeService s(f, Answer::kAfterUpgrade);
  const Outcome o = Attempt(s.port());
  EXPECT_EQ(o.error.text, "the service at " + Peer(s.port()) + " sent a message longer than " +
                              std::to_string(kMaxLeapMessageBytes) + " bytes (Leap frames are a few kB)");
  EXPECT_EQ(o.error.failure, LeapFailure::kProtocol);
}

TEST(LeapWireHostile, BinaryFrameIsAProtocolErrorAndNeverAMessage) {
  // a binary frame whose bytes hold line breaks: recorded raw it became several lines
  const std::string payload = std::string("\x00\x01\n{\"id\":1}\n\xff", 12);
  FakeService s(ServerFrame(0x80 | 0x02, payload), Answer::kAfterUpgrade);
  const Outcome o = Attempt(s.port());
  EXPECT_EQ(o.error.text, "the service at " + Peer(s.port()) +
                              " sent a binary message of 12 bytes (the Leap JSON service sends "
                              "text messages only)");
  EXPECT_EQ(o.error.failure, LeapFailure::kProtocol);
  EXPECT_TRUE(o.messages.empty()) << o.messages.size() << " messages handed on";
}

TEST(LeapWireHostile, CloseFrame) {
  FakeService s(ServerFrame(0x80 | 0x08, std::string("\x03\xe9going away", 12)), Answer::kAfterUpgrade);
  const Outcome o = Attempt(s.port());
  EXPECT_EQ(o.error.text,
            "the service at " + Peer(s.port()) + " closed the connection (close code 1001: going away)");
  EXPECT_EQ(o.error.failure, LeapFailure::kClosed);
  EXPECT_FALSE(IsBadInput(o.error.failure));
}

TEST(LeapWireHostile, TruncatedFrame) {
  // a text frame announcing 256 bytes, 10 sent, then the TCP connection ends
  FakeService s(std::string("\x81\x7e\x01\x00", 4) + "{\"id\": 1, ", Answer::kAfterUpgradeThenCut);
  const Outcome o = Attempt(s.port());
  EXPECT_EQ(o.error.text,
            "the service at " + Peer(s.port()) + " ended the connection without a WebSocket close");
  EXPECT_EQ(o.error.failure, LeapFailure::kClosed);
  EXPECT_TRUE(o.messages.empty());
}

TEST(LeapWireHostile, TextFramesStillFlowAsMessages) {
  // the control case: the same service sending a proper text message hands it on
  FakeService s(ServerFrame(0x80 | 0x01, R"({"version": 6})"), Answer::kAfterUpgrade);
  const Outcome o = Attempt(s.port());
  ASSERT_EQ(o.messages.size(), 1u);
  EXPECT_EQ(o.messages[0], R"({"version": 6})");
  EXPECT_EQ(o.connects, 1);
}

}  // namespace
}  // namespace handjog::hand
