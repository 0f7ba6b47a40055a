// handjog trace expand FILE -o OUT.jsonl [--rate HZ]
// handjog trace record --leap ws://HOST:PORT/v6.json -o OUT.jsonl [--duration S]
// handjog trace show FILE

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include "app/commands.h"
#include "app/flags.h"
#include "app/stop_signal.h"
#include "config/yaml_reader.h"
#include "core/errors.h"
#include "hand/leap_json.h"
#include "hand/leap_recording.h"
#include "hand/leap_websocket_source.h"
#include "hand/trace.h"

namespace handjog::app {
namespace {

struct ExpandArgs {
  std::string file;
  std::string out;
  double rate = 0.0;
};

int Expand(const ExpandArgs& a) {
  const hand::Trace trace = hand::LoadTraceFile(a.file, a.rate);
  PrepareOutputFile(a.out);
  // write beside the target, then rename: a half-written file is never visible, and
  // a failed write leaves nothing behind
  const std::string tmp = a.out + ".tmp";
  bool written = false;
  {
    std::ofstream o(tmp);
    if (o) {
      hand::WriteTraceJsonl(trace, o);
      o.close();
      written = static_cast<bool>(o);
    }
  }
  std::error_code ec;
  if (written) std::filesystem::rename(tmp, a.out, ec);
  if (!written || ec) {
    std::filesystem::remove(tmp, ec);
    throw EnvironmentError(a.out + ": cannot write the output file");
  }
  std::printf("%zu frames at %.1f Hz (%.3f s) -> %s\n", trace.frames.size(), trace.rate_hz,
              trace.duration_s, a.out.c_str());
  return kExitOk;
}

struct RecordArgs {
  std::string leap = "ws://127.0.0.1:6437/v6.json";
  std::string out;
  double duration_s = 10.0;
  double connect_wait_s = 5.0;
};

// Writes every message of a live session as received, one per line, from the first
// message to `duration` after the first frame. Runs on the source's reader thread.
// Binary messages never get here (the source refuses them); a text message that is
// not one line is re-written compactly when it is JSON and left out otherwise
// (hand::RecordingLine), so every line is one message.
class SessionWriter {
 public:
  SessionWriter(std::ofstream* out, double duration_s) : out_(out), duration_s_(duration_s) {}

  void OnMessage(std::string_view message) {
    if (done_.load()) return;
    const double now = Seconds();
    hand::LeapFrame frame;
    const hand::LeapParseResult r = parser_.Parse(message, &frame);
    if (r.kind == hand::LeapMessageKind::kFrame && first_frame_s_ < 0.0) first_frame_s_ = now;
    if (first_frame_s_ >= 0.0 && now >= first_frame_s_ + duration_s_) {
      done_.store(true);
      return;
    }
    if (!hand::RecordingLine(message, &line_)) {
      left_out_.fetch_add(1);
      return;
    }
    *out_ << line_ << '\n';
    lines_.fetch_add(1);
    if (r.kind == hand::LeapMessageKind::kFrame) frames_.fetch_add(1);
  }

  bool done() const { return done_.load(); }
  long lines() const { return lines_.load(); }
  long frames() const { return frames_.load(); }
  long left_out() const { return left_out_.load(); }
  const hand::LeapFrameParser& parser() const { return parser_; }  // after the source stopped

