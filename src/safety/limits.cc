#include "safety/limits.h"

#include <algorithm>
#include <array>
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
  if (!b.graspable) return false;
  for (const Shape& s : c.shapes) {
    if (s.grip != GripRole::kBetween) continue;
    PlacedShape p;
    PlaceShape(s, LinkFrame(frames, s.link), &p);
    if (ShapeAabb(p, b.min, b.max).distance < 0.0) return true;
  }
  return false;
}

ZoneReach MeasureReach(const SafetyConfig& c, const kinematics::ChainFrames& frames,
                       bool gripper_open, const bool* holding) noexcept {
  ZoneReach r;
  r.zone = r.self = std::numeric_limits<double>::infinity();
  std::array<PlacedShape, kMaxShapes> placed;
  const std::size_t n = std::min(c.shapes.size(), kMaxShapes);
  for (std::size_t k = 0; k < n; ++k)
    PlaceShape(c.shapes[k], LinkFrame(frames, c.shapes[k].link), &placed[k]);
  for (std::size_t k = 0; k < n; ++k) {
    const Shape& s = c.shapes[k];
    if (s.zones) {
      for (std::size_t w = 0; w < c.walls.size(); ++w) {
        const double d = ShapePlane(placed[k], c.walls[w].point, c.walls[w].normal).distance;
        if (d < r.zone) {
          r.zone = d;
          r.zone_shape = static_cast<int>(k);
          r.wall = static_cast<int>(w);
          r.box = -1;
        }
      }
      for (std::size_t b = 0; b < c.boxes.size(); ++b) {
        if (ExemptFromBox(s, c.boxes[b], gripper_open, holding[b])) continue;
        const double d = ShapeAabb(placed[k], c.boxes[b].min, c.boxes[b].max).distance;
        if (d < r.zone) {
          r.zone = d;
          r.zone_shape = static_cast<int>(k);
          r.box = static_cast<int>(b);
          r.wall = -1;
        }
      }
    }
    for (std::size_t m = k + 1; m < n; ++m) {
      if (std::abs(c.shapes[m].link - s.link) < 2) continue;
      const double d = ShapeShape(placed[k], placed[m]).distance;
      if (d < r.self) {
        r.self = d;
        r.self_a = static_cast<int>(k);
        r.self_b = static_cast<int>(m);
      }
    }
  }
  return r;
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
