#pragma once
// Action: a taught motion as a timestamped joint trajectory at the control rate
// (position, velocity and gripper at each instant), with the metadata that ties it
// to where it came from. Stored as human-readable JSON:
//   {"format": "handjog-action", "version": 1, "name": ..., "created": ...,
//    "source": ..., "robot_hash": "<16 hex digits>", "cell": ..., "period_s": ...,
//    "samples": [[t, q1..q6, qd1..qd6, gripper], ...]}
// t in s from the first sample (0), q in rad, qd in rad/s, gripper 0 open .. 1 closed.

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"

namespace handjog::teach {

inline constexpr const char* kActionFormat = "handjog-action";
inline constexpr int kActionVersion = 1;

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
// (syntax, format, version, missing or mistyped field, non-finite value, uneven
// timestamps, a sample of the wrong size).
Action ActionFromJson(const std::string& text, const std::string& origin);

// Formats a robot hash as 16 hex digits.
std::string HashToHex(std::uint64_t hash);

// Date and time for a name, "YYYY-MM-DD_HH-MM-SS", from Unix seconds (UTC).
std::string NameFromTime(std::int64_t unix_s);
// The same instant as "YYYY-MM-DDTHH:MM:SS" (UTC) for `created`.
std::string IsoFromTime(std::int64_t unix_s);

}  // namespace handjog::teach
