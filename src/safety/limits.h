#pragma once
// Pure limit functions of the safety chain, unit-tested with exact numbers.
// All noexcept and allocation-free.

#include "core/types.h"
#include "safety/safety_config.h"

namespace handjog::safety {

// Signed distance of p from the wall (m): positive on the safe side.
inline double WallDistance(const Wall& w, const Vector3d& p) noexcept {
  return w.normal.dot(p - w.point);
}

// Largest speed (m/s, >= 0) allowed toward a wall at signed distance `distance`:
// `cap` beyond stop + margin, falling linearly to 0 at `stop`, 0 closer than that,
// and never more than reaches the stop line within one cycle `dt`.
double AllowedApproachSpeed(double distance, double stop, double margin, double cap,
                            double dt) noexcept;

// Removes from velocity v (m/s) the part of its component toward the wall that
// exceeds the allowed approach speed; motion along or away from the wall is kept.
// Returns true if v was changed.
bool LimitTowardWall(const Wall& wall, const Vector3d& p, double stop, double margin,
                     double cap, double dt, Vector3d* v) noexcept;

// Largest joint speed (rad/s, >= 0) allowed toward the nearer limit in the given
// direction: like AllowedApproachSpeed in joint space. `room` = distance (rad) to
// the limit the motion heads for.
inline double AllowedJointApproach(double room, double stop, double margin, double cap,
                                   double dt) noexcept {
  return AllowedApproachSpeed(room, stop, margin, cap, dt);
}

// Scale factor in (0, 1] bringing every |qd_i| under limit_i with one common
// factor (keeps the direction of motion).
double CommonSpeedScale(const Vector6d& qd, const Vector6d& limit) noexcept;

// Moves qd no further from qd_prev than accel * dt allows on any joint, along the
// straight line from qd_prev to qd (one common factor on the change). Returns the
// factor in [0, 1] applied to the change.
double LimitAcceleration(const Vector6d& qd_prev, double accel, double dt,
                         Vector6d* qd) noexcept;

}  // namespace handjog::safety
