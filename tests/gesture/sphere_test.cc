#include "gesture/sphere.h"

#include <numbers>

#include <gtest/gtest.h>

#include "test_frames.h"

namespace handjog::gesture {
namespace {

using testing::DegToRad;
using testing::OpenHand;
using testing::TwoHands;

constexpr double kHalfPi = std::numbers::pi / 2.0;

Hand Oriented(const Vector3d& normal, const Vector3d& direction) {
  Hand h = OpenHand(Vector3d(0.0, 0.2, 0.0));
  h.palm_normal = normal;
  h.direction = direction;
  return h;
}

TEST(HandAnglesTest, NeutralHandIsZero) {
  EXPECT_EQ(HandAngles(OpenHand(Vector3d(0.0, 0.2, 0.0))), Vector3d::Zero());
}

TEST(HandAnglesTest, PitchPlusMinus90) {
  // fingers up: neutral rotated +90 deg about x
  Vector3d a = HandAngles(Oriented(Vector3d(0, 0, -1), Vector3d(0, 1, 0)));
  EXPECT_DOUBLE_EQ(a.x(), kHalfPi);
  EXPECT_EQ(a.y(), 0.0);
  EXPECT_EQ(a.z(), 0.0);
  // fingers down
  a = HandAngles(Oriented(Vector3d(0, 0, 1), Vector3d(0, -1, 0)));
  EXPECT_DOUBLE_EQ(a.x(), -kHalfPi);
  EXPECT_EQ(a.y(), 0.0);
  EXPECT_EQ(a.z(), 0.0);
}

TEST(HandAnglesTest, YawPlusMinus90) {
  // fingers to the left (-x): neutral rotated +90 deg about y
  Vector3d a = HandAngles(Oriented(Vector3d(0, -1, 0), Vector3d(-1, 0, 0)));
  EXPECT_EQ(a.x(), 0.0);
  EXPECT_DOUBLE_EQ(a.y(), kHalfPi);
  EXPECT_EQ(a.z(), 0.0);
  a = HandAngles(Oriented(Vector3d(0, -1, 0), Vector3d(1, 0, 0)));
  EXPECT_DOUBLE_EQ(a.y(), -kHalfPi);
}

TEST(HandAnglesTest, RollPlusMinus90) {
  // palm facing +x: neutral rotated +90 deg about z
  Vector3d a = HandAngles(Oriented(Vector3d(1, 0, 0), Vector3d(0, 0, -1)));
  EXPECT_EQ(a.x(), 0.0);
  EXPECT_EQ(a.y(), 0.0);
  EXPECT_DOUBLE_EQ(a.z(), kHalfPi);
  a = HandAngles(Oriented(Vector3d(-1, 0, 0), Vector3d(0, 0, -1)));
  EXPECT_DOUBLE_EQ(a.z(), -kHalfPi);
}

TEST(HandAnglesTest, Tilt30DegreesUp) {
  const double t = DegToRad(30.0);
  const Vector3d a = HandAngles(
      Oriented(Vector3d(0, -std::cos(t), -std::sin(t)), Vector3d(0, std::sin(t), -std::cos(t))));
  EXPECT_DOUBLE_EQ(a.x(), t);
  EXPECT_EQ(a.y(), 0.0);
}

TEST(MeanAngleTest, OrdinaryAnglesAverageExactly) {
  EXPECT_EQ(MeanAngle(0.3, 0.5), (0.3 + 0.5) / 2.0);
  EXPECT_EQ(MeanAngle(kHalfPi, 0.0), kHalfPi / 2.0);
  EXPECT_EQ(MeanAngle(-1.0, 1.0), 0.0);
}

TEST(MeanAngleTest, AcrossPiTakesTheShortArc) {
  EXPECT_DOUBLE_EQ(MeanAngle(DegToRad(170.0), DegToRad(-170.0)), std::numbers::pi);
  EXPECT_DOUBLE_EQ(MeanAngle(DegToRad(-160.0), DegToRad(180.0)), DegToRad(-170.0));
}

TEST(ComputeSphereTest, CentreSizeAndNeutralRotation) {
  HandFrame f = TwoHands(0, 0.1);
  f.left().palm_position = Vector3d(-0.1, 0.2, 0.05);
  f.right().palm_position = Vector3d(0.2, 0.2, -0.35);
  const Sphere s = ComputeSphere(f);
  ASSERT_TRUE(s.valid);
  EXPECT_DOUBLE_EQ(s.center.x(), 0.05);
  EXPECT_DOUBLE_EQ(s.center.y(), 0.2);
  EXPECT_DOUBLE_EQ(s.center.z(), -0.15);
  EXPECT_DOUBLE_EQ(s.size, 0.5);  // 0.3, 0, 0.4 apart
  EXPECT_EQ(s.rotation, Vector3d::Zero());
}

TEST(ComputeSphereTest, RotationIsTheMeanOfBothHands) {
  HandFrame f = TwoHands(0, 0.15);
  // both hands tilted up 90 deg: pitch +90
  f.left().palm_normal = Vector3d(0, 0, -1);
  f.left().direction = Vector3d(0, 1, 0);
  f.right().palm_normal = Vector3d(0, 0, -1);
  f.right().direction = Vector3d(0, 1, 0);
  Sphere s = ComputeSphere(f);
  EXPECT_DOUBLE_EQ(s.rotation.x(), kHalfPi);
  EXPECT_EQ(s.rotation.y(), 0.0);
  EXPECT_EQ(s.rotation.z(), 0.0);
  EXPECT_DOUBLE_EQ(s.size, 0.3);
  // only one hand rolled +90: roll of the sphere +45
  f = TwoHands(0, 0.15);
  f.right().palm_normal = Vector3d(1, 0, 0);
  s = ComputeSphere(f);
  EXPECT_EQ(s.rotation.x(), 0.0);
  EXPECT_DOUBLE_EQ(s.rotation.z(), kHalfPi / 2.0);
  // palms facing each other (left +90 roll, right -90 roll): no net roll
  f = TwoHands(0, 0.15);
  f.left().palm_normal = Vector3d(1, 0, 0);
  f.right().palm_normal = Vector3d(-1, 0, 0);
  s = ComputeSphere(f);
  EXPECT_EQ(s.rotation.z(), 0.0);
}

TEST(ComputeSphereTest, NeedsBothHands) {
  HandFrame f = TwoHands(0);
  f.right().present = false;
  const Sphere s = ComputeSphere(f);
  EXPECT_FALSE(s.valid);
  EXPECT_EQ(s.size, 0.0);
  EXPECT_EQ(s.center, Vector3d::Zero());
  EXPECT_FALSE(ComputeSphere(HandFrame{}).valid);
}

TEST(SphereFromAnglesTest, FromBothHandsAnglesIsComputeSphere) {
  HandFrame f = TwoHands(0, 0.13);
  f.left().direction = Vector3d(0.3, 0.5, -0.8).normalized();
  f.right().palm_normal = Vector3d(0.6, -0.7, 0.1).normalized();
  const Sphere a = ComputeSphere(f);
  const Sphere b = SphereFromAngles(f, HandAngles(f.left()), HandAngles(f.right()));
  EXPECT_TRUE(b.valid);
  EXPECT_EQ(b.center, a.center);
  EXPECT_EQ(b.size, a.size);
  EXPECT_EQ(b.rotation, a.rotation);
  EXPECT_NE(b.rotation, Vector3d::Zero());
  // one hand: no sphere, whatever the angles
  f.right().present = false;
  EXPECT_FALSE(SphereFromAngles(f, Vector3d::Ones(), Vector3d::Ones()).valid);
}

}  // namespace
}  // namespace handjog::gesture
