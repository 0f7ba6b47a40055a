#include "backend/sim/sim_backend.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"

namespace handjog::backend {
namespace {

// how long a stale command's reference velocity takes to ramp down to zero
constexpr double kWatchdogRampS = 0.1;

int RequireId(const mjModel* m, mjtObj type, const std::string& name, const std::string& file) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(file, 0, "model has no " + std::string(type == mjOBJ_JOINT ? "joint" : type == mjOBJ_ACTUATOR ? "actuator" : type == mjOBJ_SITE ? "site" : "body") + " named '" + name + "'");
  return id;
}

}  // namespace

MjModelPtr LoadMjcf(const std::string& mjcf_path) {
  InstallMujocoHandlers();
  char error[1024] = "";
  MjModelPtr m(mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error)));
  if (!m) throw InputError(mjcf_path, 0, std::string("cannot load MJCF: ") + error);
  return m;
}

std::unique_ptr<SimBackend> SimBackend::Load(const std::string& mjcf_path,
                                             const DriveConfig& drive) {
  std::unique_ptr<SimBackend> b(new SimBackend());
  b->owned_model_ = LoadMjcf(mjcf_path);
  b->model_ = b->owned_model_.get();
  b->Init(mjcf_path, drive);
  return b;
}

std::unique_ptr<SimBackend> SimBackend::Share(const mjModel* model, const std::string& origin,
                                              const DriveConfig& drive) {
  if (!model) throw InputError(origin, 0, "no model to share");
  std::unique_ptr<SimBackend> b(new SimBackend());
  b->model_ = model;
  b->Init(origin, drive);
  return b;
}

void SimBackend::Init(const std::string& origin, const DriveConfig& drive) {
  InstallMujocoHandlers();
  data_ = mj_makeData(model_);
  if (!data_) throw InputError(origin, 0, "cannot allocate the MuJoCo data");
  drive_ = drive;
  const mjModel* m = model_;
  for (int i = 0; i < kNumJoints; ++i) {
    const std::string n = std::to_string(i + 1);
    const int j = RequireId(m, mjOBJ_JOINT, "joint_" + n, origin);
    if (m->jnt_type[j] != mjJNT_HINGE) throw InputError(origin, 0, "joint_" + n + " is not a hinge");
    qpos_adr_[i] = m->jnt_qposadr[j];
    dof_adr_[i] = m->jnt_dofadr[j];
    const int a = RequireId(m, mjOBJ_ACTUATOR, "motor_" + n, origin);
    motor_[i] = a;
    torque_limit_[i] = m->actuator_ctrllimited[a] ? m->actuator_ctrlrange[2 * a + 1] : 1e9;
  }
  tcp_site_ = RequireId(m, mjOBJ_SITE, "tcp", origin);
  robot_root_body_ = RequireId(m, mjOBJ_BODY, "base_link", origin);
  gripper_actuator_ = mj_name2id(m, mjOBJ_ACTUATOR, "gripper");
  const int finger = mj_name2id(m, mjOBJ_JOINT, "finger_left");
  if (finger >= 0) {
    finger_qpos_ = m->jnt_qposadr[finger];
    if (m->jnt_limited[finger]) finger_open_ = m->jnt_range[2 * finger + 1];
  }
  accel_full_.assign(m->nv, 0.0);
  torque_full_.assign(m->nv, 0.0);
  timestep_ = SecondsToNs(m->opt.timestep);
  if (timestep_ <= 0) throw InputError(origin, 0, "timestep must be positive");
  Reset(Vector6d::Zero());
}

SimBackend::~SimBackend() {
  if (data_) mj_deleteData(data_);
}

void SimBackend::Reset(const Vector6d& q, double gripper) {
  // MuJoCo forgets its warnings on reset, and so do we
  warnings_.Clear();
  const WarningCapture capture(&warnings_);
  mj_resetData(model_, data_);
  for (int i = 0; i < kNumJoints; ++i) data_->qpos[qpos_adr_[i]] = q[i];
  if (finger_qpos_ >= 0) {
    const double opening = finger_open_ * (1.0 - std::clamp(gripper, 0.0, 1.0));
    data_->qpos[finger_qpos_] = opening;
    const int right = mj_name2id(model_, mjOBJ_JOINT, "finger_right");
    if (right >= 0) data_->qpos[model_->jnt_qposadr[right]] = opening;
  }
  mj_forward(model_, data_);
  command_ = JointCommand{};
  command_.position = q;
  command_.gripper = gripper;
  command_time_ = 0;
  has_command_ = true;
  accel_ff_.setZero();
  time_ = 0;
  DeriveGains();
}

