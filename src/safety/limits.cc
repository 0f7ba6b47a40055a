#include "safety/limits.h"

#include <algorithm>
#include <cmath>

namespace handjog::safety {

double AllowedApproachSpeed(double distance, double stop, double margin, double cap,
                            double dt) noexcept {
  const double room = distance - stop;
  if (!(room > 0.0)) return 0.0;
  // linear ramp across the margin, full speed beyond it
  double v = margin > 0.0 ? cap * std::min(1.0, room / margin) : cap;
  // discrete time: never cross the stop line within the next cycle
  if (dt > 0.0) v = std::min(v, room / dt);
  return v;
}

bool LimitTowardWall(const Wall& wall, const Vector3d& p, double stop, double margin,
                     double cap, double dt, Vector3d* v) noexcept {
  const double toward = -wall.normal.dot(*v);
  if (toward <= 0.0) return false;
  const double allowed = AllowedApproachSpeed(WallDistance(wall, p), stop, margin, cap, dt);
  if (toward <= allowed) return false;
  // drop only the excess of the inward-pointing component
  *v += wall.normal * (toward - allowed);
  return true;
}

double CommonSpeedScale(const Vector6d& qd, const Vector6d& limit) noexcept {
  double scale = 1.0;
  for (int i = 0; i < kNumJoints; ++i) {
    const double a = std::abs(qd[i]);
    if (a > limit[i]) scale = std::min(scale, limit[i] / a);
  }
  return scale;
}

double LimitAcceleration(const Vector6d& qd_prev, double accel, double dt,
                         Vector6d* qd) noexcept {
  const Vector6d change = *qd - qd_prev;
  const double step = accel * dt;
  double scale = 1.0;
  for (int i = 0; i < kNumJoints; ++i) {
    const double a = std::abs(change[i]);
    if (a > step) scale = std::min(scale, step / a);
  }
  if (scale < 1.0) *qd = qd_prev + change * scale;
  return scale;
}

}  // namespace handjog::safety
