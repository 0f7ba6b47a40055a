#include "hand/leap_recording.h"

#include <algorithm>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "config/yaml_reader.h"
#include "core/errors.h"

namespace handjog::hand {

bool IsRecordingPath(const std::string& path) {
  constexpr std::string_view kExt = ".jsonl";
  return path.size() >= kExt.size() && path.compare(path.size() - kExt.size(), kExt.size(), kExt) == 0;
}

namespace {

// a byte no line of a recording may hold: a control byte other than a tab
bool IsBinaryByte(unsigned char c) { return (c < 0x20 && c != '\t') || c == 0x7f; }

}  // namespace

bool RecordingLine(std::string_view message, std::string* line) {
  const bool text = std::none_of(message.begin(), message.end(),
                                 [](char c) { return IsBinaryByte(static_cast<unsigned char>(c)); });
  if (text) {
    line->assign(message);
    return true;
  }
  const nlohmann::json j = nlohmann::json::parse(message, nullptr, false);
  if (j.is_discarded()) return false;
  *line = j.dump();
  return true;
}

Recording ParseRecording(const std::string& text, const std::string& origin) {
  Recording rec;
  rec.trace.source = origin;
  LeapFrameParser parser;
  LeapFrame frame;
  int line_no = 0;
  int first_line = 0;  // of the first accepted frame
  std::size_t pos = 0;
  while (pos < text.size()) {
    // one line, without its '\n' (and a '\r' before it)
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
    ++rec.lines;
    // what no Leap service sends: a line longer than any message, bytes that are
    // not text (a binary message written raw, a file that is not a recording)
    if (line.size() > kMaxLeapMessageBytes)
      throw InputError(origin, line_no,
                       "a line of " + std::to_string(line.size()) + " bytes: longer than any Leap message (at most " +
                           std::to_string(kMaxLeapMessageBytes) + ")");
    for (std::size_t i = 0; i < line.size(); ++i) {
      const auto c = static_cast<unsigned char>(line[i]);
      if (IsBinaryByte(c)) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", c);
        throw InputError(origin, line_no,
                         std::string("binary byte ") + hex + " at byte " + std::to_string(i + 1) +
                             ": a recording holds one text message per line");
      }
    }

    const LeapParseResult r = parser.Parse(line, &frame);
    switch (r.kind) {
      case LeapMessageKind::kVersion: ++rec.version_messages; break;
      case LeapMessageKind::kEvent: ++rec.event_messages; break;
      case LeapMessageKind::kDropped:
        ++rec.drops[static_cast<int>(r.drop)];
        rec.dropped.push_back({line_no, r.drop, r.detail});
        break;
      case LeapMessageKind::kFrame:
        // the span is checked before anything is sized by it (a run's series, a
        // scenario's duration): frames only go forward, so against the first
        if (rec.trace.frames.empty()) {
          first_line = line_no;
        } else if (const double span_s =
                       static_cast<double>(frame.frame.timestamp - rec.trace.frames.front().timestamp) / 1e9;
                   span_s > kMaxTraceDurationS) {
          throw InputError(origin, line_no,
                           "timestamp " + std::to_string(frame.frame.timestamp / 1000) + " us is " +
                               config::FormatNumber(span_s) + " s after the first frame's (line " +
                               std::to_string(first_line) + "): a recording spans at most " +
                               config::FormatNumber(kMaxTraceDurationS) + " s");
        }
        rec.trace.frames.push_back(frame.frame);
        rec.time_visible_s.push_back(frame.time_visible_s);
        rec.frame_rate_hz.push_back(frame.frame_rate_hz);
        break;
    }
  }
  if (rec.trace.frames.empty()) {
    std::string why = "no frame in the recording";
    if (!rec.dropped.empty()) {
      const DroppedLine& d = rec.dropped.front();
      why += " (" + std::to_string(rec.dropped.size()) +
             (rec.dropped.size() == 1 ? " line" : " lines") + " dropped; line " +
             std::to_string(d.line) + ": " + LeapDropName(d.reason) + ": " + d.detail + ")";
    }
    throw InputError(origin, 0, why);
  }

  // timestamps from 0
  rec.first_timestamp = rec.trace.frames.front().timestamp;
  for (HandFrame& f : rec.trace.frames) f.timestamp -= rec.first_timestamp;
  const std::size_t n = rec.trace.frames.size();
  rec.trace.duration_s = NsToSeconds(rec.trace.frames.back().timestamp);
  if (n >= 2 && rec.trace.duration_s > 0.0) {
    rec.trace.rate_hz = static_cast<double>(n - 1) / rec.trace.duration_s;
  } else {
    std::vector<double> rates = rec.frame_rate_hz;
    std::sort(rates.begin(), rates.end());
    const double median = rates[rates.size() / 2];
    rec.trace.rate_hz = median > 0.0 ? median : 200.0;
  }
  return rec;
}

RecordingSummary SummarizeRecording(const Recording& recording) {
  RecordingSummary sum;
  const std::vector<HandFrame>& f = recording.trace.frames;
  sum.frames = static_cast<long>(f.size());
  sum.duration_s = recording.trace.duration_s;
  sum.rate_hz = recording.trace.rate_hz;
  if (f.empty()) return sum;

  // the median frame interval
  std::vector<TimeNs> dt;
  for (std::size_t i = 1; i < f.size(); ++i) dt.push_back(f[i].timestamp - f[i - 1].timestamp);
  std::vector<TimeNs> sorted = dt;
  std::sort(sorted.begin(), sorted.end());
  const TimeNs median = sorted.empty() ? 0 : sorted[sorted.size() / 2];
  sum.median_interval_s = NsToSeconds(median);

  // visibility, each frame weighted by its interval; gaps
  double total = 0.0;
  std::array<double, 2> seen{};
  double both = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const TimeNs w_ns = i + 1 < f.size() ? dt[i] : median;
    const double w = NsToSeconds(w_ns);
    total += w;
    for (int s = 0; s < 2; ++s)
      if (f[i].hands[s].present) seen[s] += w;
    if (f[i].both_present()) both += w;
    if (i + 1 < f.size() && median > 0 && dt[i] * 2 > median * 5) {
      sum.gaps.push_back({NsToSeconds(f[i].timestamp), NsToSeconds(dt[i])});
      sum.longest_gap_s = std::max(sum.longest_gap_s, NsToSeconds(dt[i]));
    }
  }
  if (total > 0.0) {
    for (int s = 0; s < 2; ++s) sum.visible_share[s] = seen[s] / total;
    sum.both_visible_share = both / total;
  }
  return sum;
}

Recording LoadRecordingFile(const std::string& path) {
  return ParseRecording(config::ReadFile(path, "recording"), path);
}

}  // namespace handjog::hand
