#include "hand/hand_geometry.h"

#include <cmath>
#include <numbers>

namespace handjog::hand {

namespace {

constexpr double kMmPerM = 1000.0;

Vector3d FromArray(const std::array<double, 3>& a) { return Vector3d(a[0], a[1], a[2]); }

// a thumb direction in the hand frame of a right hand at `deg` from the hand direction
Vector3d ThumbDirectionRight(double deg) {
  double s = 0.0;
  double c = 0.0;
  SinCosDeg(deg, &s, &c);
  return Vector3d(-s, 0.0, -c);
}

}  // namespace

void SinCosDeg(double deg, double* s, double* c) {
  // exact quarter turns: reduce to 0..3 and read the table
  const double quarters = deg / 90.0;
  if (std::isfinite(quarters) && quarters == std::floor(quarters) &&
      std::fabs(quarters) < 1e15) {
    const long long q = static_cast<long long>(quarters);
    const int m = static_cast<int>(((q % 4) + 4) % 4);
    constexpr double kSin[4] = {0.0, 1.0, 0.0, -1.0};
    constexpr double kCos[4] = {1.0, 0.0, -1.0, 0.0};
    *s = kSin[m];
    *c = kCos[m];
    return;
  }
  // otherwise reduce to (-180, 180] first so large angles keep their precision
  const double r = std::remainder(deg, 360.0) * (std::numbers::pi / 180.0);
  *s = std::sin(r);
  *c = std::cos(r);
}

Matrix3d RotationFromRpyDeg(const Vector3d& rpy_deg) {
  double sx = 0.0, cx = 0.0, sy = 0.0, cy = 0.0, sz = 0.0, cz = 0.0;
  SinCosDeg(rpy_deg.x(), &sx, &cx);
  SinCosDeg(rpy_deg.y(), &sy, &cy);
  SinCosDeg(rpy_deg.z(), &sz, &cz);
  Matrix3d rx;
  rx << 1.0, 0.0, 0.0, 0.0, cx, -sx, 0.0, sx, cx;
  Matrix3d ry;
  ry << cy, 0.0, sy, 0.0, 1.0, 0.0, -sy, 0.0, cy;
  Matrix3d rz;
  rz << cz, -sz, 0.0, sz, cz, 0.0, 0.0, 0.0, 1.0;
  return rz * ry * rx;
}

void BuildHand(HandSide side, const Vector3d& palm_mm, const Vector3d& palm_velocity_mm_s,
               const Matrix3d& rotation, const HandState& state, Hand* hand) noexcept {
  // the left hand is the right one mirrored in the hand frame's x
  const double mirror = side == HandSide::kLeft ? -1.0 : 1.0;
  const auto to_side = [mirror](Vector3d v) {
    v.x() *= mirror;
    return v;
  };

  // palm
  hand->present = true;
  hand->id = side == HandSide::kLeft ? kLeftHandId : kRightHandId;
  hand->palm_position = palm_mm / kMmPerM;
  hand->palm_velocity = palm_velocity_mm_s / kMmPerM;
  hand->palm_normal = -rotation.col(1);
  hand->direction = -rotation.col(2);
  hand->grab_strength = state.fist ? 1.0 : 0.0;
  hand->pinch_strength = state.pinch ? 1.0 : 0.0;
  hand->confidence = 1.0;

  // thumb: direction at its angle, tip pivoting about a point behind the neutral tip
  {
    const Vector3d neutral_tip = FromArray(kNeutralTipRightMm[0]);
    const Vector3d neutral_dir = ThumbDirectionRight(kThumbNeutralDeg);
    Vector3d tip_h = neutral_tip;
    Vector3d dir_h = neutral_dir;
    if (state.thumb_shift) {
      const Vector3d pivot = neutral_tip - kThumbPivotMm * neutral_dir;
      dir_h = ThumbDirectionRight(kThumbShiftedDeg);
      tip_h = pivot + kThumbPivotMm * dir_h;
    } else if (state.fist) {
      tip_h = FromArray(kFistThumbTipRightMm);
    }
    Finger& thumb = hand->fingers[0];
    thumb.tip_position = (palm_mm + rotation * to_side(tip_h)) / kMmPerM;
    thumb.direction = rotation * to_side(dir_h);
    thumb.extended = !state.fist;
  }

  // index .. pinky: flexed by a tap or curled in a fist; direction from the palm
  for (int f = 1; f < kFingersPerHand; ++f) {
    Vector3d tip_h = FromArray(kNeutralTipRightMm[f]);
    if (state.fist) {
      tip_h = Vector3d(tip_h.x(), -kFistDropMm, -kFistReachMm);
    } else if (state.tap[f]) {
      tip_h.y() -= kTapDepthMm;
    }
    const Vector3d offset = rotation * to_side(tip_h);
    Finger& finger = hand->fingers[f];
    finger.tip_position = (palm_mm + offset) / kMmPerM;
    finger.direction = offset.normalized();
    finger.extended = !state.fist && !state.tap[f];
  }
}

}  // namespace handjog::hand
