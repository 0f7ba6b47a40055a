#include "gesture/sphere.h"

#include <cmath>
#include <numbers>

namespace handjog::gesture {
namespace {

// below this both atan2 arguments count as zero: the angle is undefined
constexpr double kDegenerate = 1e-12;

double SafeAtan2(double y, double x) {
  if (std::abs(y) < kDegenerate && std::abs(x) < kDegenerate) return 0.0;
  return std::atan2(y, x);
}

}  // namespace

Vector3d HandAngles(const Hand& hand) noexcept {
  const Vector3d& d = hand.direction;
  const Vector3d& n = hand.palm_normal;
  return Vector3d(SafeAtan2(d.y(), -d.z()), SafeAtan2(-d.x(), -d.z()),
                  SafeAtan2(n.x(), -n.y()));
}

double MeanAngle(double a, double b) noexcept {
  constexpr double kPi = std::numbers::pi;
  // bring b onto the short arc from a, average, wrap back into (-pi, pi]
  if (b - a > kPi) b -= 2.0 * kPi;
  if (b - a < -kPi) b += 2.0 * kPi;
  double m = 0.5 * (a + b);
  if (m <= -kPi) m += 2.0 * kPi;
  if (m > kPi) m -= 2.0 * kPi;
  return m;
}

Sphere ComputeSphere(const HandFrame& frame) noexcept {
  if (!frame.both_present()) return Sphere{};
  return SphereFromAngles(frame, HandAngles(frame.left()), HandAngles(frame.right()));
}

Sphere SphereFromAngles(const HandFrame& frame, const Vector3d& left_angles,
                        const Vector3d& right_angles) noexcept {
  Sphere s;
  if (!frame.both_present()) return s;
  const Hand& l = frame.left();
  const Hand& r = frame.right();
  s.valid = true;
  s.center = 0.5 * (l.palm_position + r.palm_position);
  s.size = (l.palm_position - r.palm_position).norm();
  // mean of the two hands' angles, axis by axis
  for (int i = 0; i < 3; ++i) s.rotation[i] = MeanAngle(left_angles[i], right_angles[i]);
  return s;
}

}  // namespace handjog::gesture
