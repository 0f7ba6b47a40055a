// Signed distances of the ground truth's geom pairs (src/scenario/geom_distance.h):
// hand-derived values for every pair type, apart, touching and overlapping, with
// rotated geoms; then random poses against dense sampling of the robot geom's surface.

#include "scenario/geom_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace handjog::scenario {
namespace {

constexpr double kExact = 1e-12;  // m: what double rounding leaves of an exact value
const double kSqrt2 = std::sqrt(2.0), kSqrt3 = std::sqrt(3.0);

Matrix3d Rot(const Vector3d& axis, double angle_deg) {
  return Eigen::AngleAxisd(angle_deg * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

GeomShape Shape(GeomType t, const Vector3d& pos, const Vector3d& size,
                const Matrix3d& rot = Matrix3d::Identity()) {
  GeomShape s;
  s.type = t;
  s.pos = pos;
  s.rot = rot;
  s.size = size;
  return s;
}

// the table of the lab cell, centred at the origin: top face at z = 0.1, x face at 0.5
const GeomShape kTable = Shape(GeomType::kBox, Vector3d::Zero(), Vector3d(0.5, 0.4, 0.1));
// the floor: the plane z = 0, solid below
const GeomShape kFloor = Shape(GeomType::kPlane, Vector3d::Zero(), Vector3d::Zero());

void ExpectVec(const Vector3d& got, const Vector3d& want, double tol = kExact) {
  EXPECT_NEAR((got - want).norm(), 0.0, tol) << "got " << got.transpose() << ", want "
                                             << want.transpose();
}

// --- shapes vs a plane --------------------------------------------------------

TEST(PlaneSeparation, SphereApartTouchingAndThrough) {
  const Vector3d p(0, 0, 0), n(0, 0, 1);
  Separation s = PlaneSeparation(Shape(GeomType::kSphere, {0.2, 0.1, 0.3}, {0.1, 0, 0}), p, n);
  EXPECT_NEAR(s.distance, 0.2, kExact);
  ExpectVec(s.point, {0.2, 0.1, 0.2});
  ExpectVec(s.normal, n);
  EXPECT_EQ(s.tolerance, 0.0);
  EXPECT_NEAR(PlaneSeparation(Shape(GeomType::kSphere, {0, 0, 0.1}, {0.1, 0, 0}), p, n).distance, 0.0, kExact);
  EXPECT_NEAR(PlaneSeparation(Shape(GeomType::kSphere, {0, 0, 0.04}, {0.1, 0, 0}), p, n).distance, -0.06, kExact);
}

TEST(PlaneSeparation, TiltedCapsuleReachesDownByHalfLengthTimesCosine) {
  // axis tilted 60 deg from z about x: |n.z| = 0.5, extent 0.2 x 0.5 + 0.05 = 0.15
  const GeomShape c = Shape(GeomType::kCapsule, {0, 0, 0.5}, {0.05, 0.2, 0}, Rot(Vector3d::UnitX(), 60));
  const Separation s = PlaneSeparation(c, Vector3d::Zero(), Vector3d::UnitZ());
  EXPECT_NEAR(s.distance, 0.35, kExact);
  // the lower end of the segment (+y side after the tilt) minus the radius
  ExpectVec(s.point, {0, 0.2 * std::sin(M_PI / 3), 0.5 - 0.1 - 0.05});
  // lying flat the capsule reaches down by its radius only
  const GeomShape flat = Shape(GeomType::kCapsule, {0, 0, 0.03}, {0.05, 0.2, 0}, Rot(Vector3d::UnitY(), 90));
  EXPECT_NEAR(PlaneSeparation(flat, Vector3d::Zero(), Vector3d::UnitZ()).distance, -0.02, kExact);
}

TEST(PlaneSeparation, CylinderRimGoesDeeperThanItsAxisEnd) {
  // r 0.04, half-height 0.1; tilted 30 deg: 0.1 cos 30 + 0.04 sin 30 below its centre
  const GeomShape c = Shape(GeomType::kCylinder, {0, 0, 0.1}, {0.04, 0.1, 0}, Rot(Vector3d::UnitX(), 30));
  const Separation s = PlaneSeparation(c, Vector3d::Zero(), Vector3d::UnitZ());
  EXPECT_NEAR(s.distance, 0.1 - 0.05 * kSqrt3 - 0.02, kExact);
  // the rim point: the lower cap's centre, then r along the cap plane, downhill
  const Matrix3d r = Rot(Vector3d::UnitX(), 30);
  ExpectVec(s.point, Vector3d(0, 0, 0.1) - 0.1 * r.col(2) - 0.04 * r.col(1));
  EXPECT_NEAR(s.point.z(), s.distance, kExact);
  // upright: the cap; lying: the side
  EXPECT_NEAR(PlaneSeparation(Shape(GeomType::kCylinder, {0, 0, 0.1}, {0.04, 0.1, 0}), Vector3d::Zero(),
                              Vector3d::UnitZ()).distance, 0.0, kExact);
  EXPECT_NEAR(PlaneSeparation(Shape(GeomType::kCylinder, {0, 0, 0.1}, {0.04, 0.1, 0}, Rot(Vector3d::UnitX(), 90)),
                              Vector3d::Zero(), Vector3d::UnitZ()).distance, 0.06, kExact);
}

TEST(PlaneSeparation, RotatedBoxAgainstAWallFacingMinusX) {
  // the front wall: x = 1, safe side -x. Box half (0.1, 0.2, 0.3) turned 45 deg about
  // z reaches 0.1 cos 45 + 0.2 sin 45 = 0.3 / sqrt 2 along x
  const GeomShape b = Shape(GeomType::kBox, {0.5, 0, 0}, {0.1, 0.2, 0.3}, Rot(Vector3d::UnitZ(), 45));
  const Vector3d p(1, 0, 0), n(-1, 0, 0);
  Separation s = PlaneSeparation(b, p, n);
  EXPECT_NEAR(s.distance, 0.5 - 0.3 / kSqrt2, kExact);
  // the leading edge (vertical, so its centre): +0.1 along local x, -0.2 along local y
  // (which points to -x after the turn): x = 0.5 + 0.3 / sqrt 2, y = -0.1 / sqrt 2
  ExpectVec(s.point, {0.5 + 0.3 / kSqrt2, -0.1 / kSqrt2, 0});
  // touching, then 10 mm through
  EXPECT_NEAR(PlaneSeparation(Shape(GeomType::kBox, {1 - 0.3 / kSqrt2, 0, 0}, b.size, b.rot), p, n).distance,
              0.0, kExact);
  EXPECT_NEAR(PlaneSeparation(Shape(GeomType::kBox, {1.01 - 0.3 / kSqrt2, 0, 0}, b.size, b.rot), p, n).distance,
              -0.01, kExact);
}

TEST(GeomSeparation, APlaneGeomIsTheHalfSpaceBelowItsLocalZ) {
  // MuJoCo's back_wall: face at x = -0.58, local z = +x (xyaxes 0 1 0 0 0 1)
  Matrix3d r;
  r.col(0) = Vector3d::UnitY();
  r.col(1) = Vector3d::UnitZ();
  r.col(2) = Vector3d::UnitX();
  const GeomShape wall = Shape(GeomType::kPlane, {-0.58, 0, 1.0}, Vector3d::Zero(), r);
  const GeomShape c = Shape(GeomType::kCapsule, {-0.5, 0.3, 0.7}, {0.055, 0.125, 0}, Rot(Vector3d::UnitY(), 90));
  EXPECT_NEAR(GeomSeparation(c, wall).distance, 0.08 - 0.125 - 0.055, kExact);
  EXPECT_NEAR(GeomSeparation(Shape(GeomType::kSphere, {0, 0, 0.3}, {0.1, 0, 0}), kFloor).distance, 0.2, kExact);
}

// --- sphere and capsule vs a box ----------------------------------------------

TEST(GeomSeparation, SphereOverAFaceAnEdgeAndACorner) {
  const double r = 0.05;
  auto d = [&](const Vector3d& c) { return GeomSeparation(Shape(GeomType::kSphere, c, {r, 0, 0}), kTable); };
  EXPECT_NEAR(d({0.1, 0.1, 0.3}).distance, 0.15, kExact);
  ExpectVec(d({0.1, 0.1, 0.3}).point, {0.1, 0.1, 0.25});
  EXPECT_NEAR(d({0.6, 0, 0.2}).distance, 0.1 * kSqrt2 - r, kExact);    // beyond the x-z edge
  ExpectVec(d({0.6, 0, 0.2}).normal, Vector3d(1, 0, 1) / kSqrt2);
  EXPECT_NEAR(d({0.6, 0.5, 0.2}).distance, 0.1 * kSqrt3 - r, kExact);  // beyond the corner
  EXPECT_NEAR(d({0, 0, 0.15}).distance, 0.0, kExact);                  // touching the top
  // centre inside, 50 mm below the top: 50 mm plus the radius to push it out
  const Separation in = d({0.4, 0, 0.05});
  EXPECT_NEAR(in.distance, -0.1, kExact);
  ExpectVec(in.normal, Vector3d::UnitZ());
  ExpectVec(in.point, {0.4, 0, 0.0});
  EXPECT_EQ(in.tolerance, 0.0);
}

TEST(GeomSeparation, TiltedCapsuleBeyondTheBoxEndsClosestInsideTheSegment) {
  // the segment from (0.8, 0, 0.1) to (0.6, 0, 0.5) stays beyond the x face and
  // passes the top edge (x 0.5, z 0.1): squared distance (0.3 - 0.2 t)^2 + (0.4 t)^2
  // is least at t = 0.3, the point (0.74, 0, 0.22): 0.072
  const Vector3d a(0.8, 0, 0.1), b(0.6, 0, 0.5);
  const Vector3d axis = (b - a).normalized();
  Matrix3d r;
  r.col(2) = axis;
  r.col(0) = axis.cross(Vector3d::UnitY()).normalized();
  r.col(1) = r.col(2).cross(r.col(0));
  const GeomShape c = Shape(GeomType::kCapsule, 0.5 * (a + b), {0.05, 0.5 * (b - a).norm(), 0}, r);
  const Separation s = GeomSeparation(c, kTable);
  EXPECT_NEAR(s.distance, std::sqrt(0.072) - 0.05, kExact);
  ExpectVec(s.normal, Vector3d(0.24, 0, 0.12).normalized());
  ExpectVec(s.point, Vector3d(0.74, 0, 0.22) - 0.05 * Vector3d(0.24, 0, 0.12).normalized());
  const Separation seg = SegmentBoxSeparation(a, b, kTable);
  EXPECT_NEAR(seg.distance, std::sqrt(0.072), kExact);
  ExpectVec(seg.point, {0.74, 0, 0.22});
}

TEST(GeomSeparation, CapsuleThroughTheTableTopComesOutUpward) {
  // like link_3 through the table: a capsule along y at z 0.08, 20 mm below the top;
  // it must rise 20 mm + its 50 mm radius
  const GeomShape c = Shape(GeomType::kCapsule, {0, 0, 0.08}, {0.05, 0.6, 0}, Rot(Vector3d::UnitX(), 90));
  const Separation s = GeomSeparation(c, kTable);
  EXPECT_NEAR(s.distance, -0.07, kExact);
  ExpectVec(s.normal, Vector3d::UnitZ());
  ExpectVec(s.point, {0, 0, 0.03});
  // resting on the top: touching
  EXPECT_NEAR(GeomSeparation(Shape(GeomType::kCapsule, {0, 0, 0.15}, c.size, c.rot), kTable).distance, 0.0, kExact);
}

TEST(GeomSeparation, CapsuleAcrossAnEdgeLeavesAlongTheEdgeDiagonal) {
  // the segment (0.55, 0, 0) - (0.4, 0, 0.15) cuts the top x edge; x + z = 0.55 on it,
  // the box reaches x + z = 0.6: the least push is along (1, 0, 1) / sqrt 2 (a
  // segment x edge axis), 0.05 / sqrt 2, less than the faces' 0.1
  const Separation seg = SegmentBoxSeparation({0.55, 0, 0}, {0.4, 0, 0.15}, kTable);
  EXPECT_NEAR(seg.distance, -0.05 / kSqrt2, kExact);
  ExpectVec(seg.normal, Vector3d(1, 0, 1) / kSqrt2);
  const Vector3d a(0.55, 0, 0), b(0.4, 0, 0.15);
  Matrix3d r;
  r.col(2) = (b - a).normalized();
  r.col(0) = Vector3d::UnitY();
  r.col(1) = r.col(2).cross(r.col(0));
  const GeomShape c = Shape(GeomType::kCapsule, 0.5 * (a + b), {0.02, 0.5 * (b - a).norm(), 0}, r);
  EXPECT_NEAR(GeomSeparation(c, kTable).distance, -0.05 / kSqrt2 - 0.02, kExact);
}

// --- box vs box -----------------------------------------------------------------

TEST(GeomSeparation, BoxOverBoxFaceToFace) {
  const Vector3d h(0.1, 0.1, 0.1);
  EXPECT_NEAR(GeomSeparation(Shape(GeomType::kBox, {0, 0, 0.35}, h), kTable).distance, 0.15, kExact);
  EXPECT_NEAR(GeomSeparation(Shape(GeomType::kBox, {0, 0, 0.2}, h), kTable).distance, 0.0, kExact);
  const Separation s = GeomSeparation(Shape(GeomType::kBox, {0, 0, 0.18}, h), kTable);
  EXPECT_NEAR(s.distance, -0.02, kExact);
  ExpectVec(s.normal, Vector3d::UnitZ());
  ExpectVec(s.point, {0, 0, 0.08});  // the centre of the bottom face
  EXPECT_EQ(s.tolerance, 0.0);
}

TEST(GeomSeparation, CrossedEdgesOfTwoTurnedCubes) {
  // a cube turned 45 deg about y above one turned 45 deg about x: their edges cross,
  // each reaching 0.1 sqrt 2 from its centre along z
  const Vector3d h(0.1, 0.1, 0.1);
  const GeomShape low = Shape(GeomType::kBox, Vector3d::Zero(), h, Rot(Vector3d::UnitX(), 45));
  auto high = [&](double z) { return Shape(GeomType::kBox, {0, 0, z}, h, Rot(Vector3d::UnitY(), 45)); };
  const Separation apart = GeomSeparation(high(0.3), low);
  EXPECT_NEAR(apart.distance, 0.3 - 0.2 * kSqrt2, kExact);
  ExpectVec(apart.point, {0, 0, 0.3 - 0.1 * kSqrt2});
  ExpectVec(apart.normal, Vector3d::UnitZ());
  EXPECT_NEAR(GeomSeparation(high(0.2 * kSqrt2), low).distance, 0.0, kExact);
  const Separation through = GeomSeparation(high(0.27), low);
  EXPECT_NEAR(through.distance, 0.27 - 0.2 * kSqrt2, kExact);  // the edge x edge axis: z
  ExpectVec(through.normal, Vector3d::UnitZ());
}

TEST(GeomSeparation, CubeStandingOnAVertexAboveTheTable) {
  // body diagonal vertical: the lowest vertex 0.1 sqrt 3 below the centre
  const Matrix3d r = Quaterniond::FromTwoVectors(Vector3d(1, 1, 1), Vector3d::UnitZ()).toRotationMatrix();
  const Separation s = GeomSeparation(Shape(GeomType::kBox, {0.1, -0.2, 0.4}, {0.1, 0.1, 0.1}, r), kTable);
  EXPECT_NEAR(s.distance, 0.3 - 0.1 * kSqrt3, kExact);
  ExpectVec(s.point, {0.1, -0.2, 0.4 - 0.1 * kSqrt3});
}

// --- cylinder vs box --------------------------------------------------------------

TEST(GeomSeparation, CylinderApartByGjk) {
  const Vector3d size(0.04, 0.05, 0);
  // upright over the top face
  Separation s = GeomSeparation(Shape(GeomType::kCylinder, {0, 0, 0.2}, size), kTable);
  EXPECT_NEAR(s.distance, 0.05, 1e-10);
  EXPECT_LE(s.tolerance, 1e-10);
  EXPECT_NEAR(s.point.z(), 0.15, 1e-9);
  // lying along y beyond the top x edge: the axis (x 0.55, z 0.15) is 0.05 sqrt 2 from it
  s = GeomSeparation(Shape(GeomType::kCylinder, {0.55, 0, 0.15}, size, Rot(Vector3d::UnitX(), 90)), kTable);
  EXPECT_NEAR(s.distance, 0.05 * kSqrt2 - 0.04, 1e-10);
  // GJK's points converge as the square root of its gap: the direction to 1e-4
  ExpectVec(s.normal, Vector3d(1, 0, 1) / kSqrt2, 1e-4);
  // tilted 30 deg: the rim, 0.05 cos 30 + 0.04 sin 30 below the centre
  s = GeomSeparation(Shape(GeomType::kCylinder, {0.1, 0.1, 0.3}, size, Rot(Vector3d::UnitX(), 30)), kTable);
  EXPECT_NEAR(s.distance, 0.2 - 0.025 * kSqrt3 - 0.02, 1e-10);
}

TEST(GeomSeparation, CylinderIntoAFaceIsExactAlongTheFaceNormal) {
  const Vector3d size(0.04, 0.05, 0);
  Separation s = GeomSeparation(Shape(GeomType::kCylinder, {0, 0, 0.13}, size), kTable);
  EXPECT_NEAR(s.distance, -0.02, kExact);
  ExpectVec(s.normal, Vector3d::UnitZ());
  EXPECT_NEAR(s.tolerance, 0.0, kExact);  // the cap's prism is the cap
  // rim dipping in: 0.1 - (0.15 - 0.025 sqrt 3 - 0.02)
  s = GeomSeparation(Shape(GeomType::kCylinder, {0, 0, 0.15}, size, Rot(Vector3d::UnitX(), 30)), kTable);
  EXPECT_NEAR(s.distance, -(0.025 * kSqrt3 - 0.03), kExact);
  ExpectVec(s.normal, Vector3d::UnitZ());
  EXPECT_LE(s.tolerance, 0.04 * (1 - std::cos(M_PI / 256)) + kExact);
}

TEST(GeomSeparation, CylinderOverTheEdgeLeavesDiagonallyRefined) {
  // lying along y with its axis at (x 0.52, z 0.12), 0.02 sqrt 2 from the top x edge:
  // the least push is along (1, 0, 1) / sqrt 2 by r - 0.02 sqrt 2, on the curved part
  // of box (+) cylinder (no axis of the bracket hits it exactly)
  const GeomShape c = Shape(GeomType::kCylinder, {0.52, 0, 0.12}, {0.04, 0.05, 0}, Rot(Vector3d::UnitX(), 90));
  const Separation s = GeomSeparation(c, kTable);
  EXPECT_NEAR(s.distance, -(0.04 - 0.02 * kSqrt2), 1e-9);
  ExpectVec(s.normal, Vector3d(1, 0, 1) / kSqrt2, 1e-4);
  EXPECT_GT(s.tolerance, 0.0);
  EXPECT_LE(s.tolerance, 0.04 * (1 - std::cos(M_PI / 256)) + kExact);
}

TEST(GeomSeparation, ACutoffOnlyEverStopsAtOrBeyondIt) {
  // box 0.15 above the table, cylinder 0.05 above it; then each 0.02 into it
  const Vector3d h(0.1, 0.1, 0.1), c(0.04, 0.05, 0);
  const GeomShape box_apart = Shape(GeomType::kBox, {0, 0, 0.35}, h, Rot(Vector3d(1, 1, 0), 3));
  const GeomShape box_in = Shape(GeomType::kBox, {0, 0, 0.18}, h);
  const GeomShape cyl_apart = Shape(GeomType::kCylinder, {0, 0, 0.2}, c, Rot(Vector3d(1, 0, 0), 2));
  const GeomShape cyl_in = Shape(GeomType::kCylinder, {0, 0, 0.13}, c);
  for (const GeomShape* g : {&box_apart, &box_in, &cyl_apart, &cyl_in}) {
    const double exact = GeomSeparation(*g, kTable).distance;
    for (double cutoff : {-0.05, -0.03, -0.02, -0.01, 0.0, 0.01, 0.05, 0.1, 0.2}) {
      const Separation s = GeomSeparation(*g, kTable, cutoff);
      SCOPED_TRACE("exact " + std::to_string(exact) + ", cutoff " + std::to_string(cutoff));
      if (exact < cutoff) {
        // nearer than the cutoff: the exact answer
        EXPECT_NEAR(s.distance, exact, 1e-9);
        EXPECT_LE(s.tolerance, 1e-6);
      } else {
        // at or beyond it: a lower bound no less than the cutoff
        EXPECT_GE(s.distance, cutoff);
        EXPECT_LE(s.distance, exact + 1e-9);
      }
    }
  }
}

TEST(GeomSeparation, UnsupportedPairsAreNaN) {
  const GeomShape sphere = Shape(GeomType::kSphere, Vector3d::Zero(), {0.1, 0, 0});
  EXPECT_TRUE(std::isnan(GeomSeparation(sphere, sphere).distance));
}

// --- random poses against dense sampling of the surface ---------------------------

// points on the surface of a shape, no two neighbours more than `spacing` apart (so
// every surface point is within `spacing` of one)
std::vector<Vector3d> SurfaceSamples(const GeomShape& s, double spacing) {
  std::vector<Vector3d> pts;
  auto add = [&](const Vector3d& local) { pts.push_back(s.pos + s.rot * local); };
  auto steps = [&](double length) { return std::max(1, static_cast<int>(std::ceil(length / spacing))); };
  const double r = s.size[0], h = s.size[1];
  switch (s.type) {
    case GeomType::kSphere:
    case GeomType::kCapsule: {
      // a cylinder side of half-length h (0 for the sphere) and two hemispheres
      const int nl = steps(M_PI * r), nc = steps(2 * M_PI * r);
      const double half = s.type == GeomType::kCapsule ? h : 0.0;
      for (int i = 0; i <= steps(2 * half); ++i)
        for (int j = 0; j < nc; ++j) {
          const double a = 2 * M_PI * j / nc, z = -half + 2 * half * i / steps(2 * half);
          add({r * std::cos(a), r * std::sin(a), z});
        }
      for (int i = 0; i <= nl; ++i) {
        const double polar = M_PI * i / nl;  // 0 .. pi, from +z to -z
        const int nr = std::max(1, steps(2 * M_PI * r * std::sin(polar)));
        for (int j = 0; j < nr; ++j) {
          const double a = 2 * M_PI * j / nr;
          const Vector3d p(r * std::sin(polar) * std::cos(a), r * std::sin(polar) * std::sin(a),
                           r * std::cos(polar));
          add(p + Vector3d(0, 0, p.z() >= 0 ? half : -half));
        }
      }
      break;
    }
    case GeomType::kCylinder: {
      const int nc = steps(2 * M_PI * r), nz = steps(2 * h), nr = steps(r);
      for (int i = 0; i <= nz; ++i)
        for (int j = 0; j < nc; ++j) {
          const double a = 2 * M_PI * j / nc;
          add({r * std::cos(a), r * std::sin(a), -h + 2 * h * i / nz});
        }
      for (int k = 0; k <= nr; ++k) {
        const double rr = r * k / nr;
        const int n = std::max(1, steps(2 * M_PI * rr));
        for (int j = 0; j < n; ++j) {
          const double a = 2 * M_PI * j / n;
          add({rr * std::cos(a), rr * std::sin(a), h});
          add({rr * std::cos(a), rr * std::sin(a), -h});
        }
      }
      break;
    }
    case GeomType::kBox: {
      for (int f = 0; f < 3; ++f) {
        const int u = (f + 1) % 3, v = (f + 2) % 3;
        const int nu = steps(2 * s.size[u]), nv = steps(2 * s.size[v]);
        for (double side : {-1.0, 1.0})
          for (int i = 0; i <= nu; ++i)
            for (int j = 0; j <= nv; ++j) {
              Vector3d p;
              p[f] = side * s.size[f];
              p[u] = -s.size[u] + 2 * s.size[u] * i / nu;
              p[v] = -s.size[v] + 2 * s.size[v] * j / nv;
              add(p);
            }
      }
      break;
    }
    case GeomType::kPlane:
      break;
  }
  return pts;
}

double PointZoneDistance(const Vector3d& p, const GeomShape& zone) {
  if (zone.type == GeomType::kPlane) return zone.rot.col(2).dot(p - zone.pos);
  return PointBoxDistance(p, zone);
}

Matrix3d RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

// unit directions spread evenly over the sphere (a Fibonacci lattice)
std::vector<Vector3d> Directions(int n) {
  std::vector<Vector3d> d;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, rho = std::sqrt(1 - z * z);
    d.emplace_back(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
  }
  return d;
}

// For random robot geoms near a zone: the least signed distance over the surface
// samples is never below the exact value (every surface point is at least that far;
// inside a box a point's depth never exceeds the penetration depth, because moving
// the geom by less would leave that point inside). Apart, or against a plane, it
// agrees within the sampling resolution (every closest point is within the spacing
// of a sample). Overlapping a box, the point depths only bound the penetration from
// below (a rod through a box is deepest mid-box but slides out sideways), so the
// other side is checked by directions: the depth never exceeds the overlap of the
// sampled surface with the box along any direction.
void CheckAgainstSampling(GeomType type, const GeomShape& zone, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double spacing = 1e-3;
  const double kCoarse = 2e-3;
  const std::vector<Vector3d> dirs = Directions(500);
  int apart = 0, overlap = 0;
  for (int trial = 0; trial < 40; ++trial) {
    GeomShape g;
    g.type = type;
    g.rot = RandomRotation(rng);
    g.size = {0.02 + 0.06 * u(rng), 0.02 + 0.08 * u(rng), 0.02 + 0.06 * u(rng)};
    // near the top face, an edge or a corner of the zone
    g.pos = zone.type == GeomType::kPlane
                ? Vector3d(0.3 * u(rng) - 0.15, 0.3 * u(rng) - 0.15, 0.3 * u(rng))
                : Vector3d(0.4 + 0.25 * u(rng), 0.2 + 0.3 * u(rng) - (trial % 2) * 0.3, 0.05 + 0.3 * u(rng));
    const Separation exact = GeomSeparation(g, zone);
    double sampled = INFINITY;
    const std::vector<Vector3d> pts = SurfaceSamples(g, spacing);
    for (const Vector3d& p : pts) sampled = std::min(sampled, PointZoneDistance(p, zone));
    SCOPED_TRACE("trial " + std::to_string(trial) + ": exact " + std::to_string(exact.distance) +
                 ", sampled " + std::to_string(sampled));
    EXPECT_GE(sampled, exact.distance - exact.tolerance - 1e-9);
    if (exact.distance > 0.0 || zone.type == GeomType::kPlane) {
      EXPECT_LE(sampled, exact.distance + spacing);
    } else {
      // the least overlap over a spread of directions, refined by a pattern search
      const std::vector<Vector3d> coarse = SurfaceSamples(g, kCoarse);
      auto overlap = [&](const Vector3d& n) {
        double lowest = INFINITY;  // of the geom along n
        for (const Vector3d& p : coarse) lowest = std::min(lowest, n.dot(p));
        return n.dot(zone.pos) + Extent(zone, n) - lowest;
      };
      Vector3d best = dirs[0];
      double least = INFINITY;
      for (const Vector3d& n : dirs)
        if (const double o = overlap(n); o < least) least = o, best = n;
      for (double step = 0.05; step > 1e-4; step *= 0.5) {
        for (bool moved = true; moved;) {
          moved = false;
          const Vector3d t1 = best.unitOrthogonal(), t2 = best.cross(t1);
          for (const Vector3d& t : {t1, Vector3d(-t1), t2, Vector3d(-t2)}) {
            const Vector3d n = (best + step * t).normalized();
            if (const double o = overlap(n); o < least) least = o, best = n, moved = true;
          }
        }
      }
      EXPECT_LE(-exact.distance, least + kCoarse);
    }
    // the reported point lies on the geom, at the reported distance from the zone
    // (apart: on the plane of the closest approach)
    if (exact.distance > 0.0 || zone.type == GeomType::kPlane) {
      EXPECT_NEAR(PointZoneDistance(exact.point, zone), exact.distance, 1e-6 + exact.tolerance);
    }
    (exact.distance > 0.0 ? apart : overlap) += 1;
  }
  // both sides were exercised
  EXPECT_GT(apart, 5);
  EXPECT_GT(overlap, 5);
}

const GeomShape kFloorTilted = Shape(GeomType::kPlane, {0, 0, 0.05}, Vector3d::Zero(),
                                     Rot(Vector3d(1, 2, 0), 20));

// each robot geom type against the table and a tilted floor, with its own seeds
struct SampledCase {
  const char* name;
  GeomType type;
  unsigned table_seed, floor_seed;
};

class GeomSeparationSampledType : public ::testing::TestWithParam<SampledCase> {};

TEST_P(GeomSeparationSampledType, TableAndTiltedFloor) {
  CheckAgainstSampling(GetParam().type, kTable, GetParam().table_seed);
  CheckAgainstSampling(GetParam().type, kFloorTilted, GetParam().floor_seed);
}

INSTANTIATE_TEST_SUITE_P(GeomSeparationSampled, GeomSeparationSampledType,
                         ::testing::Values(SampledCase{"Sphere", GeomType::kSphere, 1, 2},
                                           SampledCase{"Capsule", GeomType::kCapsule, 3, 4},
                                           SampledCase{"Cylinder", GeomType::kCylinder, 5, 6},
                                           SampledCase{"Box", GeomType::kBox, 7, 8}),
                         [](const ::testing::TestParamInfo<SampledCase>& i) {
                           return std::string(i.param.name);
                         });

TEST(GeomSeparationSampled, RotatedZoneBox) {
  // the zone itself turned: a cabinet-like box at an angle
  const GeomShape zone = Shape(GeomType::kBox, {0.1, 0.0, 0.0}, {0.4, 0.3, 0.12},
                               Rot(Vector3d(0.3, -1, 2), 35));
  CheckAgainstSampling(GeomType::kCapsule, zone, 9);
  CheckAgainstSampling(GeomType::kCylinder, zone, 10);
  CheckAgainstSampling(GeomType::kBox, zone, 11);
}

}  // namespace
}  // namespace handjog::scenario
