#pragma once
// Recordings: .jsonl files, one Leap v6 WebSocket message per line exactly as the
// service sent it (frames; version and device-event messages are skipped). Loading
// runs every line through LeapFrameParser: a line it drops is left out and counted
// with its reason and line number, so a recording replays as the frame stream the
// control stack would have seen live. Allocates and throws: configure time only.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "hand/leap_frame_parser.h"
#include "hand/trace.h"

namespace handjog::hand {

struct DroppedLine {
  int line = 0;  // 1-based
  LeapDrop reason = LeapDrop::kMalformedJson;
  std::string detail;
};

struct Recording {
  // the accepted frames, timestamps shifted so the first is 0; rate_hz from the
  // timestamps ((n - 1) / span, the median currentFrameRate for a single frame);
  // duration_s = the last timestamp
  Trace trace;
  TimeNs first_timestamp = 0;   // the sensor clock of the first accepted frame (ns)
  long lines = 0;               // non-empty lines
  long version_messages = 0;
  long event_messages = 0;
  std::array<long, kNumLeapDrops> drops{};  // by reason
  std::vector<DroppedLine> dropped;         // every dropped line, in file order
  // per accepted frame: timeVisible per HandSide in s (-1 absent), currentFrameRate
  std::vector<std::array<double, 2>> time_visible_s;
  std::vector<double> frame_rate_hz;
};

// Parses recording text; `origin` names it in messages. Throws InputError when no
// line is an accepted frame (naming the first dropped line and its reason).
Recording ParseRecording(const std::string& text, const std::string& origin);

// Reads and parses a recording file. Throws InputError(path, ...) when it cannot be
// read or holds no frame.
Recording LoadRecordingFile(const std::string& path);

// A gap: consecutive accepted frames farther apart than 2.5 median frame intervals.
struct FrameGap {
  double start_s = 0.0;     // the frame before the gap (recording time, from 0)
  double length_s = 0.0;
};

// What `handjog trace show` prints.
struct RecordingSummary {
  long frames = 0;
  double duration_s = 0.0;
  double rate_hz = 0.0;                   // from the timestamps
  double median_interval_s = 0.0;
  std::array<double, 2> visible_share{};  // per HandSide: share of the time it is seen
  double both_visible_share = 0.0;
  std::vector<FrameGap> gaps;             // in time order
  double longest_gap_s = 0.0;
};

// Time-weighted: a frame counts for the interval to the next one (the last one for
// the median interval). Pure.
RecordingSummary SummarizeRecording(const Recording& recording);

// The line a live message is recorded as (without its '\n'): the message itself
// when it is one line of text; a JSON message with line breaks or other control
// bytes between its tokens, re-written compactly (the same value); false for any
// other (not JSON, and no single line could hold it as sent): it is not written.
bool RecordingLine(std::string_view message, std::string* line);

// Whether `path` names a recording (ends in .jsonl) rather than a scripted trace.
bool IsRecordingPath(const std::string& path);

}  // namespace handjog::hand
