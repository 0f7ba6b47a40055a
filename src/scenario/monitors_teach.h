#pragma once
// Teaching mode in scenarios: the teach monitors, judged on the twin's ground truth
// (the library host that saves and plays runs between cycles, teach_hook.h):
//   teach_replay {max_rms_mm: 1.0, min_record_s: 1.0, recording: 1}
//       the twin's TCP while the chosen recording (1 = the first) was being taught
//       and while it was then played back, sample by sample: the RMS distance is at
//       most max_rms_mm, the recording lasts at least min_record_s and the playback
//       covers all of it
//   teach_play_complete {min_played_s: 1.0}
//       a playback ran to its end (not stopped) and lasted at least min_played_s

#include <memory>
#include <string>

#include "scenario/closed_loop.h"
#include "scenario/monitors.h"

namespace handjog::scenario {

void ValidateTeachReplay(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeTeachReplay(const ExpectationSpec& e, const MonitorContext& c);
void ValidateTeachPlayComplete(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeTeachPlayComplete(const ExpectationSpec& e, const MonitorContext& c);

}  // namespace handjog::scenario
