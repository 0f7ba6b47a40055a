#pragma once
// Action: a taught motion as a timestamped joint trajectory at the control rate
// (position, velocity and gripper at each instant), with the metadata that ties it
// to where it came from. Stored as human-readable JSON:
//   {"format": "handjog-action", "version": 1, "name": ..., "created": ...,
//    "source": ..., "robot_hash": "<16 hex digits>", "cell": ..., "period_s": ...,
//    "sample_count": N, "duration_s": ...,
//    "samples": [[t, q1..q6, qd1..qd6, gripper], ...]}
// t in s from the first sample (0), q in rad, qd in rad/s, gripper 0 open .. 1 closed.
// Everything before "samples" is the header: a listing reads only that far
// (ReadActionHeader), so a library of long actions lists in the time of its headers.
// sample_count and duration_s came later: a file without them (older handjog) still
// loads, and is listed by reading its samples. Any other key is refused by name.
//
// The cap on one action, for recordings, builds, segments and files alike: 600 s
// and 150001 samples (600 s at the 250 Hz control rate, both ends counted), a file
// no larger than 64 MiB (such an action takes about 30 MB). A lab's longest
// demonstration is minutes; an hour-long "pick*1000" is a mistake, refused before
// anything is written.

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "core/types.h"

namespace handjog::teach {

inline constexpr const char* kActionFormat = "handjog-action";
inline constexpr int kActionVersion = 1;

inline constexpr double kMaxActionSeconds = 600.0;
inline constexpr std::size_t kMaxActionSamples = 150001;
inline constexpr std::uintmax_t kMaxActionFileBytes = std::uintmax_t{64} << 20;
// "600 s and 150001 samples", for help texts and error lines.
std::string ActionCapText();
// Why an action of `samples` samples lasting `duration_s` is over the cap ("" when
// it is not), e.g. "12240.0 s and 3060001 samples, over the cap of one action
// (600 s and 150001 samples)".
std::string CapProblem(std::size_t samples, double duration_s);

struct ActionSample {
  double t = 0.0;                       // s from the action's start
  Vector6d q = Vector6d::Zero();        // rad
  Vector6d qd = Vector6d::Zero();       // rad/s
  double gripper = 0.0;                 // 0 open .. 1 closed
};

struct Action {
  std::string name;
  std::string created;                  // "YYYY-MM-DDTHH:MM:SS" (scenario or wall clock)
  std::string source;                   // "gesture", "build: SPEC", "segment: NAME 2/4", ...
  std::uint64_t robot_hash = 0;         // RobotModel::hash() of the model it was taught on
  std::string cell;                     // the cell's name
  double period_s = 0.004;              // sample period (the control period)
  std::vector<ActionSample> samples;    // evenly spaced by period_s, t[0] = 0

  double duration_s() const { return samples.empty() ? 0.0 : samples.back().t; }
};

// Checks an action name: 1..64 of [A-Za-z0-9_.-], not starting with a dot.
// Returns an empty string when valid, else why not (one line).
std::string NameProblem(const std::string& name);
// Throws InputError("action name \"X\": why") when invalid.
void CheckName(const std::string& name);

// Serialises to the JSON text above (ends with a newline).
std::string ActionToJson(const Action& action);
// Parses the JSON text; throws InputError(origin, 0, what) naming the first problem
// (syntax, format, version, unknown key, missing or mistyped field, non-finite
// value, uneven timestamps, a sample of the wrong size, sample_count or duration_s
// not what the samples say, over the cap).
Action ActionFromJson(const std::string& text, const std::string& origin);

// An action's header: its metadata (samples left empty) and, when the file states
// them before its samples, their count and duration.
struct ActionHeader {
  Action meta;                 // every field but samples
  bool counted = false;        // sample_count and duration_s were in the header
  std::size_t sample_count = 0;
  double duration_s = 0.0;
};
// Reads `in` up to the "samples" key and no further (a streaming parse that stops
// there), checking what it read as ActionFromJson does, the cap included. A header
// without sample_count and duration_s before the samples (an older file, or a hand
// edit that moved them) comes back with counted = false: the caller then needs the
// whole file. Throws InputError(origin, 0, what).
ActionHeader ReadActionHeader(std::istream& in, const std::string& origin);

// Formats a robot hash as 16 hex digits.
std::string HashToHex(std::uint64_t hash);

// Date and time for a name, "YYYY-MM-DD_HH-MM-SS", from Unix seconds (UTC).
std::string NameFromTime(std::int64_t unix_s);
// The same instant as "YYYY-MM-DDTHH:MM:SS" (UTC) for `created`.
std::string IsoFromTime(std::int64_t unix_s);

}  // namespace handjog::teach
