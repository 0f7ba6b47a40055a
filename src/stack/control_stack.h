#pragma once
// ControlStack: one control cycle = sanitizer -> gestures -> teleop -> safety.
// The same stack runs in a scenario (simulated clock) and live (wall clock); only
// the clock, the hand source and the robot backend differ. Configure may allocate
// and throw; Step is noexcept and allocation-free.

#include <array>

#include "core/gestures.h"
#include "core/hand_frame.h"
#include "core/motion.h"
#include "core/status.h"
#include "gesture/gesture_recognizer.h"
#include "kinematics/robot_model.h"
#include "safety/safety_config.h"
#include "safety/safety_filter.h"
#include "teach/teach_runtime.h"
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
  double stale_input_s = 0.100;     // no fresh frame for this long -> hold
  double softener_s = 2.0;          // ramp from 0 to full after tracking comes back
  double max_record_s = 300.0;      // longest teaching-mode recording (buffer sized once)
};

// The menu as the screen shows it: where the user is and which finger triggers what.
struct MenuView {
  teleop::MenuId id = teleop::MenuId::kMain;
  std::array<teleop::MenuItem, teleop::kMenuFingers> items{};  // by finger 0..7
  std::array<bool, teleop::kMenuFingers> active{};             // item shows as "on"
  int page = 0;                     // action list page, 0-based
  int page_count = 1;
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
  teleop::TeachRequest teach;       // this cycle's request to the teach module
  teach::TeachStatus teach_status;  // recording / playback (teach/teach_runtime.h)
  MenuView menu;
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
  const teleop::Teleop& teleop() const { return teleop_; }
  // Plugs the teach module's recorded actions into the menu (not owned; nullptr: none).
  void SetActionCatalog(const teleop::ActionCatalog* catalog) noexcept {
    teleop_.SetActionCatalog(catalog);
  }
  // Teaching mode: plays `action` from the current reference through the safety
  // filter (plans; not real-time, call between Steps). Throws InputError.
  void StartPlayback(const teach::Action& action) {
    teach_.StartPlayback(action, safety_.reference(), result_.command.gripper);
  }
  // The last recording's samples (metadata left to the caller). Not real-time.
  teach::Action TakeRecording() const { return teach_.recorder().TakeAction(); }

 private:
  double Softener(TimeNs now, bool tracking) noexcept;

  StackConfig config_;
  gesture::GestureRecognizer gestures_;
  teleop::Teleop teleop_;
  safety::SafetyFilter safety_;
  teach::TeachRuntime teach_;
  StepResult result_;
  TimeNs last_fresh_ = 0;
  bool ever_fresh_ = false;
  bool was_tracking_ = false;
  bool tracked_before_ = false;
  bool ramping_ = false;
  TimeNs ramp_start_ = 0;
  bool link_lost_ = false;           // the last state was invalid (robot link down)
};

// Names for reports and overlays.
const char* ModeName(teleop::TeleopMode mode) noexcept;

}  // namespace handjog::stack
