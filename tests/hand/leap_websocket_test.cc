// The virtual Leap service and the live client over loopback (127.0.0.1, a port the
// OS chooses): what the client receives is what `trace expand` writes, and the
// client survives the service going away and coming back. Bounded: every wait has a
// deadline; no timing is asserted (the latencies are printed).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/files.h"
#include "hand/leap_frame_parser.h"
#include "hand/leap_json.h"
#include "hand/leap_service.h"
#include "hand/leap_websocket_source.h"
#include "hand/trace.h"

namespace handjog::hand {
namespace {

using Clock = std::chrono::steady_clock;
const std::string kTraces = handjog::testing::kRoot + "/traces/";

// a service running on its own thread until destroyed
class RunningService {
 public:
  RunningService(const std::string& file, std::uint16_t port, bool loop) {
    LeapServiceOptions o;
    o.port = port;
    o.loop = loop;
    service_ = std::make_unique<LeapService>(LoadServedMessages(file), o);
    thread_ = std::thread([this] { service_->Run(); });
  }
  ~RunningService() {
    service_->Stop();
    thread_.join();
  }
  std::uint16_t port() const { return service_->port(); }

 private:
  std::unique_ptr<LeapService> service_;
  std::thread thread_;
};

// waits up to `limit` for pred(); returns whether it became true
template <typename Pred>
bool WaitFor(Pred pred, std::chrono::milliseconds limit) {
  const auto end = Clock::now() + limit;
  while (Clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return pred();
}

TEST(LeapWebSocketTest, ParsesEndpoints) {
  LeapEndpoint e = ParseLeapEndpoint("ws://127.0.0.1:7000/v6.json");
  EXPECT_EQ(e.host, "127.0.0.1");
  EXPECT_EQ(e.port, 7000);
  EXPECT_EQ(e.path, "/v6.json");
  e = ParseLeapEndpoint("localhost");
  EXPECT_EQ(e.host, "localhost");
  EXPECT_EQ(e.port, 6437);
  EXPECT_EQ(e.path, "/v6.json");
  try {
    ParseLeapEndpoint("ws://127.0.0.1:99999/v6.json");
    ADD_FAILURE() << "no error";
  } catch (const std::exception& ex) {
    EXPECT_STREQ(ex.what(),
                 "bad Leap address 'ws://127.0.0.1:99999/v6.json': the port must be 1..65535 "
                 "(expected ws://HOST:PORT/v6.json or HOST[:PORT])");
  }
  EXPECT_THROW(ParseLeapEndpoint("wss://127.0.0.1/v6.json"), std::exception);
  EXPECT_THROW(ParseLeapEndpoint(":6437"), std::exception);
}

TEST(LeapWebSocketTest, ClientReceivesExactlyTheExpandedTrace) {
  // what `trace expand` writes, by frame id
  const Trace trace = LoadTraceFile(kTraces + "every_primitive.yaml");
  std::ostringstream jsonl;
  WriteTraceJsonl(trace, jsonl);

  RunningService service(kTraces + "every_primitive.yaml", 0, false);
  std::mutex mutex;
  std::vector<std::string> messages;
  LeapSourceOptions o;
  o.endpoint.port = service.port();
  o.on_message = [&](std::string_view m) {
    std::lock_guard<std::mutex> lock(mutex);
    messages.emplace_back(m);
  };
  {
    LeapWebSocketSource source(o);
    ASSERT_TRUE(WaitFor([&] { return source.stats().frames > 0; }, std::chrono::seconds(5)));
    std::this_thread::sleep_for(std::chrono::seconds(2));
    const LeapSourceStats s = source.stats();
    EXPECT_EQ(s.version, 6);
    EXPECT_EQ(s.connects, 1);
    HandFrame polled;
    EXPECT_TRUE(source.Poll(0, &polled));
  }

  // the version message first, then frames 1, 2, 3 ... equal to the expansion
  ASSERT_GE(messages.size(), 2u);
  LeapFrameParser parser;
  LeapFrame got;
  EXPECT_EQ(parser.Parse(messages[0], &got).kind, LeapMessageKind::kVersion);
  std::size_t frames = 0;
  for (std::size_t i = 1; i < messages.size(); ++i) {
    const LeapParseResult r = parser.Parse(messages[i], &got);
    ASSERT_EQ(r.kind, LeapMessageKind::kFrame) << r.detail;
    ++frames;
    ASSERT_EQ(got.frame.id, static_cast<std::int64_t>(frames));
    const HandFrame& want = trace.frames[frames - 1];
    EXPECT_EQ(got.frame.timestamp, want.timestamp);
    for (int s = 0; s < 2; ++s) {
      ASSERT_EQ(got.frame.hands[s].present, want.hands[s].present);
      if (!want.hands[s].present) continue;
      EXPECT_LT((got.frame.hands[s].palm_position - want.hands[s].palm_position).norm() * 1e3,
                1e-6);
      for (int f = 0; f < kFingersPerHand; ++f)
        EXPECT_LT((got.frame.hands[s].fingers[f].tip_position -
                   want.hands[s].fingers[f].tip_position)
                          .norm() * 1e3,
                  1e-6);
    }
  }
  std::printf("received %zu frames in 2 s (every_primitive.yaml at 200 Hz)\n", frames);
  EXPECT_GT(frames, 0u);
}

TEST(LeapWebSocketTest, StaleWhenTheServiceDiesAndFlowsAgainAfterARestart) {
  LeapSourceOptions o;
  auto service = std::make_unique<RunningService>(kTraces + "clap_only.yaml", 0, true);
  const std::uint16_t port = service->port();
  o.endpoint.port = port;
  LeapWebSocketSource source(o);
  ASSERT_TRUE(WaitFor([&] { return source.stats().frames > 10; }, std::chrono::seconds(5)));
  EXPECT_FALSE(source.stale());
  HandFrame before;
  ASSERT_TRUE(WaitFor([&] { return source.Poll(0, &before); }, std::chrono::seconds(1)));

  // the service goes away mid-stream
  service.reset();
  const auto killed = Clock::now();
  ASSERT_TRUE(WaitFor([&] { return source.stale(); }, std::chrono::seconds(2)));
  const TimeNs last = source.last_frame_at();
  // stale is exactly "no frame for more than 100 ms"
  EXPECT_FALSE(source.StaleAt(last + 100'000'000));
  EXPECT_TRUE(source.StaleAt(last + 100'000'001));
  std::printf("stale %.1f ms after the service stopped\n",
              std::chrono::duration<double, std::milli>(Clock::now() - killed).count());
  ASSERT_TRUE(WaitFor([&] { return !source.stats().connected; }, std::chrono::seconds(2)));

  // back on the same port: the client reconnects by itself and frames flow again
  const long frames_before = source.stats().frames;
  service = std::make_unique<RunningService>(kTraces + "clap_only.yaml", port, true);
  const auto restarted = Clock::now();
  ASSERT_TRUE(WaitFor([&] { return source.stats().frames > frames_before + 10; },
                      std::chrono::seconds(5)));
  std::printf("frames again %.1f ms after the restart\n",
              std::chrono::duration<double, std::milli>(Clock::now() - restarted).count());
  EXPECT_EQ(source.stats().connects, 2);
  EXPECT_FALSE(source.stale());
  // the new session's ids start over, yet the stack sees increasing timestamps
  HandFrame after;
  ASSERT_TRUE(WaitFor([&] { return source.Poll(0, &after); }, std::chrono::seconds(1)));
  EXPECT_GT(after.timestamp, before.timestamp);
  EXPECT_EQ(source.stats().drops[static_cast<int>(LeapDrop::kRepeated)], 0);
  EXPECT_EQ(source.stats().drops[static_cast<int>(LeapDrop::kOutOfOrder)], 0);
}

TEST(LeapWebSocketTest, ServesManyClientsAndRefusesOtherPaths) {
  RunningService service(kTraces + "clap_only.yaml", 0, true);
  LeapSourceOptions o;
  o.endpoint.port = service.port();
  LeapWebSocketSource a(o), b(o), c(o);
  LeapSourceOptions wrong = o;
  wrong.endpoint.path = "/v7.json";
  LeapWebSocketSource d(wrong);
  ASSERT_TRUE(WaitFor(
      [&] { return a.stats().frames > 20 && b.stats().frames > 20 && c.stats().frames > 20; },
      std::chrono::seconds(5)));
  EXPECT_EQ(d.stats().connects, 0);
  EXPECT_EQ(d.stats().frames, 0);
}

}  // namespace
}  // namespace handjog::hand
