#pragma once
// InputWatchdog: the supervision of what the control cycle is fed (control guide,
// "Hands surveillance"), one place for three things:
//   stale input   no fresh hand frame for longer than stale_input_s (strictly): the
//                 cycle holds (kHaltStaleInput)
//   softener      after the hands were tracked, lost and are tracked again (tracked =
//                 the gestures' tracking and input not stale), the factor on every
//                 request ramps linearly from 0 to 1 over softener_s; the first sight
//                 of the hands is not softened
//   link loss     a robot state that is not valid: the cycle holds and disengages
//                 (kHaltLinkLost); the first valid state after it says "resynchronise"
//                 (the backend decides validity, e.g. its own wire timeout)
// StateConsistency (below) supervises the robot state itself: a measured joint
// that jumps farther than its top speed allows is an inconsistent state.
// Config (immutable) + state (per cycle) + pure functions of them (Model/Data).
// Configure may throw; Start and Update are noexcept and allocation-free.

#include <cstdint>

#include "core/motion.h"
#include "core/stale_input.h"
#include "core/types.h"

namespace handjog::safety {

struct InputWatchdogConfig {
  // s, > 0: no fresh frame for longer than this and the input is stale. The one
  // stale-input limit: the stack passes it to teleop's tracking, the live run to
  // the Leap client (core/stale_input.h)
  double stale_input_s = kDefaultStaleInputS;
  // s, >= 0: the softener's ramp from 0 to full after the hands come back; 0: none
  double softener_s = 2.0;
};

// Throws std::invalid_argument naming the field: stale_input_s must be positive
// and finite, softener_s non-negative and finite.
void ValidateInputWatchdogConfig(const InputWatchdogConfig& config);

// Whether input whose last fresh frame came at `last_fresh` is stale at `now` (ns):
// more than stale_ns ago. Real-time safe.
constexpr bool InputStale(TimeNs last_fresh, TimeNs now, TimeNs stale_ns) noexcept {
  return now - last_fresh > stale_ns;
}

// The softener factor `since_back` (ns) after the hands came back: since_back /
// softener_s in [0, 1), and exactly 1 from softener_s on (and for softener_s <= 0).
// Real-time safe.
double SoftenerRamp(TimeNs since_back, double softener_s) noexcept;

// What the watchdog says about one cycle.
struct InputVerdict {
  bool stale = false;        // hold: no fresh frame for longer than stale_input_s
  bool tracking = false;     // the hands are tracked and the input is not stale
  double softener = 1.0;     // factor on the request, in [0, 1]
  bool ramping = false;      // the softener is ramping (softener < 1)
  bool link_lost = false;    // the robot state is not valid: hold and disengage
  bool link_back = false;    // the first valid state after a loss: resynchronise
};

class InputWatchdog {
 public:
  // Throws std::invalid_argument (ValidateInputWatchdogConfig). Not real-time.
  void Configure(const InputWatchdogConfig& config);
  // Starts supervising at `now` (ns): input counts as fresh at `now`, nothing was
  // tracked before, and the link is lost when the first state is not valid.
  void Start(TimeNs now, bool state_valid) noexcept;
  // One cycle at `now` (ns, non-decreasing): `frame_fresh` a valid frame arrived
  // this cycle, `hands_tracked` the gestures' tracking, `state_valid` the robot
  // state's. The verdict stays valid until the next Update. Real-time safe.
  const InputVerdict& Update(TimeNs now, bool frame_fresh, bool hands_tracked,
                             bool state_valid) noexcept;

  const InputWatchdogConfig& config() const { return config_; }
  const InputVerdict& verdict() const { return verdict_; }
  // ns since the loop's origin of the last fresh frame (Start's `now` before one)
  TimeNs last_fresh() const { return last_fresh_; }

 private:
  InputWatchdogConfig config_;
  TimeNs stale_ns_ = SecondsToNs(kDefaultStaleInputS);
  InputVerdict verdict_;
  TimeNs last_fresh_ = 0;
  bool was_tracking_ = false;
  bool tracked_before_ = false;
  TimeNs ramp_start_ = 0;
  bool link_lost_ = false;
};

// The measured joint state checked against the one before it (issue 16, item 10):
// joint i may move at most jump_tolerance * max_speed[i] * dt between two states,
// dt the time since the previous state first appeared (at least one period, so a
// state repeated while the robot side sends slower than the cycle does not count
// against the next one). A jump beyond that, or a non-finite position, is a fault:
// the stack holds and disengages (kHaltInconsistentState). The fault ends after
// resync_samples consecutive consistent cycles, each judged against the newest
// state; then the stack resynchronises its reference with the robot, and motion
// needs a fresh engage, as after link loss. An invalid state (no link) is not
// judged; the first valid one after it is the new baseline.
struct StateCheckConfig {
  // x the joint's top speed: the drives overshoot a little and a cycle may see two
  // periods of motion; a 1 rad jump in 4 ms is 57 x joint 1's 250 deg/s
  double jump_tolerance = 3.0;
  // consistent cycles in a row that end a fault (0.1 s at 250 Hz)
  int resync_samples = 25;
};

// Throws std::invalid_argument naming the field: jump_tolerance at least 1 and
// finite, resync_samples at least 1.
void ValidateStateCheckConfig(const StateCheckConfig& config);

struct StateVerdict {
  bool inconsistent = false;  // hold and disengage this cycle
  bool resync = false;        // the fault ended this cycle: resynchronise the reference
};

class StateConsistency {
 public:
  // max_speed: the joints' top speeds (rad/s, > 0), period_s the control period.
  // Throws std::invalid_argument. Not real-time.
  void Configure(const Vector6d& max_speed, double period_s, const StateCheckConfig& config);
  // Starts from `state` (the stack's Start). Real-time safe.
  void Start(const RobotState& state, TimeNs now) noexcept;
  // One cycle's state at `now` (ns, non-decreasing). Real-time safe.
  const StateVerdict& Update(TimeNs now, const RobotState& state) noexcept;

  const StateVerdict& verdict() const { return verdict_; }
  const StateCheckConfig& config() const { return config_; }
  // Faults (jumps) seen so far, and the largest jump's ratio to what was allowed.
  std::int64_t faults() const { return faults_; }
  double worst_ratio() const { return worst_ratio_; }

 private:
  StateCheckConfig config_;
  Vector6d max_speed_ = Vector6d::Ones();
  double period_s_ = 0.004;
  StateVerdict verdict_;
  Vector6d last_ = Vector6d::Zero();   // the newest valid state's positions
  TimeNs last_time_ = 0;               // when they first appeared
  bool have_last_ = false;
  int consistent_ = 0;
  std::int64_t faults_ = 0;
  double worst_ratio_ = 0.0;
};

}  // namespace handjog::safety
