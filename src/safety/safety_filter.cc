#include "safety/safety_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "safety/limits.h"

namespace handjog::safety {
namespace {

bool AllFinite(const Vector6d& v) noexcept { return v.allFinite(); }

}  // namespace

void SafetyFilter::Configure(const kinematics::RobotModel& model, const SafetyConfig& config,
                             double period_s) {
  if (!(period_s > 0.0)) throw std::invalid_argument("control period must be positive");
  model_ = model;
  config_ = config;
  period_s_ = period_s;
  joint_speed_limit_ = model_.max_velocity() * config_.joint_speed_scale;
  configured_ = true;
  RobotState zero;
  zero.position = Vector6d::Zero();
  Reset(zero);
}

void SafetyFilter::Reset(const RobotState& state) noexcept {
  // start inside the range even if the robot reports a pose just outside it
  q_ref_ = state.position.cwiseMax(model_.lower()).cwiseMin(model_.upper());
  gripper_ref_ = state.gripper;
  qd_prev_.setZero();
  kinematics::ComputeFrames(model_, q_ref_, &frames_);
}

void SafetyFilter::Filter(const MotionRequest& request, double softener, TimeNs now,
                          JointCommand* command, StepStatus* status) noexcept {
  Vector6d qd = Vector6d::Zero();
  kinematics::ComputeFrames(model_, q_ref_, &frames_);

  // input check: anything non-finite holds
  const bool finite = AllFinite(request.twist) && AllFinite(request.joint_velocity) &&
                      std::isfinite(softener);
  if (!finite) {
    status->Raise(SafetyCode::kHaltInvalidInput);
  } else if (request.kind == MotionKind::kHold) {
    status->Raise(SafetyCode::kHaltDisengaged);
  } else {
    const double soft = std::clamp(softener, 0.0, 1.0);
    if (soft < 1.0) status->Raise(SafetyCode::kSoftening);
    if (request.kind == MotionKind::kTwist) {
      Vector3d v = request.twist.head<3>() * soft;
      Vector3d w = request.twist.tail<3>() * soft;
      // Cartesian speed cap, direction kept
      const double vn = v.norm();
      if (vn > config_.cartesian_speed) {
        v *= config_.cartesian_speed / vn;
        status->Raise(SafetyCode::kScaledForSpeed);
      }
      const double wn = w.norm();
      if (wn > config_.angular_speed) {
        w *= config_.angular_speed / wn;
        status->Raise(SafetyCode::kScaledForSpeed);
      }
      // walls on the TCP: only the excess approach speed is removed
      const Vector3d p = frames_.tcp.translation();
      for (int pass = 0; pass < 2; ++pass) {
        for (const Wall& wall : config_.walls) {
          if (LimitTowardWall(wall, p, config_.wall_stop, config_.wall_margin,
                              config_.cartesian_speed, period_s_, &v)) {
            const bool halted = AllowedApproachSpeed(WallDistance(wall, p), config_.wall_stop,
                                                     config_.wall_margin, config_.cartesian_speed,
                                                     period_s_) == 0.0;
            status->Raise(halted ? SafetyCode::kHaltWall : SafetyCode::kScaledForWall);
          }
        }
      }
      // damped least squares, damping growing as the smallest singular value falls
      const Matrix6d jac = kinematics::JacobianFromFrames(model_, frames_);
      const double sigma = kinematics::MinSingularValue(jac);
      double lambda = 0.0;
      if (sigma < config_.singularity_sigma) {
        const double r = sigma / config_.singularity_sigma;
        lambda = config_.singularity_lambda * std::sqrt(1.0 - r * r);
        status->Raise(SafetyCode::kScaledForSingularity);
      }
      Vector6d twist;
      twist << v, w;
      qd = kinematics::DampedLeastSquares(jac, twist, lambda);
    } else {
      qd = request.joint_velocity * soft;
    }
    LimitJoints(&qd, status);
    // smooth: the change of joint velocity per cycle is bounded
    if (LimitAcceleration(qd_prev_, config_.joint_accel, period_s_, &qd) < 1.0)
      status->Raise(SafetyCode::kScaledForAcceleration);
    RecheckCartesian(&qd, status);
    if (!qd.allFinite()) {
      qd.setZero();
      status->Raise(SafetyCode::kHaltInvalidInput);
    }
  }

  // integrate to the position reference, never leaving the stop band of a limit
  const Vector6d lo = model_.lower().array() + config_.joint_stop;
  const Vector6d hi = model_.upper().array() - config_.joint_stop;
  Vector6d next = q_ref_ + qd * period_s_;
  for (int i = 0; i < kNumJoints; ++i) {
    // a reference already outside the band may only move back toward it
    const double lo_i = std::min(lo[i], q_ref_[i]);
    const double hi_i = std::max(hi[i], q_ref_[i]);
    next[i] = std::clamp(next[i], lo_i, hi_i);
  }
  qd = (next - q_ref_) / period_s_;
  // the command starts at this cycle's reference and reaches `next` after one
  // period at velocity qd: the axis computer interpolates between the two
  command->position = q_ref_;
  q_ref_ = next;
  qd_prev_ = qd;

  // gripper: grab closes, release opens, the reference holds otherwise
  if (finite && request.kind != MotionKind::kHold) {
    if (request.gripper == GripperCommand::kGrab) gripper_ref_ = 1.0;
    if (request.gripper == GripperCommand::kRelease) gripper_ref_ = 0.0;
  }

  command->velocity = qd;
  command->gripper = gripper_ref_;
  command->stamp = now;
  if (status->raised == 0) status->Raise(SafetyCode::kOk);
}

void SafetyFilter::LimitJoints(Vector6d* qd, StepStatus* status) const noexcept {
  // position limits: per joint, only the approach toward a limit is ramped down
  for (int i = 0; i < kNumJoints; ++i) {
    const double v = (*qd)[i];
    if (v == 0.0) continue;
    const double room = v > 0.0 ? model_.upper()[i] - q_ref_[i] : q_ref_[i] - model_.lower()[i];
    const double allowed = AllowedJointApproach(room, config_.joint_stop, config_.joint_margin,
                                                joint_speed_limit_[i], period_s_);
    if (std::abs(v) > allowed) {
      (*qd)[i] = std::copysign(allowed, v);
      status->Raise(allowed == 0.0 ? SafetyCode::kHaltJointLimit
                                   : SafetyCode::kScaledForJointLimit);
    }
  }
  // speed limits: one common factor keeps the direction of motion
  const double s = CommonSpeedScale(*qd, joint_speed_limit_);
  if (s < 1.0) {
    *qd *= s;
    status->Raise(SafetyCode::kScaledForSpeed);
  }
}

void SafetyFilter::RecheckCartesian(Vector6d* qd, StepStatus* status) const noexcept {
  // what the joint motion really does at the TCP, after IK and joint limits
  const Matrix6d jac = kinematics::JacobianFromFrames(model_, frames_);
  const Vector3d v = jac.topRows<3>() * *qd;
  const Vector3d p = frames_.tcp.translation();
  double scale = 1.0;
  const double vn = v.norm();
  if (vn > config_.cartesian_speed) {
    scale = config_.cartesian_speed / vn;
    status->Raise(SafetyCode::kScaledForSpeed);
  }
  const double speed_scale = scale;
  for (const Wall& wall : config_.walls) {
    const double toward = -wall.normal.dot(v) * scale;
    if (toward <= 0.0) continue;
    const double allowed = AllowedApproachSpeed(WallDistance(wall, p), config_.wall_stop,
                                                config_.wall_margin, config_.cartesian_speed,
                                                period_s_);
    if (toward > allowed) scale *= allowed / toward;
  }
  if (scale < speed_scale)
    status->Raise(scale == 0.0 ? SafetyCode::kHaltWall : SafetyCode::kScaledForWall);
  if (scale < 1.0) *qd *= scale;
}

}  // namespace handjog::safety
