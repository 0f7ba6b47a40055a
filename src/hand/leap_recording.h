#pragma once
// Recordings: .jsonl files, one Leap v6 WebSocket message per line exactly as the
// service sent it (frames; version and device-event messages are skipped). Loading
// runs every line through LeapFrameParser: a line it drops is left out and counted
// with its reason and line number, so a recording replays as the frame stream the
// control stack would have seen live. Allocates and throws: configure time only.

#include <array>
#include <string>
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

// Whether `path` names a recording (ends in .jsonl) rather than a scripted trace.
bool IsRecordingPath(const std::string& path);

}  // namespace handjog::hand
