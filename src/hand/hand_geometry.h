#pragma once
// The scripted hand: how a palm pose (mm, degrees) and a hand state (fist, tap, thumb
// shift, pinch) become a Hand in the sensor frame. Used by the trace expander and by
// the virtual Leap service so both draw the same hand; traces/README.md documents the
// same numbers for the people who write gesture recognisers.
//
// Hand frame: y_h = -palm_normal, z_h = -direction, x_h = y_h x z_h. A pose with
// rotation R has x_h, y_h, z_h = the columns of R, so the neutral hand (R = I,
// palm down, fingers pointing away from the user) has its frame aligned with the
// sensor's.

#include <array>

#include "core/hand_frame.h"

namespace handjog::hand {

// Tracker ids of the scripted hands (constant over a trace).
inline constexpr std::int32_t kLeftHandId = 1;
inline constexpr std::int32_t kRightHandId = 2;

// Neutral fingertips of the RIGHT hand in the hand frame, mm, Leap's finger order
// (thumb .. pinky). The left hand mirrors x.
inline constexpr std::array<std::array<double, 3>, kFingersPerHand> kNeutralTipRightMm = {{
    {-60.0, 0.0, -40.0},  // thumb
    {-30.0, 0.0, -90.0},  // index
    {-5.0, 0.0, -100.0},  // middle
    {20.0, 0.0, -92.0},   // ring
    {42.0, 0.0, -75.0},   // pinky
}};

// Thumb: its direction leaves the hand direction toward the thumb side (the hand
// frame's -x for a right hand, +x for a left hand) by this angle, deg. A shifted
// (abducted) thumb pivots in the palm plane about a point kThumbPivotMm behind its
// neutral tip, so the tip swings out with the direction.
inline constexpr double kThumbNeutralDeg = 20.0;
inline constexpr double kThumbShiftedDeg = 65.0;
inline constexpr double kThumbPivotMm = 50.0;

// A tapping finger (index .. pinky) moves its tip this far along the palm normal
// (the hand frame's -y) and is not extended.
inline constexpr double kTapDepthMm = 25.0;

// Fist: the four fingers curl their tips to (x_neutral, -kFistDropMm, -kFistReachMm)
// in the hand frame; the thumb tip folds to kFistThumbTipRightMm (left mirrors x)
// unless the thumb is shifted. Every finger reports extended = false.
inline constexpr double kFistDropMm = 30.0;
inline constexpr double kFistReachMm = 35.0;
inline constexpr std::array<double, 3> kFistThumbTipRightMm = {-20.0, -35.0, -55.0};

// Finger lengths and widths reported to Leap clients, mm (thumb .. pinky).
inline constexpr std::array<double, kFingersPerHand> kFingerLengthMm = {48.0, 55.0, 62.0,
                                                                        60.0, 47.0};
inline constexpr std::array<double, kFingersPerHand> kFingerWidthMm = {20.0, 18.0, 18.0,
                                                                       17.0, 15.5};

// The state a trace's events put a hand in at one instant.
struct HandState {
  bool fist = false;         // grab_strength 1, no finger extended
  bool pinch = false;        // pinch_strength 1
  bool thumb_shift = false;  // thumb abducted to kThumbShiftedDeg
  std::array<bool, kFingersPerHand> tap{};  // index .. pinky flexed (thumb entry unused)
};

// sin and cos of an angle in degrees; exactly 0 and +-1 at multiples of 90 deg.
void SinCosDeg(double deg, double* s, double* c);

// R = Rz(rz) * Ry(ry) * Rx(rx) for rpy_deg = (rx, ry, rz) in degrees; exact entries
// (0, +-1) when every angle is a multiple of 90 deg.
Matrix3d RotationFromRpyDeg(const Vector3d& rpy_deg);

// Builds a present hand of `side` with palm at palm_mm (mm, sensor frame), palm
// velocity palm_velocity_mm_s (mm/s), orientation `rotation` (columns = hand frame
// axes) and `state`. Writes SI (m, m/s) into *hand; confidence 1, id kLeftHandId or
// kRightHandId. Finger directions: unit(tip - palm) for index .. pinky, the thumb
// angle above for the thumb. Real-time safe: no allocation, no throw.
void BuildHand(HandSide side, const Vector3d& palm_mm, const Vector3d& palm_velocity_mm_s,
               const Matrix3d& rotation, const HandState& state, Hand* hand) noexcept;

}  // namespace handjog::hand
