#include "safety/safety_filter.h"

#include <algorithm>
#include <cmath>

namespace handjog::safety {

void SafetyFilter::Configure(const kinematics::RobotModel& model, const SafetyConfig& config,
                             double period_s) {
  model_ = MakeFilterModel(model, config, period_s);
  scratch_.constraints.Reserve(model_.constraint_capacity);
  configured_ = true;
  RobotState zero;
  zero.position = Vector6d::Zero();
  Reset(zero);
}

void SafetyFilter::Reset(const RobotState& state) noexcept {
  ResetState(model_, state, &state_, &scratch_);
}

void SafetyFilter::Filter(const MotionRequest& request, double softener, TimeNs now,
                          JointCommand* command, StepStatus* status) noexcept {
  ++state_.cycle;
  PrepareCycle(model_, state_, &scratch_);
  Vector6d qd = Vector6d::Zero();
  // input check: anything non-finite holds
  const bool finite = request.twist.allFinite() && request.joint_velocity.allFinite() &&
                      std::isfinite(softener);
  if (!finite || request.kind == MotionKind::kHold) {
    status->Raise(finite ? SafetyCode::kHold : SafetyCode::kHaltInvalidInput);
    ControlledStop(model_, state_, scratch_, &qd, status);
  } else {
    const double soft = std::clamp(softener, 0.0, 1.0);
    if (soft < 1.0) status->Raise(SafetyCode::kSoftening);
    if (request.kind == MotionKind::kTwist) {
      const Vector6d twist = CapTwist(model_, scratch_, request.twist * soft, status);
      // damped least squares, damping growing as the smallest singular value falls
      // (the eigenvalue route: within ~1e-8 of the SVD, far below the 0.04 onset)
      // (the eigenvalues only near a singularity: far from one, a Cholesky proves
      // every singular value above the onset, where the damping is 0)
      // (the damping and the factorisation depend on the Jacobian alone: a cycle
      // that kept its build, and so its Jacobian, keeps both)
      if (!scratch_.dls.FactoredFor(scratch_.jac)) {
        const double onset = model_.config.singularity_sigma;
        scratch_.dls.Factor(scratch_.jac,
                            Damping(kinematics::SingularValuesAbove(scratch_.jac, onset)
                                        ? onset
                                        : kinematics::MinSingularValueFast(scratch_.jac)));
      }
      const double lambda = scratch_.dls.lambda();
      scratch_.lambda = lambda;
      if (lambda > 0.0) status->Raise(SafetyCode::kScaledForSingularity);
      qd = scratch_.dls.Solve(twist);
      CrossSingularities(model_, &state_, scratch_.jac, twist, lambda, &qd, status);
      ProjectZones(model_, state_, scratch_, lambda, &qd, status);
    } else {
      qd = request.joint_velocity * soft;
    }
    LimitJointSpeeds(model_, &qd, status);
    LimitJointPositions(model_, state_, &qd, status);
    // smooth: the change of joint velocity per cycle is bounded
    LimitJointAcceleration(model_, state_, &qd, status);
    // the joint limits again: the common factor of the acceleration stage may have
    // slowed a braking joint less than it must (safety wins over smoothness)
    LimitJointPositions(model_, state_, &qd, status);
    RecheckCartesian(model_, state_, scratch_, &qd, status);
    if (!qd.allFinite()) {
      qd.setZero();
      status->Raise(SafetyCode::kHaltInvalidInput);
    }
  }
  Integrate(model_, &state_, &qd, command);
  // gripper: grab closes, release opens, the reference holds otherwise
  if (finite && request.kind != MotionKind::kHold) UpdateGripper(model_, request, scratch_, &state_);
  command->gripper = state_.gripper_ref;
  command->stamp = now;
  if (status->raised == 0) status->Raise(SafetyCode::kOk);
}

}  // namespace handjog::safety
