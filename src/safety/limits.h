#pragma once
// Pure limit functions of the safety chain, unit-tested with exact numbers.
// All noexcept and allocation-free.

#include "core/types.h"
#include "kinematics/kinematics.h"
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

// Largest approach speed (>= 0) toward an obstacle at clearance `distance` for the
// joint-space constraints (zone spheres, self-collision): 0 at or inside `stop`, then
// growing linearly by cap / margin per metre of room (so `cap` at the band's edge),
// and never more than reaches `stop` within one cycle `dt`.
double RampedApproachSpeed(double distance, double stop, double margin, double cap,
                           double dt) noexcept;

// The centre of zone sphere s in the base frame at the chain pose `frames`.
inline Vector3d SphereCentre(const ZoneSphere& s, const kinematics::ChainFrames& frames) noexcept {
  return (s.link < 0 ? Isometry3d::Identity() : frames.joint[s.link]) * s.center;
}

// Whether a gripper closing at the pose `frames` takes hold of the object of box b:
// TakesHold for one of the config's spheres (the grip rules of GripRole).
bool ClosesOn(const SafetyConfig& c, const KeepOutBox& b,
              const kinematics::ChainFrames& frames) noexcept;

// Signed distance of p from an axis-aligned box (negative inside) and the unit
// direction in which it grows fastest (outward; the nearest face's normal inside).
double BoxDistance(const Vector3d& min, const Vector3d& max, const Vector3d& p,
                   Vector3d* normal) noexcept;

// Closest points of segments p0-p1 and q0-q1 (either may be degenerate); returns
// their distance.
double SegmentDistance(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0,
                       const Vector3d& q1, Vector3d* on_p, Vector3d* on_q) noexcept;

// One linear constraint on the joint velocity: g . qd >= -allowed (allowed >= 0).
struct JointConstraint {
  Vector6d g = Vector6d::Zero();
  double allowed = 0.0;
};

// Projects qd onto each violated constraint in turn (`passes` sweeps): the least
// change that satisfies it, so motion along the obstacle stays free. Returns true
// if qd changed.
bool ProjectOntoConstraints(const JointConstraint* c, int n, int passes, Vector6d* qd) noexcept;

// The largest common factor in [0, 1] by which qd satisfies every constraint.
double ConstraintScale(const JointConstraint* c, int n, const Vector6d& qd) noexcept;

}  // namespace handjog::safety
