// The Leap wire end to end with the real binary: `handjog leap-serve` as a child
// process on a port the OS chooses, `handjog trace record` (another child) or the
// live client (LeapWebSocketSource) in this process. What is recorded equals what
// `handjog trace expand` writes; the client reports stale exactly 100 ms after the
// last frame when the service is SIGKILLed, reconnects with backoff when it comes
// back on the same port; bad lines on the wire are dropped and counted by reason.
// Every child is killed and reaped even when a check fails (ChildProcess).
// Measured figures are printed as "[ figures ] ...".

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/files.h"
#include "../hand/fake_leap_service.h"
#include "hand/leap_frame_parser.h"
#include "hand/leap_recording.h"
#include "hand/leap_websocket_source.h"

namespace handjog {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using testing::ChildProcess;

using testing::kRoot;
using testing::TempDir;
const std::string kBinary = HANDJOG_BINARY;
// process startup (loading the trace, binding) on a loaded machine: generous, and
// never part of a measured latency
constexpr auto kStartup = std::chrono::seconds(20);

// The port leap-serve listens on, read from its "... on ws://127.0.0.1:PORT/v6.json"
// line; 0 when the line did not come.
int ServedPort(ChildProcess& serve) {
  const std::string line = serve.WaitForLine("ws://127.0.0.1:", Clock::now() + kStartup);
  const std::size_t at = line.find("ws://127.0.0.1:");
  if (at == std::string::npos) return 0;
  return std::atoi(line.c_str() + at + 15);
}

// Every frame of a JSON Lines file by id, as the Leap parser reads it, with the
// count of each other kind of line.
struct FileFrames {
  std::map<std::int64_t, HandFrame> by_id;
  std::vector<std::int64_t> ids;   // in file order
  long version_lines = 0;
  long dropped = 0;
};

FileFrames ReadFrames(const fs::path& path) {
  FileFrames f;
  std::ifstream in(path);
  std::string line;
  hand::LeapFrameParser parser;
  hand::LeapFrame frame;
  while (std::getline(in, line)) {
    const hand::LeapParseResult r = parser.Parse(line, &frame);
    if (r.kind == hand::LeapMessageKind::kVersion) ++f.version_lines;
    if (r.kind == hand::LeapMessageKind::kDropped) ++f.dropped;
    if (r.kind != hand::LeapMessageKind::kFrame) continue;
    f.by_id[frame.frame.id] = frame.frame;
    f.ids.push_back(frame.frame.id);
  }
  return f;
}

// The largest palm or fingertip position difference (mm) between two frames, or
// +inf when they differ in which hands they hold.
double MaxPositionDiffMm(const HandFrame& a, const HandFrame& b) {
  double worst = 0.0;
  for (int s = 0; s < 2; ++s) {
    const Hand& ha = a.hands[s];
    const Hand& hb = b.hands[s];
    if (ha.present != hb.present || ha.id != hb.id) return INFINITY;
    if (!ha.present) continue;
    worst = std::max(worst, (ha.palm_position - hb.palm_position).norm() * 1e3);
    for (int k = 0; k < kFingersPerHand; ++k)
      worst = std::max(worst, (ha.fingers[k].tip_position - hb.fingers[k].tip_position).norm() * 1e3);
  }
  return worst;
}

TEST(LeapWire, RecordingFromLeapServeEqualsTraceExpand) {
  const fs::path d = TempDir("equal");
  const std::string trace = kRoot + "/traces/every_primitive.yaml";  // 6 s, 200 Hz, noise
  ChildProcess expand(kBinary, {"trace", "expand", trace, "-o", (d / "expanded.jsonl").string()});
  expand.Wait(Clock::now() + kStartup);
  ASSERT_EQ(expand.exit_code(), 0) << expand.output();

  ChildProcess serve(kBinary, {"leap-serve", trace, "--port", "0"});
  const int port = ServedPort(serve);
  ASSERT_GT(port, 0) << serve.output();
  const std::string url = "ws://127.0.0.1:" + std::to_string(port) + "/v6.json";
  ChildProcess record(kBinary, {"trace", "record", "--leap", url, "-o",
                                (d / "recorded.jsonl").string(), "--duration", "2"});
  record.Wait(Clock::now() + kStartup + std::chrono::seconds(2));
  ASSERT_EQ(record.exit_code(), 0) << record.output();
  EXPECT_NE(record.output().find("0 the parser drops"), std::string::npos) << record.output();

  const FileFrames want = ReadFrames(d / "expanded.jsonl");
  const FileFrames got = ReadFrames(d / "recorded.jsonl");
  ASSERT_EQ(want.ids.size(), 1201u);   // 6 s at 200 Hz, both ends
  // the version message first, then 2 s of frames from the trace's first, none lost
  EXPECT_EQ(got.version_lines, 1);
  EXPECT_EQ(got.dropped, 0);
  const std::size_t n = got.ids.size();
  // "about 400": 2 s at 200 Hz, within 5 %. The service's clock starts at the
  // connection and the recorder's at the first frame it handles, so a recorder
  // still starting up (page faults of a fresh process) when the first frames
  // arrive catches up on them and records a few more: the margin is for that
  EXPECT_GE(n, 380u);
  EXPECT_LE(n, 420u);
  // aligned by frame id (the service's clock starts with its first client, so the
  // recording starts at id 1); timestamps must then agree exactly
  double worst_mm = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(got.ids[i], static_cast<std::int64_t>(i + 1)) << "a frame was lost or reordered";
    const auto w = want.by_id.find(got.ids[i]);
    ASSERT_NE(w, want.by_id.end());
    const HandFrame& g = got.by_id.at(got.ids[i]);
    EXPECT_EQ(g.timestamp, w->second.timestamp) << "frame " << got.ids[i];
    const double diff = MaxPositionDiffMm(g, w->second);
    EXPECT_LE(diff, 1e-6) << "frame " << got.ids[i];
    worst_mm = std::max(worst_mm, diff);
    for (int s = 0; s < 2; ++s) {
      if (!g.hands[s].present) continue;
      EXPECT_EQ(g.hands[s].grab_strength, w->second.hands[s].grab_strength);
      for (int k = 0; k < kFingersPerHand; ++k)
        EXPECT_EQ(g.hands[s].fingers[k].extended, w->second.hands[s].fingers[k].extended);
    }
  }
  // and the recorded lines are the service's text: byte for byte the expansion's
  std::ifstream ein(d / "expanded.jsonl"), rin(d / "recorded.jsonl");
  std::string eline, rline;
  std::getline(rin, rline);   // the version message
  long identical = 0;
  while (std::getline(rin, rline) && std::getline(ein, eline)) identical += rline == eline;
  EXPECT_EQ(identical, static_cast<long>(n));
  std::printf("[ figures ] recorded %zu frames in 2 s (ids 1..%zu, aligned by id), max palm/tip "
              "difference %.3g mm, %ld of %zu lines byte-identical to trace expand\n",
              n, n, worst_mm, identical, n);
  serve.Kill(SIGKILL);
  fs::remove_all(d);
}