void SimBackend::DeriveGains() {
  // gains from the joint-space inertia diagonal at the current pose
  const double wn = 2.0 * M_PI * drive_.bandwidth_hz;
  for (int i = 0; i < kNumJoints; ++i) {
    const int dof = dof_adr_[i];
    const double inertia = data_->qM[model_->dof_Madr[dof]];
    if (drive_.kp[i] <= 0.0) drive_.kp[i] = inertia * wn * wn;
    if (drive_.kd[i] <= 0.0) drive_.kd[i] = 2.0 * drive_.damping_ratio * wn * inertia;
  }
}

void SimBackend::SetTimestep(double dt_s) {
  if (!(dt_s > 0.0)) throw InputError("physics timestep must be positive");
  if (!owned_model_) {
    if (dt_s == model_->opt.timestep) return;
    throw InputError("physics timestep " + std::to_string(dt_s) +
                     " s: the twin shares its model (read-only), whose step is " +
                     std::to_string(model_->opt.timestep) + " s");
  }
  owned_model_->opt.timestep = dt_s;
  timestep_ = SecondsToNs(dt_s);
}

RobotState SimBackend::ReadState() noexcept {
  RobotState s;
  for (int i = 0; i < kNumJoints; ++i) {
    s.position[i] = data_->qpos[qpos_adr_[i]];
    s.velocity[i] = data_->qvel[dof_adr_[i]];
  }
  s.gripper = finger_qpos_ >= 0 ? 1.0 - data_->qpos[finger_qpos_] / finger_open_ : 0.0;
  s.stamp = time_;
  s.valid = true;
  return s;
}

void SimBackend::WriteCommand(const JointCommand& command) noexcept {
  // the acceleration the reference implies, for the inertia feed-forward
  const double dt = NsToSeconds(time_ - command_time_);
  if (has_command_ && dt > 0.0)
    accel_ff_ = (command.velocity - command_.velocity) / dt;
  else
    accel_ff_.setZero();
  command_ = command;
  command_time_ = time_;
  has_command_ = true;
}

void SimBackend::Step() noexcept {
  // what MuJoCo warns about during this step is this twin's
  const WarningCapture capture(&warnings_);
  // positions and velocities first, so the bias forces are those of this state
  mj_step1(model_, data_);
  // interpolate the reference like an axis computer; past the watchdog the
  // reference velocity ramps to zero and the axis holds where it got to
  const double age = NsToSeconds(time_ - command_time_);
  double vel_scale = 1.0;
  double move_time = age;
  if (age > drive_.watchdog_s) {
    const double over = age - drive_.watchdog_s;
    vel_scale = std::max(0.0, 1.0 - over / kWatchdogRampS);
    // position reached while ramping: integral of the linearly falling velocity
    const double ramp = std::min(over, kWatchdogRampS);
    move_time = drive_.watchdog_s + ramp - 0.5 * ramp * ramp / kWatchdogRampS;
  }
  // inertia feed-forward M(q) * qdd_ref over the arm's joints
  std::fill(accel_full_.begin(), accel_full_.end(), 0.0);
  if (vel_scale == 1.0)
    for (int i = 0; i < kNumJoints; ++i) accel_full_[dof_adr_[i]] = accel_ff_[i];
  mj_mulM(model_, data_, torque_full_.data(), accel_full_.data());
  for (int i = 0; i < kNumJoints; ++i) {
    const double q_ref = command_.position[i] + command_.velocity[i] * move_time;
    const double qd_ref = command_.velocity[i] * vel_scale;
    const double q = data_->qpos[qpos_adr_[i]];
    const double qd = data_->qvel[dof_adr_[i]];
    // PD with velocity feed-forward plus gravity / Coriolis compensation
    double tau = drive_.kp[i] * (q_ref - q) + drive_.kd[i] * (qd_ref - qd) +
                 data_->qfrc_bias[dof_adr_[i]] + torque_full_[dof_adr_[i]];
    tau = std::clamp(tau, -torque_limit_[i], torque_limit_[i]);
    data_->ctrl[motor_[i]] = tau;
  }
  if (gripper_actuator_ >= 0)
    data_->ctrl[gripper_actuator_] = finger_open_ * (1.0 - std::clamp(command_.gripper, 0.0, 1.0));
  mj_step2(model_, data_);
  time_ += timestep_;
}

bool SimBackend::IsRobotGeom(int geom) const {
  // a geom is the robot's if its body descends from base_link
  int body = model_->geom_bodyid[geom];
  while (body > 0) {
    if (body == robot_root_body_) return true;
    body = model_->body_parentid[body];
  }
  return body == robot_root_body_;
}

void SimBackend::Forward() noexcept {
  const WarningCapture capture(&warnings_);
  mj_forward(model_, data_);
}

int SimBackend::warning_count() const {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += data_->warning[i].number;
  return n;
}

}  // namespace handjog::backend
