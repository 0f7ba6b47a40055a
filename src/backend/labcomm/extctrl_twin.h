#pragma once
// ExtctrlTwin: the robot side of the LabComm link in front of the MuJoCo twin,
// what `handjog extctrl-sim` runs and what a `backend: labcomm` scenario starts
// in-process. It decodes the command samples, integrates them (legacy: joint
// velocity or TCP twist, turned into joint velocities with the twin's own MuJoCo
// Jacobian, integrated once per control period like the original ExtCtrl) or
// tracks them (joint contract: the reference is passed to the drives unchanged),
// steps MuJoCo and sends back extctrl2leap / joint_state.
//
// Its watchdog is the drives': no command for DriveConfig::watchdog_s (3 control
// cycles by default) and the twin decelerates to standstill and holds. A new
// connection restarts the integration from the measured pose.
//
// It supervises the references as a robot controller does: a reference that is not
// finite, that puts a joint outside its range (the MJCF's), or that implies a joint
// speed above the joint's limit (TwinOptions::max_speed, times step_tolerance: the
// step from the last accepted reference over one period, or the velocity it carries)
// is refused. The twin then holds the last accepted reference (at standstill),
// counts the refusal by reason and goes on with the next sane reference. The wire
// has no status field the controller reads: joint_state.sequence stays at the last
// applied reference's sequence, and the counts are exposed here (refused()).

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <mujoco/mujoco.h>

#include "backend/labcomm/labcomm_peer.h"
#include "backend/labcomm/link_backend.h"
#include "backend/sim/sim_backend.h"
#include "labcomm/samples.h"

namespace handjog::backend {

// Why a reference was refused.
enum class Refusal : std::uint8_t { kNonFinite, kOutOfRange, kTooFast, kCount };
inline constexpr int kNumRefusals = static_cast<int>(Refusal::kCount);
// "non_finite", "out_of_range", "too_fast"
const char* RefusalName(Refusal r);

// The IRB 140's top joint speeds (rad/s; robot-irb140 facts: 250, 250, 260, 360,
// 360, 450 deg/s, as models/irb140.urdf).
Vector6d Irb140MaxJointSpeed();

struct TwinOptions {
  LinkEndpoint endpoint;
  labcomm::Version version = labcomm::Version::k2014;
  WireContract wire = WireContract::kJoint;
  bool type_bindings = false;
  double period_s = 0.004;    // control period: legacy integration step, feedback rate
  double timeout_s = 0.05;    // no command this long -> link lost; 0 never (lockstep)
  // the supervision of the references: top joint speeds (rad/s) and the factor a
  // reference may exceed them by (2: one reference merged with the next, at full
  // speed, still passes; a step of 10x the limit never does)
  Vector6d max_speed = Irb140MaxJointSpeed();
  double speed_tolerance = 2.0;
};

class ExtctrlTwin {
 public:
  // `sim` must be reset and outlive the twin. Opens the endpoint (InputError).
  ExtctrlTwin(SimBackend& sim, const TwinOptions& options);
  ~ExtctrlTwin();
  ExtctrlTwin(const ExtctrlTwin&) = delete;
  ExtctrlTwin& operator=(const ExtctrlTwin&) = delete;

  // Non-blocking: applies every command received so far. Returns how many.
  int Poll() noexcept;
  // Lockstep: blocks up to timeout_s for one command and applies it.
  bool ReceiveCommand(double timeout_s) noexcept;
  // Sends the twin's measured state (when connected).
  void SendState() noexcept;

  // The live robot side: steps physics paced by the wall clock, applies commands
  // as they come, sends feedback every period, logs link events to `log`, until
  // `stop` becomes true. Returns the number of connections served.
  int Run(const std::atomic<bool>& stop, std::FILE* log);

  LinkState state() const { return peer_.state(); }
  std::uint16_t port() const { return peer_.port(); }
  LabcommPeer& peer() { return peer_; }
  // Commands applied so far (readable from another thread).
  std::int64_t commands() const { return commands_.load(std::memory_order_relaxed); }
  // References refused so far, by reason and in total (readable from another thread).
  std::int64_t refused(Refusal r) const {
    return refused_[static_cast<int>(r)].load(std::memory_order_relaxed);
  }
  std::int64_t refused() const;
  // True while the last reference received was refused (the twin holds).
  bool holding() const { return holding_; }
  // What the last refusal was ("joint 1 at 1e+300 rad is outside its range -3.142..3.142").
  const char* last_refusal() const { return last_refusal_; }
  // Last joint_reference sequence applied (joint contract).
  std::int64_t last_sequence() const { return last_sequence_; }
  // The last command handed to the drives.
  const JointCommand& last_command() const { return last_command_; }

 private:
  void Apply(const labcomm::Value& v) noexcept;
  void Resync() noexcept;
  // Checks a reference (position, velocity) against the ranges and speed limits;
  // false (and last_refusal_) when it must be refused.
  bool Supervise(const Vector6d& position, const Vector6d& velocity, bool finite, Refusal* why) noexcept;
  // Counts a refusal and holds the last accepted reference at standstill.
  void Refuse(Refusal why) noexcept;
  Vector6d JointVelocityOfTwist(const Vector6d& twist) noexcept;

  SimBackend& sim_;
  TwinOptions options_;
  LabcommPeer peer_;
  mjData* kin_ = nullptr;                // scratch for the Jacobian at the reference
  std::vector<mjtNum> jacp_, jacr_;
  int qpos_adr_[kNumJoints] = {};
  int dof_adr_[kNumJoints] = {};
  int connection_ = 0;
  Vector6d q_ref_ = Vector6d::Zero();    // legacy: the integrated reference
  double gripper_ref_ = 0.0;
  std::atomic<std::int64_t> commands_{0};
  std::int64_t last_sequence_ = 0;
  labcomm::LegacySample legacy_{};
  labcomm::JointSample joint_{};
  JointCommand last_command_{};
  // the supervision: MJCF ranges (limited joints), the last accepted reference
  double lower_[kNumJoints] = {};
  double upper_[kNumJoints] = {};
  bool limited_[kNumJoints] = {};
  Vector6d accepted_ = Vector6d::Zero();
  std::atomic<std::int64_t> refused_[kNumRefusals] = {};
  bool holding_ = false;
  char last_refusal_[160] = "";
};

}  // namespace handjog::backend