// The earliest time (ns since origin) at which `source` had been connected and
// received more than `frames` frames, polling until `deadline`; -1 if never.
TimeNs WaitForFrames(const hand::LeapWebSocketSource& source, long frames,
                     Clock::time_point origin, Clock::time_point deadline) {
  while (Clock::now() < deadline) {
    if (source.stats().frames > frames)
      return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - origin).count();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return -1;
}

TimeNs NsSince(Clock::time_point origin) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - origin).count();
}

// source.stale(), bracketed by our clock (ns since `origin`, *at: when it was asked)
// and checked against its promise: fresh only while at most stale_after_ns have
// passed since the last frame, stale only once more have. No timing is assumed.
bool CheckedStale(const hand::LeapWebSocketSource& source, Clock::time_point origin, TimeNs* at) {
  const TimeNs limit = source.options().stale_after_ns;
  const TimeNs last_before = source.last_frame_at();
  const TimeNs t0 = NsSince(origin);
  const bool stale = source.stale();
  const TimeNs t1 = NsSince(origin);
  const TimeNs last_after = source.last_frame_at();
  if (stale)
    EXPECT_TRUE(last_before < 0 || t1 - last_before > limit)
        << "stale " << (t1 - last_before) * 1e-6 << " ms after a frame";
  else
    EXPECT_LE(t0 - last_after, limit) << "fresh " << (t0 - last_after) * 1e-6 << " ms after a frame";
  *at = stale ? t1 : t0;
  return stale;
}

