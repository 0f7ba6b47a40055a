#pragma once
// Teleoperation (control guide, "Menu", "Linear commandment", "Joint-by-joint
// jogging", "Specular imitation", "Advanced options", "Gripper", "Hands
// surveillance"): one cycle's Gestures in, one MotionRequest out, before any safety
// limit. The menu (teleop/menu.h) is driven by finger taps and chooses the mode.

#include <cstdint>

#include "core/gestures.h"
#include "core/motion.h"
#include "core/types.h"
#include "teleop/menu.h"
#include "teleop/teleop_config.h"

namespace handjog::teleop {

// Which motion mode is running. kIdle: a menu without motion (main, teaching,
// options); nothing moves and a clap only raises Notice::kEnterMotionMode.
enum class TeleopMode : std::uint8_t { kLinear = 0, kJoint, kImitation, kIdle };

// The motion mode a menu level runs (kIdle for the non-motion menus).
TeleopMode ModeOfMenu(MenuId id) noexcept;

// A message for the user's screen; it stays until something clears it.
enum class Notice : std::uint8_t {
  kNone = 0,
  kEnterMotionMode,      // clapped outside a motion mode: enter one first (cleared on entering)
  kDisengagedByLoss,     // tracking lost too long: clap again (cleared on engaging)
  kNoGripperInJointMode, // left fist in joint mode: motion stops, the gripper cannot move
                         // (cleared when the fist opens)
};

// Stable text of a notice for overlays ("" for kNone).
const char* NoticeText(Notice n) noexcept;

// Whether an item shows as "on" under these options: a toggle that is on, the chosen
// speed or scaling, an enabled dimension, the selected joint. Real-time safe.
bool ItemActive(const MenuItem& item, const TeleopConfig& config, int selected_joint) noexcept;

// Teleoperation controller.
//
// Menu: a tap (Gestures::tap) goes to the Menu; options it sets (modulation, speed,
// scaling, dimensions, single-dimension lock, plane control, thumb gestures) change
// config() at once; entering or leaving a motion menu changes mode() and disengages,
// so leaving a motion mode stops. Joint jog taps 0..5 select the joint.
//
// Engagement: in a motion mode a clap toggles it; engaging needs tracking and a valid
// sphere and captures the origin (sphere centre and rotation, right hand pitch).
// While not engaged, or engaged but not tracking, the request is kHold. Tracking lost
// for longer than disengage_after_loss_s disengages (Notice::kDisengagedByLoss).
// "Tracking" is Gestures::tracking, once a fresh frame came, while the input is not
// stale (the input watchdog's verdict, safety/input_watchdog.h: a silent sensor must
// not keep the robot moving). One hand missing means no tracking: nothing is guessed
// from one hand.
//
// Axis mapping sensor -> robot base frame (control guide): robot X <- sensor Z,
// robot Y <- sensor X, robot Z <- sensor Y; robot rotX <- sphere roll (about sensor
// Z), rotY <- pitch (about sensor X), rotZ <- minus yaw (about sensor Y).
//
// kLinear: each robot-frame component of the sphere's displacement (m) or rotation
// (rad, wrapped) from the origin strictly beyond its dead band half-width commands
// sign * base speed * option factor * modulation on that axis, else 0. kTwist. The
// strength of an axis (for the lock and plane options) is |offset| / half-band.
//
// kJoint: sphere pitch relative to the origin strictly beyond +-joint_tilt_threshold_rad
// jogs the selected joint at +-base joint speed * joint factor * modulation; positive
// pitch (fingers up) gives positive joint velocity. kJointVelocity, joint_velocity[j].
//
// kImitation: in a cycle with a fresh frame the change of the mapped sphere pose since
// the last frame used, divided by dt (the time since the last cycle), is the raw
// velocity: translation * scaling factor * modulation, rotation * scaling factor; a
// cycle without a fresh frame has zero raw velocity. So the raw velocity integrated
// over the cycles is exactly the (scaled) pose change of the hands, whatever the frame
// and cycle rates (holding a frame's velocity for the 1 or 2 cycles it spans would turn
// sensor noise into drift when they differ, e.g. 200 Hz frames in 250 Hz cycles). It
// passes every cycle through a first-order low-pass filter (alpha = 1 - exp(-2 pi
// cutoff dt)), whose unit DC gain keeps that sum. The right fist
// is the clutch: zero twist while closed, and on opening the pose is re-referenced
// (the first frame after gives zero raw velocity) and the filter restarts from zero.
// kTwist. Strength of a component: |v| / base speed.
//
// Options on a twist (linear, imitation), in this order: neglected dimensions are 0;
// plane control (option on, thumb gestures on, left thumb shifted) zeroes the
// rotations and the weakest translation; single-dimension lock (option on, thumb
// gestures on, right thumb shifted) keeps only the strongest component. Ties go to
// the lowest dimension index.
//
// Gripper (linear, imitation): while engaged and tracking with the left fist closed,
// motion stops (kTwist with zero twist, so the safety layer brakes smoothly) and the
// right hand's pitch relative to its pitch at the origin beyond
// +gripper_tilt_threshold_rad grabs, beyond - releases (MotionRequest::gripper). In
// kJoint the left fist only stops (kHold, Notice::kNoGripperInJointMode).
//
// Modulation = sphere size / modulation_reference_m when sphere_modulation, else 1.
// A kHold request carries zero data.
class Teleop {
 public:
  // Default config, kLinear, joint 0, disengaged.
  Teleop() = default;

