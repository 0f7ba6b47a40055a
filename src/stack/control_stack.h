#pragma once
// ControlStack: one control cycle = sanitizer -> gestures -> teleop -> safety, under
// the input watchdog (stale input, softener, link loss) and the check of the robot's
// measured state (a jump beyond the joints' top speeds holds), with the teaching mode's
// cycle part (recording, playback). The same stack runs in a scenario (simulated
// clock) and live (wall clock); only the clock, the hand source and the robot
// backend differ. Configure may allocate and throw; Step is noexcept and
// allocation-free. File I/O of the teaching mode happens between cycles
// (teach/library_host.h drives teach()).

#include "core/gestures.h"
#include "core/hand_frame.h"
#include "core/motion.h"
#include "core/status.h"
#include "core/teach_request.h"
#include "gesture/gesture_recognizer.h"
#include "kinematics/robot_model.h"
#include "safety/input_watchdog.h"
#include "safety/safety_config.h"
#include "safety/safety_filter.h"
#include "teach/teach_cycle.h"
#include "teleop/menu.h"
#include "teleop/teleop.h"
#include "teleop/teleop_config.h"

namespace handjog::stack {

struct StackConfig {
  kinematics::RobotModel robot;
  safety::SafetyConfig safety;
  gesture::GestureConfig gestures;
  teleop::TeleopConfig teleop;
  // starting mode; kIdle starts at the main menu (taps navigate from there)
  teleop::TeleopMode mode = teleop::TeleopMode::kLinear;
  int joint = 0;                    // 0..5, for the joint mode
  double period_s = 0.004;          // control period (250 Hz, the ABB cycle class)
  // stale input and the softener ramp: the one configured value of each (teleop's
  // tracking takes the watchdog's stale verdict)
  safety::InputWatchdogConfig watchdog;
  // the measured joint state checked against the last one (jumps beyond the joints'
  // top speeds, robot.max_velocity(), hold the stack: kHaltInconsistentState)
  safety::StateCheckConfig state_check;
  double max_record_s = 300.0;      // longest teaching-mode recording (buffer sized once)
};

// Everything one cycle produced, for the backend, reports and overlays.
struct StepResult {
  JointCommand command;
  MotionRequest request;            // teleop's request before safety
  StepStatus status;
  Gestures gestures;
  double softener = 1.0;            // factor applied this cycle
  bool engaged = false;
  teleop::TeleopMode mode = teleop::TeleopMode::kLinear;
  double speed_scale = 0.0;         // teleop's option factor * modulation
  int joint = 0;                    // selected joint 0..5 (joint mode)
  bool clutched = false;            // imitation clutch (right fist) held
  teleop::Notice notice = teleop::Notice::kNone;
  // the teaching mode: the menu's request, recording, playback (teach/teach_cycle.h)
  teach::TeachStatus teach_status;
  // the menu's state this cycle; teleop::ViewOf (teleop/menu_view.h) projects it
  // for a screen
  teleop::Menu menu{teleop::MenuId::kMain};
  teleop::TeleopConfig options;     // the options in force (the menu changes them)
};

class ControlStack {
 public:
  // Throws std::invalid_argument on a bad configuration. Not real-time.
  void Configure(const StackConfig& config);
  // Synchronises the reference with the robot before the first Step.
  void Start(const RobotState& state, TimeNs now) noexcept;
  // One control cycle at `now`. `fresh_frame` is the hand frame that arrived since
  // the last cycle, or nullptr. The result stays valid until the next Step.
  const StepResult& Step(TimeNs now, const HandFrame* fresh_frame,
                         const RobotState& state) noexcept;

  const StepResult& last() const { return result_; }
  const StackConfig& config() const { return config_; }
  const safety::SafetyFilter& safety() const { return safety_; }
  const safety::InputWatchdog& watchdog() const { return watchdog_; }
  const safety::StateConsistency& state_check() const { return state_check_; }
  const teleop::Teleop& teleop() const { return teleop_; }
  // The teaching mode's cycle part, for the host between cycles (starting a
  // playback, taking a recording). Not for use during a Step.
  teach::TeachCycle& teach() { return teach_; }
  const teach::TeachCycle& teach() const { return teach_; }
  // Plugs the recorded actions into the menu (not owned; nullptr: none). Real-time
  // safe; call between Steps.
  void SetActionCatalog(const ActionCatalog* catalog) noexcept {
    teleop_.SetActionCatalog(catalog);
  }

 private:
  StackConfig config_;
  gesture::GestureRecognizer gestures_;
  teleop::Teleop teleop_;
  safety::SafetyFilter safety_;
  safety::InputWatchdog watchdog_;
  safety::StateConsistency state_check_;
  teach::TeachCycle teach_;
  StepResult result_;
};

// Names for reports and overlays.
const char* ModeName(teleop::TeleopMode mode) noexcept;

}  // namespace handjog::stack