// How many connection attempts the backoff allows within `outage_s` after a session
// that delivered frames: waits of initial, initial, 2 initial, 4 initial ... capped.
long MaxAttempts(const hand::LeapSourceOptions& o, double outage_s) {
  long attempts = 0;
  double t = o.backoff_initial_s;   // the first retry after a good session
  double backoff = o.backoff_initial_s;
  while (t <= outage_s) {
    ++attempts;
    t += backoff;
    backoff = std::min(backoff * 2.0, o.backoff_max_s);
  }
  return attempts;
}

TEST(LeapWire, SigkilledServiceIsStaleAfter100MsAndTheClientReconnects) {
  ChildProcess first(kBinary, {"leap-serve", kRoot + "/traces/clap_only.yaml", "--port", "0",
                               "--loop"});
  const int port = ServedPort(first);
  ASSERT_GT(port, 0) << first.output();

  hand::LeapSourceOptions o;
  o.endpoint.port = static_cast<std::uint16_t>(port);
  o.origin = Clock::now();
  hand::LeapWebSocketSource source(o);
  ASSERT_GE(WaitForFrames(source, 50, o.origin, Clock::now() + kStartup), 0);
  TimeNs asked = 0;
  CheckedStale(source, o.origin, &asked);
  HandFrame before;
  ASSERT_TRUE(source.Poll(0, &before));

  // SIGKILL mid-stream: no orderly close from the service
  const TimeNs killed = NsSince(o.origin);
  first.Kill(SIGKILL);
  // poll stale() bracketed by our clock: while it says fresh, at most 100 ms can
  // have passed since the last frame; once it says stale, more than 100 ms have
  // (and note when the client sees the connection end)
  TimeNs stale_seen = -1, last_fresh_poll = -1, disconnected = -1;
  long polls = 0;
  const Clock::time_point give_up = Clock::now() + std::chrono::seconds(5);
  while (Clock::now() < give_up && (stale_seen < 0 || disconnected < 0)) {
    if (disconnected < 0 && !source.stats().connected) disconnected = NsSince(o.origin);
    if (stale_seen < 0) {
      ++polls;
      if (CheckedStale(source, o.origin, &asked)) stale_seen = asked;
      else last_fresh_poll = asked;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ASSERT_FALSE(HasFailure());
  ASSERT_GE(stale_seen, 0) << "never stale";
  const TimeNs last_frame = source.last_frame_at();
  EXPECT_TRUE(source.StaleAt(last_frame + o.stale_after_ns + 1));
  EXPECT_FALSE(source.StaleAt(last_frame + o.stale_after_ns));
  // the client saw the close (and retries from then on)
  ASSERT_GE(disconnected, 0) << "the client never noticed the service died";

  // an outage of about half a second, then the service again on the same port
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const long frames_before = source.stats().frames;
  const TimeNs restart = NsSince(o.origin);
  ChildProcess second(kBinary, {"leap-serve", kRoot + "/traces/clap_only.yaml", "--port",
                                std::to_string(port), "--loop"});
  ASSERT_EQ(ServedPort(second), port) << second.output();
  const TimeNs listening = NsSince(o.origin);
  const long failed_during_outage = source.stats().failed_attempts;
  const TimeNs flowing = WaitForFrames(source, frames_before, o.origin, Clock::now() + kStartup);
  ASSERT_GE(flowing, 0) << "frames never flowed again";
  ASSERT_GE(WaitForFrames(source, frames_before + 50, o.origin, Clock::now() + kStartup), 0);
  const hand::LeapSourceStats s = source.stats();
  EXPECT_EQ(s.connects, 2);
  EXPECT_TRUE(s.connected);
  bool fresh_again = false;
  for (const auto end = Clock::now() + std::chrono::seconds(5); !fresh_again && Clock::now() < end;)
    fresh_again = !CheckedStale(source, o.origin, &asked);
  EXPECT_TRUE(fresh_again);
  // backoff: no more attempts than the doubling schedule allows in the outage
  const double outage_s = static_cast<double>(listening - disconnected) * 1e-9;
  EXPECT_LE(failed_during_outage, MaxAttempts(o, outage_s) + 1) << "outage " << outage_s << " s";
  // the new session's ids start over; the stack still sees increasing timestamps
  HandFrame after;
  ASSERT_TRUE(source.Poll(0, &after));
  EXPECT_GT(after.timestamp, before.timestamp);
  EXPECT_EQ(s.drops[static_cast<int>(hand::LeapDrop::kRepeated)], 0);
  EXPECT_EQ(s.drops[static_cast<int>(hand::LeapDrop::kOutOfOrder)], 0);

  std::printf("[ figures ] SIGKILL at %.1f ms; last frame %.1f ms before the kill; stale reported "
              "%.2f ms after the last frame (%.2f ms after the kill; last fresh poll at %.2f ms; "
              "%ld polls); disconnect seen %.1f ms after the kill\n",
              killed * 1e-6, (killed - last_frame) * 1e-6, (stale_seen - last_frame) * 1e-6,
              (stale_seen - killed) * 1e-6, (last_fresh_poll - last_frame) * 1e-6, polls,
              (disconnected - killed) * 1e-6);
  std::printf("[ figures ] outage %.3f s, %ld failed attempts (backoff allows %ld); restart "
              "spawned -> listening %.1f ms; listening -> frames again %.1f ms (spawn -> frames "
              "%.1f ms)\n",
              outage_s, failed_during_outage, MaxAttempts(o, outage_s),
              (listening - restart) * 1e-6, (flowing - listening) * 1e-6, (flowing - restart) * 1e-6);
}

TEST(LeapWire, BadLinesOnTheWireAreDroppedAndCountedByReason) {
  // every sensor artefact of the example trace, through the service, the recorder
  // and `trace show`: the drops a recording reports are those of the trace itself
  const fs::path d = TempDir("artefacts");
  const std::string trace = kRoot + "/traces/sensor_artefacts.yaml";   // 3 s
  ChildProcess serve(kBinary, {"leap-serve", trace, "--port", "0"});
  const int port = ServedPort(serve);
  ASSERT_GT(port, 0) << serve.output();
  const std::string url = "ws://127.0.0.1:" + std::to_string(port) + "/v6.json";
  ChildProcess record(kBinary, {"trace", "record", "--leap", url, "-o",
                                (d / "artefacts.jsonl").string(), "--duration", "10"});
  // the service closes after its last frame; the recorder stops a second later
  record.Wait(Clock::now() + kStartup + std::chrono::seconds(10));
  ASSERT_EQ(record.exit_code(), 0) << record.output();
  EXPECT_NE(record.output().find("14 the parser drops"), std::string::npos) << record.output();
  // the service's last line counts its one client in the singular
  serve.Kill(SIGINT);
  const std::string served = serve.output();
  EXPECT_NE(served.find(" to 1 client"), std::string::npos) << served;
  EXPECT_EQ(served.find("1 clients"), std::string::npos) << served;

  const hand::Recording rec = hand::LoadRecordingFile((d / "artefacts.jsonl").string());
  auto count = [&rec](hand::LeapDrop r) { return rec.drops[static_cast<int>(r)]; };
  EXPECT_EQ(count(hand::LeapDrop::kNonFinite), 1);      // nan at 1.1 s
  EXPECT_EQ(count(hand::LeapDrop::kAbsurd), 4);         // 3 m up on [1.2, 1.22)
  EXPECT_EQ(count(hand::LeapDrop::kRepeated), 1);       // duplicate at 1.8 s
  EXPECT_EQ(count(hand::LeapDrop::kOutOfOrder), 1);     // reorder at 1.9 s
  EXPECT_EQ(count(hand::LeapDrop::kTooManyHands), 6);   // a third hand on [2.1, 2.13)
  EXPECT_EQ(count(hand::LeapDrop::kMalformedJson), 1);  // cut off at 2.3 s
  EXPECT_EQ(count(hand::LeapDrop::kWrongType), 0);
  EXPECT_EQ(rec.dropped.size(), 14u);
  // 601 frames, the duplicate an extra line, the wire-only artefacts in place of frames
  EXPECT_EQ(rec.trace.frames.size(), 601u + 1u - 14u);

  // `trace show` names them, the same for the recording and the scripted trace
  ChildProcess show_rec(kBinary, {"trace", "show", (d / "artefacts.jsonl").string()});
  show_rec.Wait(Clock::now() + kStartup);
  ChildProcess show_yaml(kBinary, {"trace", "show", trace});
  show_yaml.Wait(Clock::now() + kStartup);
  ASSERT_EQ(show_rec.exit_code(), 0) << show_rec.output();
  ASSERT_EQ(show_yaml.exit_code(), 0) << show_yaml.output();
  auto drops_line = [](const std::string& out) {
    const std::size_t at = out.find("dropped:");
    return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
  };
  auto frames_line = [](const std::string& out) {
    const std::size_t at = out.find("frames:");
    return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
  };
  EXPECT_EQ(frames_line(show_rec.output()), frames_line(show_yaml.output()));
  EXPECT_NE(frames_line(show_rec.output()), "");
  const std::string line = drops_line(show_rec.output());
  EXPECT_EQ(line, drops_line(show_yaml.output()));
  for (const char* name : {"non_finite 1", "absurd 4", "repeated 1", "out_of_order 1",
                           "too_many_hands 6", "malformed_json 1"})
    EXPECT_NE(line.find(name), std::string::npos) << line;
  std::printf("[ figures ] wire drops: %s\n", line.c_str());
  fs::remove_all(d);
}

// `trace record` against hostile peers (a fake service in this process): bad bytes
// are exit 2 in one line saying what the peer did, a peer that says nothing is exit
// 3; in no case is a recording (or its .tmp) left behind.
// a text file's lines, without their '\n'
std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

struct RecordRun {
  int exit_code = -1;
  std::string stderr_text;
  bool out_exists = true;
  bool tmp_exists = true;
};

RecordRun RecordFrom(std::uint16_t port, const std::string& connect_wait = "3") {
  const fs::path d = TempDir("record_hostile");
  const fs::path out = d / "r.jsonl";
  const std::string url = "ws://127.0.0.1:" + std::to_string(port) + "/v6.json";
  const testing::CommandResult r = testing::RunCommand(
      kBinary + " trace record --leap " + url + " -o " + out.string() + " --connect-wait " +
      connect_wait + " 2>&1 >/dev/null");
  RecordRun run;
  run.exit_code = r.exit_code;
  run.stderr_text = r.output;
  run.out_exists = fs::exists(out);
  run.tmp_exists = fs::exists(out.string() + ".tmp");
  return run;
}

std::string Peer(std::uint16_t port) { return "127.0.0.1:" + std::to_string(port); }

TEST(LeapWire, RecordAgainstAnHttp200ServerIsBadInputInOneLine) {
  testing::FakeService s("HTTP/1.1 200 OK\r\nContent-Length: 3\r\n\r\nok\n",
                         testing::Answer::kInsteadOfUpgrade);
  const RecordRun r = RecordFrom(s.port());
  EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
  EXPECT_EQ(r.stderr_text, "handjog: the server at " + Peer(s.port()) +
                               " answered HTTP 200, not a WebSocket upgrade (101); nothing recorded\n");
  EXPECT_FALSE(r.out_exists);
  EXPECT_FALSE(r.tmp_exists);
}

TEST(LeapWire, RecordRefusesABinaryFrameAndKeepsNothing) {
  // the version message and a frame as text, then a binary message with line breaks
  const std::string frame = ReadLines(kRoot + "/traces/record_demo.jsonl").at(1);
  const std::string bytes = testing::ServerFrame(0x81, R"({"serviceVersion":"x","version":6})") +
                            testing::ServerFrame(0x81, frame) +
                            testing::ServerFrame(0x82, std::string("\x00\n\x01\n{}\n", 7));
  testing::FakeService s(bytes, testing::Answer::kAfterUpgrade, 1);
  const RecordRun r = RecordFrom(s.port());
  EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
  EXPECT_EQ(r.stderr_text, "handjog: the service at " + Peer(s.port()) +
                               " sent a binary message of 7 bytes (the Leap JSON service sends "
                               "text messages only); nothing recorded\n");
  EXPECT_FALSE(r.out_exists);
  EXPECT_FALSE(r.tmp_exists);
}

TEST(LeapWire, RecordFromASilentServiceSaysNoFrameCame) {
  // a real upgrade, then nothing: connected, but no frame (the environment, exit 3)
  testing::FakeService s("", testing::Answer::kAfterUpgrade);
  const RecordRun r = RecordFrom(s.port(), "1");
  EXPECT_EQ(r.exit_code, 3) << r.stderr_text;
  EXPECT_EQ(r.stderr_text, "handjog: connected to ws://" + Peer(s.port()) +
                               "/v6.json, but no frame came within 1.0 s; nothing recorded\n");
  EXPECT_FALSE(r.out_exists);
  EXPECT_FALSE(r.tmp_exists);
}

TEST(LeapWire, RecordWritesEveryMessageAsOneLine) {
  // a frame sent pretty-printed (line breaks between its tokens) is one line of the
  // recording, the same JSON value; the file has one line per message
  const std::vector<std::string> demo = ReadLines(kRoot + "/traces/record_demo.jsonl");
  const nlohmann::json pretty = nlohmann::json::parse(demo.at(2));
  const std::string bytes = testing::ServerFrame(0x81, demo.at(0)) +
                            testing::ServerFrame(0x81, demo.at(1)) +
                            testing::ServerFrame(0x81, pretty.dump(2)) +
                            testing::ServerFrame(0x81, demo.at(3));
  ASSERT_NE(pretty.dump(2).find('\n'), std::string::npos);
  testing::FakeService s(bytes, testing::Answer::kAfterUpgrade, 1);
  const fs::path d = TempDir("record_lines");
  const fs::path out = d / "r.jsonl";
  const testing::CommandResult r = testing::RunCommand(
      kBinary + " trace record --leap ws://" + Peer(s.port()) + "/v6.json -o " + out.string() +
      " --connect-wait 3 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("recorded 4 messages (3 frames, 0 the parser drops)"), std::string::npos)
      << r.output;
  const std::vector<std::string> lines = ReadLines(out.string());
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], demo.at(0));
  EXPECT_EQ(lines[1], demo.at(1));
  EXPECT_EQ(nlohmann::json::parse(lines[2]), pretty);
  EXPECT_EQ(lines[3], demo.at(3));
}

}  // namespace
}  // namespace handjog
