#include "safety/limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

double RampedApproachSpeed(double distance, double stop, double margin, double cap,
                           double dt) noexcept {
  const double room = distance - stop;
  if (!(room > 0.0)) return 0.0;
  double v = margin > 0.0 ? cap * room / margin : room / dt;
  if (dt > 0.0) v = std::min(v, room / dt);
  return v;
}

bool ClosesOn(const SafetyConfig& c, const KeepOutBox& b,
              const kinematics::ChainFrames& frames) noexcept {
  for (const ZoneSphere& s : c.spheres)
    if (TakesHold(s, b, SphereCentre(s, frames))) return true;
  return false;
}

double BoxDistance(const Vector3d& min, const Vector3d& max, const Vector3d& p,
                   Vector3d* normal) noexcept {
  const Vector3d c = p.cwiseMax(min).cwiseMin(max);
  const Vector3d out = p - c;
  const double d = out.norm();
  if (d > 0.0) {
    *normal = out / d;
    return d;
  }
  // inside: the nearest face
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double lo = p[a] - min[a], hi = max[a] - p[a];
    if (lo < best) {
      best = lo;
      *normal = -Vector3d::Unit(a);
    }
    if (hi < best) {
      best = hi;
      *normal = Vector3d::Unit(a);
    }
  }
  return -best;
}

double SegmentDistance(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0,
                       const Vector3d& q1, Vector3d* on_p, Vector3d* on_q) noexcept {
  // minimise |p0 + s u - q0 - t v|^2 over s, t in [0, 1]
  const Vector3d u = p1 - p0, v = q1 - q0, w = p0 - q0;
  const double a = u.dot(u), b = u.dot(v), c = v.dot(v), d = u.dot(w), e = v.dot(w);
  constexpr double kTiny = 1e-12;
  double s = 0.0, t = 0.0;
  if (a <= kTiny && c <= kTiny) {
    s = t = 0.0;
  } else if (a <= kTiny) {
    t = std::clamp(e / c, 0.0, 1.0);
  } else if (c <= kTiny) {
    s = std::clamp(-d / a, 0.0, 1.0);
  } else {
    const double den = a * c - b * b;
    s = den > kTiny ? std::clamp((b * e - c * d) / den, 0.0, 1.0) : 0.0;
    t = (b * s + e) / c;
    if (t < 0.0) {
      t = 0.0;
      s = std::clamp(-d / a, 0.0, 1.0);
    } else if (t > 1.0) {
      t = 1.0;
      s = std::clamp((b - d) / a, 0.0, 1.0);
    }
  }
  *on_p = p0 + s * u;
  *on_q = q0 + t * v;
  return (*on_p - *on_q).norm();
}

bool ProjectOntoConstraints(const JointConstraint* c, int n, int passes, Vector6d* qd) noexcept {
  bool changed = false;
  for (int pass = 0; pass < passes; ++pass) {
    for (int i = 0; i < n; ++i) {
      const double gg = c[i].g.squaredNorm();
      if (gg < 1e-12) continue;
      const double deficit = -c[i].allowed - c[i].g.dot(*qd);
      if (deficit > 0.0) {
        *qd += c[i].g * (deficit / gg);
        changed = true;
      }
    }
  }
  return changed;
}

double ConstraintScale(const JointConstraint* c, int n, const Vector6d& qd) noexcept {
  double scale = 1.0;
  for (int i = 0; i < n; ++i) {
    const double approach = -c[i].g.dot(qd);
    if (approach > c[i].allowed) scale = std::min(scale, c[i].allowed / approach);
  }
  return std::max(0.0, scale);
}

}  // namespace handjog::safety
