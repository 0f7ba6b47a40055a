#pragma once
// TeachCycle: the teaching mode's part of the control cycle, owned by the
// ControlStack (its other part, between cycles, is library_host.h).
//   Record (menu) arms; the next clap starts recording the commanded trajectory
//   (reference position, velocity, gripper after the safety filter) and the
//   following clap ends it. The clap can be given in any menu: in a motion mode the
//   same clap engages motion, so "Record, go to Linear, clap, jog, clap" records a
//   jogged demonstration.
//   Play: StartPlayback (between cycles, it plans) makes each cycle's request the
//   Player's, through the same safety filter. A playback runs on its own (it does
//   not need the hands); a clap or a lost robot link stops it.
// Each cycle it keeps what the host between cycles needs: the menu's request, what
// happened (TeachStatus), and the filter's reference a playback starts from.
// Configure/StartPlayback/TakeRecording allocate; BeforeFilter, AfterFilter and
// SetReference are noexcept and allocation-free.

#include "core/motion.h"
#include "core/teach_request.h"
#include "kinematics/robot_model.h"
#include "safety/safety_config.h"
#include "teach/motion_recorder.h"
#include "teach/player.h"

namespace handjog::teach {

// What the teaching mode did in one cycle; valid until the next cycle.
struct TeachStatus {
  TeachRequest request;       // the menu's request this cycle (action kNone: none)
  bool armed = false;         // Record chosen: the next clap starts recording
  bool recording = false;
  bool recorded = false;      // a recording ended this cycle (take it with TakeRecording)
  long record_samples = 0;    // samples so far (the last one is this cycle's command)
  bool playing = false;
  long play_sample = -1;      // the action sample this cycle commands (-1: approach/idle)
  bool play_done = false;     // a playback ended (or was stopped) this cycle
  bool play_stopped = false;  // ...stopped early by a clap or a lost link
};

class TeachCycle {
 public:
  // Sizes the recording buffer for max_record_s at period_s and configures the
  // player for the model and the cell. Throws std::invalid_argument. Not real-time.
  void Configure(const kinematics::RobotModel& model, const safety::SafetyConfig& safety,
                 double period_s, double max_record_s);

  // Where a playback started between cycles begins: the filter's reference (rad)
  // and gripper reference (0 open .. 1 closed). The stack sets it on Start;
  // AfterFilter keeps it up to date. Real-time safe.
  void SetReference(const Vector6d& q_ref, double gripper) noexcept;

  // Before the filter: handles the menu's request and the clap, and replaces
  // *request with the playback's while playing. Returns true while playing.
  // `q_ref`: the filter's reference this cycle (rad).
  bool BeforeFilter(const TeachRequest& ask, bool clap, bool link_lost, const Vector6d& q_ref,
                    MotionRequest* request) noexcept;
  // After the filter: records the command while recording; `q_ref_next` is the
  // reference the filter integrated to (the next cycle's).
  void AfterFilter(const JointCommand& command, const Vector6d& q_ref_next) noexcept;

  // Between cycles. Plans and starts a playback of `action` from the reference
  // (SetReference / the last AfterFilter). Throws InputError when the action cannot
  // be played (no samples, another control period). Not real-time.
  void StartPlayback(const Action& action);
  // The same from an explicit start: joint positions (rad) and gripper (0 .. 1).
  void StartPlayback(const Action& action, const Vector6d& q_from, double gripper);
  // The last recording's samples (metadata left to the caller). Not real-time.
  Action TakeRecording() const { return recorder_.TakeAction(); }

  const TeachStatus& status() const { return status_; }
  const MotionRecorder& recorder() const { return recorder_; }
  const Player& player() const { return player_; }

 private:
  MotionRecorder recorder_;
  Player player_;
  TeachStatus status_;
  Vector6d q_ref_ = Vector6d::Zero();
  double gripper_ = 0.0;
};

}  // namespace handjog::teach
