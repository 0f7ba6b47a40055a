#pragma once
// The jog modes of teleoperation (control guide, "Linear commandment",
// "Joint-by-joint jogging", "Hands surveillance", "Gripper"): one cycle's Gestures in,
// one MotionRequest out, before any safety limit.

#include <cstdint>

#include "core/gestures.h"
#include "core/motion.h"
#include "core/types.h"
#include "teleop/teleop_config.h"

namespace handjog::teleop {

// Which motion mode is running. The menu state machine will choose it; room is left
// for imitation and teaching.
enum class TeleopMode : std::uint8_t { kLinear = 0, kJoint };

// Jog-mode controller. Engagement: a clap toggles it; engaging needs tracking and a
// valid sphere and captures the origin (sphere centre and rotation). While not
// engaged, or engaged but not tracking, or engaged with the left hand a fist (the
// gripper-stop rule; engagement is kept), the request is kHold. Tracking lost for
// longer than disengage_after_loss_s disengages. "Tracking" is Gestures::tracking
// and a fresh frame within stale_frame_timeout_s.
//
// Axis mapping sensor -> robot base frame (control guide): robot X <- sensor Z,
// robot Y <- sensor X, robot Z <- sensor Y; robot rotX <- sphere roll (about sensor
// Z), rotY <- pitch (about sensor X), rotZ <- minus yaw (about sensor Y).
//
// kLinear: each robot-frame component of the sphere's displacement (translation, m)
// or rotation (rad, wrapped to (-pi, pi]) from the origin that is strictly beyond its
// dead band half-width commands sign * base speed * option factor * modulation on
// that axis, else 0; several axes may move at once; disabled dimensions are 0.
// Request kTwist, legacy_data[0..5] = twist, legacy_jogbyjoint = 0.
//
// kJoint: sphere pitch relative to the origin strictly beyond +-joint_tilt_threshold_rad
// jogs the selected joint at +-base joint speed * joint factor * modulation; positive
// pitch (fingers tilted up) gives positive joint velocity. Request kJointVelocity,
// legacy_data[j] = that velocity, legacy_jogbyjoint = j + 1.
//
// Modulation = sphere size / modulation_reference_m when sphere_modulation, else 1.
// A kHold request carries zero data and the mode's legacy_jogbyjoint (0 or j + 1).
class Teleop {
 public:
  // Default config, kLinear, joint 0, disengaged.
  Teleop() = default;

  // Sets options, mode and selected joint (0..5, used in kJoint), and disengages:
  // entering or leaving a mode stops motion. Throws std::invalid_argument on a bad
  // config (ValidateTeleopConfig) or a joint outside 0..5. Not real-time.
  void Configure(const TeleopConfig& config, TeleopMode mode, int joint);

  // One control cycle at time `now` (ns, the stack's clock, non-decreasing).
  // noexcept, allocation-free: real-time safe.
  MotionRequest Update(const Gestures& g, TimeNs now) noexcept;

  // Drops engagement (a new clap is needed). Real-time safe.
  void Disengage() noexcept;

  bool engaged() const { return engaged_; }
  TeleopMode mode() const { return mode_; }
  // Option factor * modulation used by the last Update's motion; 0 if it held.
  double speed_scale() const { return speed_scale_; }
  int selected_joint() const { return joint_; }
  // Origin captured by the engaging clap: sphere centre (m, sensor frame) and
  // rotation (rad); meaningful while engaged().
  const Vector3d& origin_center() const { return origin_center_; }
  const Vector3d& origin_rotation() const { return origin_rotation_; }
  const TeleopConfig& config() const { return config_; }

 private:
  MotionRequest Hold() const noexcept;
  MotionRequest Linear(const Gestures& g) noexcept;
  MotionRequest Joint(const Gestures& g) noexcept;
  double Modulation(const Gestures& g) const noexcept;

  TeleopConfig config_{};
  TimeNs loss_limit_ns_ = SecondsToNs(TeleopConfig{}.disengage_after_loss_s);
  TimeNs stale_ns_ = SecondsToNs(TeleopConfig{}.stale_frame_timeout_s);
  TeleopMode mode_ = TeleopMode::kLinear;
  int joint_ = 0;
  bool engaged_ = false;
  Vector3d origin_center_ = Vector3d::Zero();
  Vector3d origin_rotation_ = Vector3d::Zero();
  bool has_fresh_ = false;
  TimeNs last_fresh_ = 0;
  bool losing_ = false;
  TimeNs lost_since_ = 0;
  double speed_scale_ = 0.0;
};

}  // namespace handjog::teleop
