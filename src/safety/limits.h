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
// joint-space constraints (zones, self-collision): 0 at or inside `stop`, then
// growing linearly by cap / margin per metre of room (so `cap` at the band's edge),
// and never more than reaches `stop` within one cycle `dt`.
double RampedApproachSpeed(double distance, double stop, double margin, double cap,
                           double dt) noexcept;

// The frame of link `link` (-1 = the base) at the chain pose `frames`.
inline Isometry3d LinkFrame(const kinematics::ChainFrames& frames, int link) noexcept {
  return link < 0 ? Isometry3d::Identity() : frames.joint[link];
}

// Whether a gripper closing at the pose `frames` takes hold of the object of box b:
// b is graspable and a kBetween shape (the inner finger travel) overlaps it, so the
// closing fingers meet the object (the grip rules of GripRole).
bool ClosesOn(const SafetyConfig& c, const KeepOutBox& b,
              const kinematics::ChainFrames& frames) noexcept;

// Where the robot's shapes (geometry.h) come nearest to the zones and to each other
// at the pose `frames`, the grip rules applied for a gripper `gripper_open` and
// `holding[b]` per keep-out box (config order). Distances are geometric (m, < 0:
// overlap), without the stops and the box clearance. Every pair, no culling.
struct ZoneReach {
  double zone = 0.0;        // least distance of a shape to a wall or keep-out box
  int zone_shape = -1;      // which shape (config order), -1: there is none
  int wall = -1;            // which wall (config order), or
  int box = -1;             // which keep-out box
  double self = 0.0;        // least distance between shapes of links >= 2 apart
  int self_a = -1, self_b = -1;
};
ZoneReach MeasureReach(const SafetyConfig& c, const kinematics::ChainFrames& frames,
                       bool gripper_open, const bool* holding) noexcept;

// One linear constraint on the joint velocity: g . qd >= -allowed (allowed >= 0).
struct JointConstraint {
  Vector6d g = Vector6d::Zero();
  double allowed = 0.0;
};

// Projects qd onto each violated constraint in turn (`passes` sweeps), along
// direction(i): the change of qd that removes one unit (m/s) of constraint i's
// approach (c[i].g . direction(i) = 1). corrected(i) is called for each correction.
// Constraints without a gradient are skipped. Returns true if qd changed.
template <class Direction, class Corrected>
bool ProjectOntoConstraints(const JointConstraint* c, int n, int passes, Vector6d* qd,
                            Direction&& direction, Corrected&& corrected) noexcept {
  bool changed = false;
  for (int pass = 0; pass < passes; ++pass) {
    for (int i = 0; i < n; ++i) {
      if (c[i].g.squaredNorm() < 1e-12) continue;
      const double deficit = -c[i].allowed - c[i].g.dot(*qd);
      if (deficit <= 0.0) continue;
      *qd += direction(i) * deficit;
      corrected(i);
      changed = true;
    }
  }
  return changed;
}

// The same along the least change of qd, g / |g|^2: motion along the obstacle stays
// free.
inline bool ProjectOntoConstraints(const JointConstraint* c, int n, int passes,
                                   Vector6d* qd) noexcept {
  return ProjectOntoConstraints(
      c, n, passes, qd, [c](int i) -> Vector6d { return c[i].g / c[i].g.squaredNorm(); },
      [](int) {});
}

// The largest common factor in [0, 1] by which qd satisfies every constraint.
double ConstraintScale(const JointConstraint* c, int n, const Vector6d& qd) noexcept;

}  // namespace handjog::safety
