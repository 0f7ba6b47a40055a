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

struct TwinOptions {
  LinkEndpoint endpoint;
  labcomm::Version version = labcomm::Version::k2014;
  WireContract wire = WireContract::kJoint;
  bool type_bindings = false;
  double period_s = 0.004;    // control period: legacy integration step, feedback rate
  double timeout_s = 0.05;    // no command this long -> link lost; 0 never (lockstep)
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
  // Last joint_reference sequence applied (joint contract).
  std::int64_t last_sequence() const { return last_sequence_; }
  // The last command handed to the drives.
  const JointCommand& last_command() const { return last_command_; }

 private:
  void Apply(const labcomm::Value& v) noexcept;
  void Resync() noexcept;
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
};

}  // namespace handjog::backend
