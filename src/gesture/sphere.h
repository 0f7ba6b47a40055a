#pragma once
// The virtual sphere held between both palms (control guide, "Hand model") and the
// hand angles it is built from. Pure functions, real-time safe.

#include "core/gestures.h"
#include "core/hand_frame.h"
#include "core/types.h"

namespace handjog::gesture {

// Angles of one hand about the sensor axes (rad), in (-pi, pi]:
//   x = pitch (about x) = atan2(direction.y, -direction.z)
//   y = yaw   (about y) = atan2(-direction.x, -direction.z)
//   z = roll  (about z) = atan2(palm_normal.x, -palm_normal.y)
// The neutral hand (palm_normal (0,-1,0), direction (0,0,-1)) gives (0, 0, 0); a
// positive angle is a right-handed rotation of the neutral hand about that axis.
// Where an angle is undefined (both atan2 arguments ~0, e.g. yaw of a hand pointing
// straight up) it is 0. Reads only palm_normal and direction; presence is not checked.
Vector3d HandAngles(const Hand& hand) noexcept;

// Mean of two angles (rad) along the shorter arc, in (-pi, pi]. Equals (a + b) / 2
// exactly when a and b are in (-pi, pi] and |a - b| <= pi.
double MeanAngle(double a, double b) noexcept;

// The sphere of a frame: valid only when both hands are present; centre = midpoint of
// the palms (m, sensor frame), size = palm-to-palm distance (m), rotation = per-axis
// MeanAngle of both hands' HandAngles (rad). An invalid sphere is Sphere{}.
Sphere ComputeSphere(const HandFrame& frame) noexcept;

// The same sphere from both hands' HandAngles already computed (the gesture stage
// needs them anyway): bitwise ComputeSphere(frame) when left_angles and right_angles
// are HandAngles(frame.left()) and HandAngles(frame.right()).
Sphere SphereFromAngles(const HandFrame& frame, const Vector3d& left_angles,
                        const Vector3d& right_angles) noexcept;

}  // namespace handjog::gesture
