#pragma once
// TeachRuntime: the control cycle's part of teaching mode, owned by the ControlStack.
//   Record (menu) arms; the next clap starts recording the commanded trajectory
//   (reference position, velocity, gripper after the safety filter) and the
//   following clap ends it. The clap can be given in any menu: in a motion mode the
//   same clap engages motion, so "Record, go to Linear, clap, jog, clap" records a
//   jogged demonstration.
//   Play: StartPlayback (outside the cycle, it plans) makes each cycle's request the
//   Player's, through the same safety filter. A playback runs on its own (it does
//   not need the hands); a clap or a lost robot link stops it.
// Saving, loading and naming happen outside the cycle (stack/teach_host.h).
// Configure/StartPlayback allocate; Before/AfterFilter are noexcept and allocation-free.

#include "core/motion.h"
#include "kinematics/robot_model.h"
#include "safety/safety_config.h"
#include "teach/player.h"
#include "teach/recorder.h"

namespace handjog::teach {

struct TeachStatus {
  bool armed = false;         // Record chosen: the next clap starts recording
  bool recording = false;
  bool recorded = false;      // a recording ended this cycle (take it with TakeRecording)
  long record_samples = 0;    // samples so far (the last one is this cycle's command)
  bool playing = false;
  long play_sample = -1;      // the action sample this cycle commands (-1: approach/idle)
  bool play_done = false;     // a playback ended (or was stopped) this cycle
  bool play_stopped = false;  // ...stopped early by a clap or a lost link
};

class TeachRuntime {
 public:
  void Configure(const kinematics::RobotModel& model, const safety::SafetyConfig& safety,
                 double period_s, double max_record_s);
  // Plans and starts a playback from the reference q_ref (not real-time).
  void StartPlayback(const Action& action, const Vector6d& q_ref, double gripper);
  // Before the filter: handles the request and the clap, and replaces *request with
  // the playback's while playing. Returns true while playing.
  // `record_asked`: the menu's Record was chosen this cycle.
  bool BeforeFilter(bool record_asked, bool clap, bool link_lost,
                    const Vector6d& q_ref, MotionRequest* request) noexcept;
  // After the filter: records the command while recording.
  void AfterFilter(const JointCommand& command) noexcept;

  const TeachStatus& status() const { return status_; }
  const Recorder& recorder() const { return recorder_; }
  const Player& player() const { return player_; }

 private:
  Recorder recorder_;
  Player player_;
  TeachStatus status_;
};

}  // namespace handjog::teach