 private:
  static double Seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  std::ofstream* out_;
  double duration_s_;
  hand::LeapFrameParser parser_;
  std::string line_;
  double first_frame_s_ = -1.0;
  std::atomic<bool> done_{false};
  std::atomic<long> lines_{0};
  std::atomic<long> frames_{0};
  std::atomic<long> left_out_{0};
};

// Removes the half-made output unless it was kept.
struct TmpFile {
  std::string path;
  bool keep = false;
  ~TmpFile() {
    if (keep) return;
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

int Record(const RecordArgs& a) {
  if (!(a.duration_s > 0.0) || !std::isfinite(a.duration_s))
    throw InputError("", 0, "--duration must be a positive number of seconds");
  hand::LeapSourceOptions options;
  options.endpoint = hand::ParseLeapEndpoint(a.leap);
  options.connect_timeout_s = std::min(options.connect_timeout_s, a.connect_wait_s);
  TmpFile tmp{a.out + ".tmp"};
  std::ofstream o(tmp.path, std::ios::binary);
  if (!o) throw EnvironmentError(a.out + ": cannot write the output file");
  SessionWriter recorder(&o, a.duration_s);
  options.on_message = [&recorder](std::string_view m) { recorder.OnMessage(m); };

  InstallStopSignal();
  bool ended = false;
  hand::LeapSourceStats stats;
  hand::LeapError error;
  bool reached = false;
  {
    hand::LeapWebSocketSource source(options);
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      stats = source.stats();
      if (recorder.done() || StopRequested()) break;
      // bad bytes from the peer end the recording at once: what came is not kept
      if (hand::IsBadInput(stats.failure)) {
        error = source.last_error();
        if (hand::IsBadInput(error.failure)) break;
      }
      const double waited =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (stats.frames == 0 && waited > a.connect_wait_s) {
        error = source.last_error();
        reached = source.ever_reached();
        break;
      }
      // the service stopped sending (a trace that ended): keep what came
      const TimeNs now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                std::chrono::steady_clock::now() - options.origin)
                                .count();
      if (stats.frames > 0 && now_ns - source.last_frame_at() > SecondsToNs(1.0)) {
        ended = true;
        break;
      }
    }
  }  // the reader thread has stopped: the recorder is ours alone
  o.close();
  if (hand::IsBadInput(error.failure)) throw InputError("", 0, error.text + "; nothing recorded");
  if (recorder.frames() == 0) {
    // what really happened: nothing listens, it is not a Leap, or it sent no frame
    const std::string wait = config::FormatNumber(a.connect_wait_s);
    if (StopRequested())
      throw EnvironmentError("stopped before a frame came from " + a.leap + "; nothing recorded");
    if (!reached || stats.connects == 0)
      throw EnvironmentError((error.text.empty() ? "no answer from " + a.leap : error.text) +
                             " (tried for " + wait + " s); nothing recorded");
    throw EnvironmentError("connected to " + a.leap + ", but no frame came within " + wait +
                           " s; nothing recorded");
  }
  if (!o) throw EnvironmentError(a.out + ": cannot write the output file");
  std::filesystem::rename(tmp.path, a.out);
  tmp.keep = true;
  const long dropped = recorder.parser().dropped();
  std::printf("recorded %ld messages (%ld frames, %ld the parser drops) from %s -> %s%s\n",
              recorder.lines(), recorder.frames(), dropped, a.leap.c_str(), a.out.c_str(),
              StopRequested() ? " (stopped)" : ended ? " (the service stopped sending)" : "");
  if (recorder.left_out() > 0)
    std::printf("left out %ld messages that are neither one line nor JSON\n", recorder.left_out());
  return kExitOk;
}

struct ShowArgs {
  std::string file;
};

int Show(const ShowArgs& a) {
  // a scripted trace is shown as what it sends on the wire
  hand::Recording rec;
  std::string kind;
  if (hand::IsRecordingPath(a.file)) {
    rec = hand::LoadRecordingFile(a.file);
    kind = "recording";
  } else {
    const hand::Trace trace = hand::LoadTraceFile(a.file);
    std::ostringstream jsonl;
    hand::WriteTraceJsonl(trace, jsonl);
    rec = hand::ParseRecording(jsonl.str(), a.file);
    kind = "scripted trace, as Leap v6 JSON";
  }
  const hand::RecordingSummary sum = hand::SummarizeRecording(rec);
  std::printf("%s: %s, %ld messages (%ld version, %ld events)\n", a.file.c_str(), kind.c_str(),
              rec.lines, rec.version_messages, rec.event_messages);
  std::printf("frames:   %ld accepted, %zu dropped\n", sum.frames, rec.dropped.size());
  std::printf("duration: %.3f s, rate %.1f Hz (median interval %.3f ms)\n", sum.duration_s,
              sum.rate_hz, sum.median_interval_s * 1e3);
  std::printf("visible:  left %.1f %%, right %.1f %%, both %.1f %%\n", 100.0 * sum.visible_share[0],
              100.0 * sum.visible_share[1], 100.0 * sum.both_visible_share);
  std::printf("gaps:     %zu longer than 2.5 frame intervals", sum.gaps.size());
  if (!sum.gaps.empty()) std::printf(" (longest %.3f s)", sum.longest_gap_s);
  std::printf("\n");
  constexpr std::size_t kListed = 10;
  for (std::size_t i = 0; i < sum.gaps.size() && i < kListed; ++i)
    std::printf("  at %.3f s for %.3f s\n", sum.gaps[i].start_s, sum.gaps[i].length_s);
  if (sum.gaps.size() > kListed) std::printf("  ... %zu more\n", sum.gaps.size() - kListed);
  std::printf("dropped: ");
  bool any = false;
  for (int r = 0; r < hand::kNumLeapDrops; ++r) {
    if (rec.drops[r] == 0) continue;
    std::printf("%s%s %ld", any ? ", " : " ", hand::LeapDropName(static_cast<hand::LeapDrop>(r)),
                rec.drops[r]);
    any = true;
  }
  std::printf("%s\n", any ? "" : " none");
  for (std::size_t i = 0; i < rec.dropped.size() && i < kListed; ++i) {
    const hand::DroppedLine& d = rec.dropped[i];
    std::printf("  line %d: %s: %s\n", d.line, hand::LeapDropName(d.reason), d.detail.c_str());
  }
  if (rec.dropped.size() > kListed) std::printf("  ... %zu more\n", rec.dropped.size() - kListed);
  return kExitOk;
}

}  // namespace

void AddTraceCommand(CLI::App& app, Commands* out) {
  CLI::App* trace = app.add_subcommand("trace", "work with hand traces");
  trace->require_subcommand(1);
  auto args = std::make_shared<ExpandArgs>();
  CLI::App* expand = trace->add_subcommand("expand", "expand a scripted trace to Leap v6 JSON Lines");
  expand->add_option("file", args->file, "trace file (traces/*.yaml)")->required();
  expand->add_option("-o,--output", args->out, "output .jsonl file")->required()->check(kOutputFile);
  expand->add_option("--rate", args->rate, "frame rate in Hz (default: the trace's own)")
      ->check(PositiveUpTo(10000.0));
  out->push_back({expand, [args] { return Expand(*args); }});

  auto rec = std::make_shared<RecordArgs>();
  CLI::App* record = trace->add_subcommand("record", "record a live Leap session to JSON Lines");
  record->add_option("--leap", rec->leap, "the service: ws://HOST:PORT/v6.json")
      ->capture_default_str();
  record->add_option("-o,--output", rec->out, "output .jsonl file")->required()->check(kOutputFile);
  record->add_option("--duration", rec->duration_s, "seconds from the first frame")
      ->check(PositiveUpTo(3600.0))
      ->capture_default_str();
  record->add_option("--connect-wait", rec->connect_wait_s,
                     "give up when no frame came within this many seconds")
      ->check(PositiveUpTo(3600.0))
      ->capture_default_str();
  out->push_back({record, [rec] { return Record(*rec); }});

  auto show_args = std::make_shared<ShowArgs>();
  CLI::App* show = trace->add_subcommand(
      "show", "summarise a trace or recording: duration, rate, visibility, gaps, drops");
  show->add_option("file", show_args->file, "traces/*.yaml or a .jsonl recording")->required();
  out->push_back({show, [show_args] { return Show(*show_args); }});
}

}  // namespace handjog::app