  // Sets options, mode and selected joint (0..5, used in kJoint), puts the menu at the
  // mode's level (kIdle: the main menu), disengages and clears notices. Throws
  // std::invalid_argument on a bad config (ValidateTeleopConfig), a bad mode or a
  // joint outside 0..5. Not real-time.
  void Configure(const TeleopConfig& config, TeleopMode mode, int joint);

  // Plugs the teach module's recorded actions into the menu (nullptr: none). Not owned.
  void SetActionCatalog(const ActionCatalog* catalog) noexcept { menu_.SetCatalog(catalog); }

  // One control cycle at time `now` (ns, the stack's clock, non-decreasing).
  // `input_stale`: the input watchdog found no fresh frame for too long this cycle;
  // it counts as tracking lost. noexcept, allocation-free: real-time safe.
  MotionRequest Update(const Gestures& g, TimeNs now, bool input_stale) noexcept;

  // Drops engagement (a new clap is needed). Real-time safe.
  void Disengage() noexcept;

  bool engaged() const { return engaged_; }
  TeleopMode mode() const { return mode_; }
  // Option factor * modulation used by the last Update's motion (imitation: scaling *
  // modulation); 0 if it held or stopped.
  double speed_scale() const { return speed_scale_; }
  int selected_joint() const { return joint_; }
  const Menu& menu() const { return menu_; }
  // What the last Update's tap asked the teach module for (kNone if nothing).
  const TeachRequest& teach_request() const { return teach_; }
  Notice notice() const { return notice_; }
  // Whether the imitation clutch (right fist) held the last Update.
  bool clutched() const { return clutched_; }
  // Origin captured by the engaging clap: sphere centre (m, sensor frame) and
  // rotation (rad); meaningful while engaged().
  const Vector3d& origin_center() const { return origin_center_; }
  const Vector3d& origin_rotation() const { return origin_rotation_; }
  // Current options (changed by the menu).
  const TeleopConfig& config() const { return config_; }

 private:
  void ApplyTap(int finger) noexcept;
  void Engage(const Gestures& g) noexcept;
  void RestartImitation() noexcept;
  MotionRequest Hold() const noexcept;
  MotionRequest Stop() const noexcept;
  MotionRequest Gripper(const Gestures& g) noexcept;
  MotionRequest Linear(const Gestures& g) noexcept;
  MotionRequest Joint(const Gestures& g) noexcept;
  MotionRequest Imitation(const Gestures& g, double dt_s) noexcept;
  void ApplyTwistOptions(const Gestures& g, const Vector6d& strength,
                         Vector6d* twist) const noexcept;
  double Modulation(const Gestures& g) const noexcept;

  TeleopConfig config_{};
  TimeNs loss_limit_ns_ = SecondsToNs(TeleopConfig{}.disengage_after_loss_s);
  TeleopMode mode_ = TeleopMode::kLinear;
  Menu menu_{MenuId::kLinear};
  int joint_ = 0;
  bool engaged_ = false;
  Vector3d origin_center_ = Vector3d::Zero();
  Vector3d origin_rotation_ = Vector3d::Zero();
  double origin_right_pitch_ = 0.0;
  bool has_fresh_ = false;
  bool has_last_now_ = false;
  TimeNs last_now_ = 0;
  bool losing_ = false;
  TimeNs lost_since_ = 0;
  double speed_scale_ = 0.0;
  Notice notice_ = Notice::kNone;
  TeachRequest teach_{};
  // imitation state
  bool has_prev_ = false;
  Vector3d prev_center_ = Vector3d::Zero();
  Vector3d prev_rotation_ = Vector3d::Zero();
  Vector6d v_raw_ = Vector6d::Zero();
  Vector6d v_filtered_ = Vector6d::Zero();
  bool clutched_ = false;
};

}  // namespace handjog::teleop
