// Planned motion (trajectory.h): the planning limits, the quintic joint blend that
// keeps them, and time scaling of a recorded action.

#include "teach/trajectory.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/errors.h"
#include "kinematics/kinematics.h"

namespace handjog::teach {

MotionLimits PlanningLimits(const kinematics::RobotModel& model,
                            const safety::SafetyConfig& safety, double fraction) {
  MotionLimits m;
  m.joint_speed = model.max_velocity() * (safety.joint_speed_scale * fraction);
  m.joint_accel = safety.joint_accel * fraction;
  m.tcp_speed = safety.cartesian_speed * fraction;
  return m;
}

namespace {

// quintic minimum-jerk profile s(u), u in [0, 1]
double Quintic(double u) { return u * u * u * (10.0 + u * (-15.0 + 6.0 * u)); }

std::vector<ActionSample> SampleBlend(const Vector6d& q0, const Vector6d& q1, double gripper,
                                      long steps, double period_s) {
  std::vector<ActionSample> out(static_cast<std::size_t>(steps) + 1);
  for (long k = 0; k <= steps; ++k) {
    ActionSample& s = out[static_cast<std::size_t>(k)];
    s.t = static_cast<double>(k) * period_s;
    s.q = q0 + (q1 - q0) * Quintic(static_cast<double>(k) / static_cast<double>(steps));
    s.gripper = gripper;
  }
  // velocity consistent with the samples: what the filter's integration will command
  for (long k = 0; k < steps; ++k)
    out[static_cast<std::size_t>(k)].qd =
        (out[static_cast<std::size_t>(k) + 1].q - out[static_cast<std::size_t>(k)].q) / period_s;
  out.back().qd.setZero();
  return out;
}

double MaxTcpSpeed(const kinematics::RobotModel& model, const std::vector<ActionSample>& s,
                   double period_s) {
  double vmax = 0.0;
  Vector3d prev = kinematics::TcpPose(model, s.front().q).translation();
  for (std::size_t k = 1; k < s.size(); ++k) {
    const Vector3d p = kinematics::TcpPose(model, s[k].q).translation();
    vmax = std::max(vmax, (p - prev).norm() / period_s);
    prev = p;
  }
  return vmax;
}

}  // namespace

std::vector<ActionSample> JointBlend(const kinematics::RobotModel& model, const Vector6d& q0,
                                     const Vector6d& q1, double gripper,
                                     const MotionLimits& limits, double period_s) {
  if (!q0.allFinite() || !q1.allFinite())
    throw InputError("a joint blend to or from a pose that is not finite");
  const Vector6d dq = (q1 - q0).cwiseAbs();
  if (dq.maxCoeff() < 1e-9) {
    ActionSample s;
    s.q = q1;
    s.gripper = gripper;
    return {s};
  }
  // quintic peaks: speed 1.875 d / T, acceleration 5.7735 d / T^2
  double t = 0.0;
  for (int j = 0; j < kNumJoints; ++j) {
    if (limits.joint_speed[j] > 0.0) t = std::max(t, 1.875 * dq[j] / limits.joint_speed[j]);
    if (limits.joint_accel > 0.0) t = std::max(t, std::sqrt(5.7735 * dq[j] / limits.joint_accel));
  }
  // a blend over the cap of one action is not planned: it could not be stored, and its sample count would not fit in memory
  auto check = [&](double seconds) {
    if (!(seconds <= kMaxActionSeconds))
      throw InputError("a joint blend of " + std::to_string(seconds) +
                       " s would be over the cap of one action (" + ActionCapText() + ")");
  };
  check(t);
  long steps = std::max(1L, static_cast<long>(std::ceil(t / period_s)));
  std::vector<ActionSample> out = SampleBlend(q0, q1, gripper, steps, period_s);
  // stretch until the TCP speed (by FK of the samples) is within the cap
  if (limits.tcp_speed > 0.0) {
    for (int iter = 0; iter < 20; ++iter) {
      const double v = MaxTcpSpeed(model, out, period_s);
      if (v <= limits.tcp_speed) break;
      const double stretched = std::ceil(static_cast<double>(steps) * v / limits.tcp_speed * 1.02);
      check(stretched * period_s);
      steps = static_cast<long>(stretched);
      out = SampleBlend(q0, q1, gripper, steps, period_s);
    }
  }
  return out;
}

Action TimeScaled(const Action& action, double scale) {
  if (!(scale > 0.0 && scale <= 4.0))
    throw InputError("--scale must be in (0, 4], got " + std::to_string(scale));
  Action out = action;
  if (action.samples.size() < 2 || scale == 1.0) return out;
  const double period = action.period_s;
  const double duration = action.duration_s() / scale;
  const std::size_t n = static_cast<std::size_t>(std::floor(duration / period + 1e-9)) + 1;
  out.samples.assign(n, ActionSample{});
  const std::size_t last = action.samples.size() - 1;
  for (std::size_t k = 0; k < n; ++k) {
    // the source instant of this sample, as a fractional index
    const double src = std::min(static_cast<double>(k) * scale, static_cast<double>(last));
    const std::size_t i = std::min(static_cast<std::size_t>(src), last);
    const std::size_t i1 = std::min(i + 1, last);
    const double f = src - static_cast<double>(i);
    ActionSample& s = out.samples[k];
    s.t = static_cast<double>(k) * period;
    s.q = action.samples[i].q * (1.0 - f) + action.samples[i1].q * f;
    s.gripper = action.samples[i].gripper;
  }
  // the last sample lands on the source's last pose
  out.samples.back().q = action.samples.back().q;
  for (std::size_t k = 0; k + 1 < n; ++k)
    out.samples[k].qd = (out.samples[k + 1].q - out.samples[k].q) / period;
  out.samples.back().qd = action.samples.back().qd * scale;
  return out;
}

}  // namespace handjog::teach
