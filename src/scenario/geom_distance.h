#pragma once
// Signed distances between the convex shapes MuJoCo models (sphere, capsule,
// cylinder, box) and what a robot must keep out of: planes (the virtual walls, plane
// geoms such as the floor) and boxes (furniture, objects). Pure geometry for the
// scenario's ground truth: no MuJoCo types (the caller fills GeomShape from
// geom_type / geom_xpos / geom_xmat / geom_size), no allocation, no exceptions;
// every function is real-time safe.
//
// Conventions: world frame, metres. A signed distance is the Euclidean gap when the
// two sets are apart, 0 when they touch, and -(penetration depth) when they overlap:
// minus the length of the shortest translation that separates them.
//
// How exact each pair is (Separation::tolerance says it per call):
//   any shape vs plane         exact, closed form: n.c - extent(n) with the shape's
//                              support extent, e.g. box sum h_i |n.a_i|, cylinder
//                              h |n.z| + r sqrt(1 - (n.z)^2), capsule h |n.z| + r
//   sphere, capsule vs box     exact. A capsule is a segment grown by its radius (a
//                              sphere a segment of length 0). Apart: the squared
//                              distance of the segment to the box is one quadratic
//                              between consecutive crossings of the box's slabs,
//                              minimised in closed form on each piece. Overlapping:
//                              the separating-axis minimum over the facet normals of
//                              box (+) segment (3 face normals, 3 segment x edge).
//   box vs box                 exact. Overlapping: separating-axis theorem over all
//                              15 axes (the facet normals of the Minkowski difference
//                              are among them, so the least overlap is the depth).
//                              Apart: a closest pair always has a point on an edge of
//                              one box, so the distance is the least of the 24 edge-box
//                              distances above (SAT's separation is only a bound).
//   cylinder vs box, apart     GJK on the support functions, stopped by its duality
//                              gap: within 1e-10 m (tolerance reports the gap).
//   cylinder vs box, overlap   bracketed, then refined. The regular 256-gon prism
//                              inscribed in the cylinder is a polytope: its depth by
//                              SAT (7 + 2 x 256 axes) is exact and a lower bound; the
//                              cylinder lies within that prism grown by
//                              d = r (1 - cos(pi / 256)), so the depth is at most the
//                              prism's + d (7.5e-5 r: 3 um for r = 40 mm). The
//                              cylinder's own support-function overlap is then
//                              minimised by Nelder-Mead from the best axes; every
//                              value it finds is an upper bound. The result is the
//                              least upper bound, tolerance the bracket left
//                              (<= d, typically about d: the lower side stays the
//                              prism's).

#include <limits>

#include "core/types.h"

namespace handjog::scenario {

enum class GeomType { kSphere, kCapsule, kCylinder, kBox, kPlane };

// A convex geom in the world frame.
struct GeomShape {
  GeomType type = GeomType::kSphere;
  Vector3d pos = Vector3d::Zero();      // m, centre (plane: a point on it)
  Matrix3d rot = Matrix3d::Identity();  // columns: the geom's local axes in world
  // m, MuJoCo's geom_size: sphere (r), capsule (r, half-length of the segment along
  // local z), cylinder (r, half-height along local z), box (half-sizes along local
  // x, y, z), plane (unused: a half-space whose local +z points out of the solid)
  Vector3d size = Vector3d::Zero();
};

// The signed distance of a shape ("a", the robot geom) to a zone, and where.
struct Separation {
  double distance = 0.0;   // m, > 0 apart, 0 touching, -(depth) overlapping
  // m, world: the point of `a` closest to the zone when apart; when overlapping, the
  // point of `a` deepest along `normal` (the support point in -normal)
  Vector3d point = Vector3d::Zero();
  // unit, world: the direction that moves `a` away from the zone (apart: from the
  // zone's closest point toward `point`; overlapping: the direction of the least
  // separating translation)
  Vector3d normal = Vector3d::UnitZ();
  double tolerance = 0.0;  // m, |distance - exact| <= tolerance (0: exact)
};

// Half the extent of a centrally symmetric shape along unit direction n: the support
// function relative to its centre (sphere, capsule, cylinder, box; 0 for a plane).
double Extent(const GeomShape& s, const Vector3d& n);

// The point of the shape farthest along unit direction u (the support point); on a
// tie (a face or an edge facing u) the centre of that face or edge.
Vector3d SupportPoint(const GeomShape& s, const Vector3d& u);

// Radius of the smallest sphere about pos that holds the shape (MuJoCo's
// geom_rbound); infinite for a plane.
double BoundingRadius(const GeomShape& s);

// Signed distance of a point to a box (> 0 outside: Euclidean; < 0 inside: minus
// the distance to the nearest face).
double PointBoxDistance(const Vector3d& p, const GeomShape& box);

// Signed distance of a sphere, capsule, cylinder or box to the plane through
// `point` with unit normal `normal` pointing into the safe side (> 0 on it). Exact.
Separation PlaneSeparation(const GeomShape& a, const Vector3d& point, const Vector3d& normal);
// The same distance alone (no support point): n.(c - point) - Extent(a, n).
double PlaneDistance(const GeomShape& a, const Vector3d& point, const Vector3d& normal);

// Signed distance of segment [p, q] to a box (exact, see above).
Separation SegmentBoxSeparation(const Vector3d& p, const Vector3d& q, const GeomShape& box);

// Signed distance of robot geom `a` (sphere, capsule, cylinder, box) to obstacle
// `zone` (box, or plane: the half-space behind it). Precondition: those types;
// otherwise distance is NaN. A caller that only needs pairs nearer than `cutoff`
// may pass it: when the pair is at least that far apart, the result may stop at a
// lower bound (distance >= cutoff, tolerance infinite, point and normal unset),
// which saves the exact work (box vs box: SAT's gap; cylinder: GJK's bound).
Separation GeomSeparation(const GeomShape& a, const GeomShape& zone,
                          double cutoff = std::numeric_limits<double>::infinity());

}  // namespace handjog::scenario
