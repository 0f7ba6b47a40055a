#pragma once
// SimBackend: the MuJoCo twin of the IRB 140 with its gripper, stepped in lockstep
// with the caller's clock. Each joint is driven like an industrial axis computer:
// the reference is interpolated between commands (q_ref + qd_ref * age), a stiff
// PD position loop with velocity and acceleration feed-forward and model-based
// inertia, gravity and Coriolis compensation (as ABB's dynamic model does), saturated at the actuator's torque limit (the MJCF ctrlrange).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "backend/robot_backend.h"
#include "backend/sim/mujoco_messages.h"
#include "core/types.h"

namespace handjog::backend {

// Gains of the joint drives. Zero entries are derived at load time from the
// joint-space inertia at the start pose for the given bandwidth and damping ratio.
struct DriveConfig {
  double bandwidth_hz = 10.0;   // closed-loop natural frequency of each axis
  double damping_ratio = 1.0;   // critically damped: no overshoot
  Vector6d kp = Vector6d::Zero();  // N m / rad
  Vector6d kd = Vector6d::Zero();  // N m s / rad
  // No command for this long -> the drive decelerates to standstill and holds.
  double watchdog_s = 0.012;
};

// An mjModel that deletes itself (mj_deleteModel).
struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;

// Loads an MJCF file into a model (installing handjog's MuJoCo handlers first:
// mujoco_messages.h). Throws InputError naming the file when MuJoCo cannot load it.
MjModelPtr LoadMjcf(const std::string& mjcf_path);

class SimBackend final : public RobotBackend {
 public:
  // Loads an MJCF (a cell or the robot alone) that has joints joint_1..joint_6,
  // actuators motor_1..motor_6, optionally the gripper (finger_left, actuator
  // gripper), into a model of its own. Throws InputError naming the file on any
  // problem.
  static std::unique_ptr<SimBackend> Load(const std::string& mjcf_path,
                                          const DriveConfig& drive = {});
  // A twin over a model it does not own (loaded once and shared, read-only, by
  // several twins, e.g. one per thread): only its mjData is its own. The model must
  // outlive the twin and nobody may change it meanwhile. `origin` names the model's
  // file in messages. Throws InputError as Load does.
  static std::unique_ptr<SimBackend> Share(const mjModel* model, const std::string& origin,
                                           const DriveConfig& drive = {});
  ~SimBackend() override;
  SimBackend(const SimBackend&) = delete;
  SimBackend& operator=(const SimBackend&) = delete;

  // Puts the arm at q (rad) at rest, the gripper at `gripper` (0 open .. 1 closed),
  // holds that pose as the reference, recomputes derived gains. Configure-time.
  void Reset(const Vector6d& q, double gripper = 0.0);

  // Overrides the MJCF's physics timestep (s, > 0). Configure-time. A shared model
  // is read-only: there it throws InputError unless dt_s is the model's own step.
  void SetTimestep(double dt_s);

  RobotState ReadState() noexcept override;
  void WriteCommand(const JointCommand& command) noexcept override;

  // One physics step of model timestep: drive law, then mj_step. Real-time safe.
  void Step() noexcept;
  // Recomputes what derives from the current state (mj_forward), MuJoCo's warnings
  // kept in warnings() like a step's. Real-time safe.
  void Forward() noexcept;

  const mjModel* model() const { return model_; }
  // True when the model is shared (Share), not the twin's own (Load).
  bool shares_model() const { return owned_model_ == nullptr; }
  const mjData* data() const { return data_; }
  mjData* mutable_data() { return data_; }
  TimeNs time() const { return time_; }
  TimeNs timestep() const { return timestep_; }
  const DriveConfig& drive() const { return drive_; }
  // Physics-level ids, resolved at load time.
  int tcp_site() const { return tcp_site_; }
  // True for a geom that belongs to the robot or its gripper.
  bool IsRobotGeom(int geom) const;
  // Number of the model's warnings raised so far (all kinds).
  int warning_count() const;
  // What MuJoCo said, first of each kind, while this twin reset or stepped (cleared
  // by Reset).
  const MujocoWarnings& warnings() const { return warnings_; }

 private:
  SimBackend() = default;
  // resolves the ids and makes the data, for Load and Share
  void Init(const std::string& origin, const DriveConfig& drive);
  void DeriveGains();

  MjModelPtr owned_model_;          // null when the model is shared
  const mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  DriveConfig drive_;
  std::array<int, kNumJoints> qpos_adr_{};
  std::array<int, kNumJoints> dof_adr_{};
  std::array<int, kNumJoints> motor_{};
  std::array<double, kNumJoints> torque_limit_{};
  int gripper_actuator_ = -1;
  int finger_qpos_ = -1;
  double finger_open_ = 0.04;
  int tcp_site_ = -1;
  int robot_root_body_ = -1;
  JointCommand command_{};
  Vector6d accel_ff_ = Vector6d::Zero();   // rad/s^2 implied by the last two commands
  std::vector<mjtNum> accel_full_;         // nv scratch for mj_mulM
  std::vector<mjtNum> torque_full_;
  TimeNs command_time_ = 0;
  bool has_command_ = false;
  TimeNs time_ = 0;
  TimeNs timestep_ = 0;
  MujocoWarnings warnings_;
};

}  // namespace handjog::backend
