#include "scenario/geom_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace handjog::scenario {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;
// sides of the prism inscribed in a cylinder for its penetration bracket
constexpr int kPrismSides = 256;
// GJK stops once its upper and lower bounds on the distance are this close
constexpr double kGjkTolerance = 1e-10;  // m
constexpr int kGjkMaxIterations = 100;

double Sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

Separation NaNSeparation() {
  Separation s;
  s.distance = kNaN;
  s.tolerance = kNaN;
  return s;
}

// a unit vector perpendicular to unit n
Vector3d Perpendicular(const Vector3d& n) {
  const Vector3d t = std::abs(n.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  return n.cross(t).normalized();
}

// the least overlap of two centrally symmetric shapes along unit n, given their
// half-extents along n and the offset of their centres
double Overlap(double extent_a, double extent_b, const Vector3d& n, const Vector3d& offset) {
  return extent_a + extent_b - std::abs(n.dot(offset));
}

// --- segment vs box ---------------------------------------------------------

// does the local segment p0 + t d, t in [0, 1], meet the box [-h, h]? (slab clipping)
bool SegmentMeetsBox(const Vector3d& p0, const Vector3d& d, const Vector3d& h) {
  double enter = 0.0, leave = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (std::abs(p0[i]) > h[i]) return false;
      continue;
    }
    double t1 = (-h[i] - p0[i]) / d[i], t2 = (h[i] - p0[i]) / d[i];
    if (t1 > t2) std::swap(t1, t2);
    enter = std::max(enter, t1);
    leave = std::min(leave, t2);
    if (enter > leave) return false;
  }
  return true;
}

// squared distance of local point p outside the box [-h, h] (0 inside)
double SquaredOutside(const Vector3d& p, const Vector3d& h) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double e = std::abs(p[i]) - h[i];
    if (e > 0.0) s += e * e;
  }
  return s;
}

// the t in [0, 1] where the local segment p0 + t d comes closest to the box [-h, h],
// for a segment that misses it: between consecutive slab crossings every axis is
// either inside its slab or beyond one face, so the squared distance is one quadratic
// there, minimised in closed form
double ClosestSegmentParameter(const Vector3d& p0, const Vector3d& d, const Vector3d& h) {
  // the crossings of the six face planes inside (0, 1), sorted, with both ends
  std::array<double, 8> ts{};
  int n = 0;
  ts[n++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (double side : {-1.0, 1.0}) {
      const double t = (side * h[i] - p0[i]) / d[i];
      if (t > 0.0 && t < 1.0) ts[n++] = t;
    }
  }
  ts[n++] = 1.0;
  // insertion sort: at most six crossings
  for (int i = 2; i < n - 1; ++i)
    for (int j = i; j > 1 && ts[j] < ts[j - 1]; --j) std::swap(ts[j], ts[j - 1]);
  double best_t = 0.0, best = kInf;
  for (int k = 0; k + 1 < n; ++k) {
    const double t0 = ts[k], t1 = ts[k + 1];
    // which face each axis is beyond on this piece (its midpoint decides)
    const Vector3d mid = p0 + 0.5 * (t0 + t1) * d;
    double num = 0.0, den = 0.0;
    for (int i = 0; i < 3; ++i) {
      double off;
      if (mid[i] > h[i])
        off = p0[i] - h[i];
      else if (mid[i] < -h[i])
        off = p0[i] + h[i];
      else
        continue;
      num += off * d[i];
      den += d[i] * d[i];
    }
    // the quadratic's vertex, kept on the piece
    const double t = den > 0.0 ? std::clamp(-num / den, t0, t1) : t0;
    const double s = SquaredOutside(p0 + t * d, h);
    if (s < best) best = s, best_t = t;
  }
  return best_t;
}

// --- GJK ----------------------------------------------------------------------

// The simplex of GJK: points w = a - b of the Minkowski difference with the
// support points a (of the first shape) and b (of the second) that made them.
struct Simplex {
  std::array<Vector3d, 4> w, a, b;
  std::array<double, 4> lambda{};  // barycentric weights of the closest point
  int n = 0;
};

// Replaces the simplex by the smallest face that holds its point closest to the
// origin and returns that point. Johnson's sub-algorithm by enumeration: every face
// whose affine closest point has non-negative weights is a candidate, the nearest wins.
Vector3d ReduceToClosest(Simplex* s) {
  double best = kInf;
  int best_mask = 1;
  std::array<double, 4> best_lambda{1.0, 0.0, 0.0, 0.0};
  for (int mask = 1; mask < (1 << s->n); ++mask) {
    std::array<int, 4> idx{};
    int k = 0;
    for (int i = 0; i < s->n; ++i)
      if (mask & (1 << i)) idx[k++] = i;
    const Vector3d& base = s->w[idx[0]];
    std::array<double, 4> lam{};
    if (k == 1) {
      lam[0] = 1.0;
    } else {
      // normal equations of min |base + sum mu_j e_j|, e_j = w_j - base
      Eigen::Matrix3d g = Eigen::Matrix3d::Identity();
      Vector3d rhs = Vector3d::Zero();
      std::array<Vector3d, 3> e;
      for (int j = 1; j < k; ++j) e[j - 1] = s->w[idx[j]] - base;
      double scale = 1.0;
      for (int i = 0; i < k - 1; ++i) {
        for (int j = 0; j < k - 1; ++j) g(i, j) = e[i].dot(e[j]);
        rhs[i] = -e[i].dot(base);
        scale *= g(i, i);
      }
      // a degenerate face (collinear or coplanar points): its sub-faces cover it
      double det;
      Vector3d mu = Vector3d::Zero();
      if (k == 2) {
        det = g(0, 0);
        if (!(det > 1e-24)) continue;
        mu[0] = rhs[0] / det;
      } else if (k == 3) {
        const Eigen::Matrix2d g2 = g.topLeftCorner<2, 2>();
        det = g2.determinant();
        if (!(det > 1e-12 * scale) || !(scale > 0.0)) continue;
        mu.head<2>() = g2.inverse() * rhs.head<2>();
      } else {
        det = g.determinant();
        if (!(det > 1e-12 * scale) || !(scale > 0.0)) continue;
        mu = g.inverse() * rhs;
      }
      lam[0] = 1.0;
      for (int j = 1; j < k; ++j) {
        lam[j] = mu[j - 1];
        lam[0] -= mu[j - 1];
      }
    }
    bool inside = true;
    for (int j = 0; j < k; ++j) inside = inside && lam[j] >= -1e-12;
    if (!inside) continue;
    Vector3d x = Vector3d::Zero();
    for (int j = 0; j < k; ++j) x += lam[j] * s->w[idx[j]];
    const double d2 = x.squaredNorm();
    if (d2 < best) {
      best = d2;
      best_mask = mask;
      best_lambda = lam;
    }
  }
  // keep only the face's vertices
  Simplex r;
  for (int i = 0; i < s->n; ++i)
    if (best_mask & (1 << i)) {
      r.w[r.n] = s->w[i];
      r.a[r.n] = s->a[i];
      r.b[r.n] = s->b[i];
      r.lambda[r.n] = std::max(0.0, best_lambda[r.n]);
      ++r.n;
    }
  *s = r;
  Vector3d v = Vector3d::Zero();
  for (int i = 0; i < s->n; ++i) v += s->lambda[i] * s->w[i];
  return v;
}

struct GjkResult {
  bool overlap = false;
  double distance = 0.0;   // upper bound (|v|)
  double gap = 0.0;        // distance minus the best lower bound
  Vector3d on_a = Vector3d::Zero(), on_b = Vector3d::Zero();
};

// Distance of two convex shapes by GJK on their support points; stops early, with
// distance = its lower bound, once that bound reaches `cutoff`.
GjkResult Gjk(const GeomShape& sa, const GeomShape& sb, double cutoff) {
  GjkResult res;
  Simplex s;
  Vector3d v = sa.pos - sb.pos;
  if (v.squaredNorm() == 0.0) v = Vector3d::UnitX();
  double lower = 0.0;
  for (int iter = 0; iter < kGjkMaxIterations; ++iter) {
    // the support point of A - B in -v
    const Vector3d a = SupportPoint(sa, -v), b = SupportPoint(sb, v);
    const Vector3d w = a - b;
    if (s.n > 0) {
      const double vn = v.norm();
      lower = std::max(lower, v.dot(w) / vn);
      if (vn - lower <= kGjkTolerance) break;
      if (lower > 0.0 && lower >= cutoff) {  // apart, and at least that far
        res.distance = lower;
        res.gap = kInf;
        return res;
      }
      // no new support point: as close as this precision gets
      bool repeated = false;
      for (int i = 0; i < s.n; ++i) repeated = repeated || (s.w[i] - w).squaredNorm() < 1e-30;
      if (repeated) break;
    }
    s.w[s.n] = w;
    s.a[s.n] = a;
    s.b[s.n] = b;
    ++s.n;
    v = ReduceToClosest(&s);
    if (s.n == 4 || v.squaredNorm() < 1e-26) {
      res.overlap = true;
      return res;
    }
  }
  res.distance = v.norm();
  res.gap = std::max(0.0, res.distance - lower);
  for (int i = 0; i < s.n; ++i) {
    res.on_a += s.lambda[i] * s.a[i];
    res.on_b += s.lambda[i] * s.b[i];
  }
  return res;
}

// --- box vs box ---------------------------------------------------------------

Separation BoxBox(const GeomShape& a, const GeomShape& b, double cutoff) {
  const Vector3d offset = a.pos - b.pos;
  // separating-axis test over the 15 axes; the least overlap is the depth, the
  // largest gap a lower bound on the distance
  // (faces first: a gap of cutoff or more along any axis ends the test)
  double depth = kInf;
  Vector3d axis = Vector3d::UnitZ();
  int k = 0;
  for (; k < 15 && -depth < cutoff; ++k) {
    Vector3d n = k < 3 ? Vector3d(a.rot.col(k))
                 : k < 6 ? Vector3d(b.rot.col(k - 3))
                         : Vector3d(a.rot.col((k - 6) / 3).cross(b.rot.col((k - 6) % 3)));
    const double len = n.norm();
    if (len < 1e-9) continue;  // parallel edges: no facet of their own
    n /= len;
    const double ov = Overlap(Extent(a, n), Extent(b, n), n, offset);
    if (ov < depth) depth = ov, axis = n.dot(offset) >= 0.0 ? n : Vector3d(-n);
  }
  Separation s;
  if (k < 15) {
    // stopped early: the least overlap so far bounds the distance from below
    // (overlapping: the depth is at most that; apart: the gap is at least that)
    s.distance = -depth;
    s.normal = depth > 0.0 ? axis : Vector3d(-axis);
    s.tolerance = kInf;
    return s;
  }
  if (depth > 0.0) {
    s.distance = -depth;
    s.normal = axis;
    s.point = SupportPoint(a, -axis);
    return s;
  }
  if (-depth >= cutoff) {
    s.distance = -depth;
    s.normal = -axis;
    s.tolerance = kInf;
    return s;
  }
  // apart: a closest pair has a point on an edge of one of the boxes. An edge whose
  // midpoint is farther from the other box than half its length plus the best so far
  // (or the cutoff) cannot be nearer: skipped
  s.distance = cutoff;
  s.tolerance = kInf;
  auto edges = [&](const GeomShape& box, const GeomShape& other, bool box_is_a) {
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      const Vector3d along = box.size[i] * box.rot.col(i);
      for (double sj : {-1.0, 1.0})
        for (double sk : {-1.0, 1.0}) {
          const Vector3d mid =
              box.pos + sj * box.size[j] * box.rot.col(j) + sk * box.size[k] * box.rot.col(k);
          if (PointBoxDistance(mid, other) - box.size[i] >= s.distance) continue;
          const Separation e = SegmentBoxSeparation(mid - along, mid + along, other);
          if (e.distance >= s.distance) continue;
          s.distance = e.distance;
          s.tolerance = 0.0;
          if (box_is_a) {
            s.point = e.point;
            s.normal = e.normal;
          } else {
            // the edge is b's: a's point is where the edge's distance ends on a
            s.point = e.point - e.distance * e.normal;
            s.normal = -e.normal;
          }
        }
    }
  };
  edges(a, b, true);
  edges(b, a, false);
  s.distance = std::max(0.0, s.distance);
  return s;
}

// --- cylinder vs box ------------------------------------------------------------

// Half-extent along unit n of the regular kPrismSides-gon prism inscribed in the
// cylinder (vertices at the angles 2 pi k / N in the cylinder's local x-y plane).
double PrismExtent(const GeomShape& c, const Vector3d& n) {
  const double nz = n.dot(c.rot.col(2));
  const double nx = n.dot(c.rot.col(0)), ny = n.dot(c.rot.col(1));
  const double rho = std::hypot(nx, ny);
  double cosine = 1.0;
  if (rho > 0.0) {
    const double step = 2.0 * kPi / kPrismSides;
    const double alpha = std::atan2(ny, nx);
    cosine = std::cos(alpha - std::round(alpha / step) * step);
  }
  return c.size[1] * std::abs(nz) + c.size[0] * rho * cosine;
}

// Nelder-Mead on the overlap of cylinder c and box b over directions near unit n0
// (a chart of the sphere: n = normalize(n0 + u t1 + v t2)). Returns the least
// overlap found and its direction in *dir.
double RefineOverlap(const GeomShape& c, const GeomShape& b, const Vector3d& n0, double step,
                     Vector3d* dir) {
  const Vector3d offset = c.pos - b.pos;
  const Vector3d t1 = Perpendicular(n0), t2 = n0.cross(t1);
  auto direction = [&](const Eigen::Vector2d& x) {
    return Vector3d((n0 + x[0] * t1 + x[1] * t2).normalized());
  };
  auto f = [&](const Eigen::Vector2d& x) {
    const Vector3d n = direction(x);
    return Overlap(Extent(c, n), Extent(b, n), n, offset);
  };
  std::array<Eigen::Vector2d, 3> p = {Eigen::Vector2d(0, 0), Eigen::Vector2d(step, 0),
                                      Eigen::Vector2d(0, step)};
  std::array<double, 3> fp = {f(p[0]), f(p[1]), f(p[2])};
  for (int iter = 0; iter < 400; ++iter) {
    // order best .. worst
    std::array<int, 3> o = {0, 1, 2};
    std::sort(o.begin(), o.end(), [&](int i, int j) { return fp[i] < fp[j]; });
    const int best = o[0], mid = o[1], worst = o[2];
    if ((p[mid] - p[best]).norm() < 1e-13 && (p[worst] - p[best]).norm() < 1e-13) break;
    const Eigen::Vector2d centre = 0.5 * (p[best] + p[mid]);
    const Eigen::Vector2d reflected = centre + (centre - p[worst]);
    const double fr = f(reflected);
    if (fr < fp[best]) {
      const Eigen::Vector2d expanded = centre + 2.0 * (centre - p[worst]);
      const double fe = f(expanded);
      if (fe < fr)
        p[worst] = expanded, fp[worst] = fe;
      else
        p[worst] = reflected, fp[worst] = fr;
    } else if (fr < fp[mid]) {
      p[worst] = reflected, fp[worst] = fr;
    } else {
      const Eigen::Vector2d contracted = centre + 0.5 * (p[worst] - centre);
      const double fc = f(contracted);
      if (fc < fp[worst]) {
        p[worst] = contracted, fp[worst] = fc;
      } else {
        // shrink toward the best
        for (int i : {mid, worst}) {
          p[i] = p[best] + 0.5 * (p[i] - p[best]);
          fp[i] = f(p[i]);
        }
      }
    }
  }
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (fp[i] < fp[best]) best = i;
  *dir = direction(p[best]);
  return fp[best];
}

Separation CylinderBox(const GeomShape& c, const GeomShape& b, double cutoff) {
  Separation s;
  const GjkResult g = Gjk(c, b, cutoff);
  if (!g.overlap) {
    s.distance = g.distance;
    s.point = g.on_a;
    s.normal = g.distance > 0.0 ? Vector3d((g.on_a - g.on_b) / g.distance) : Vector3d::UnitZ();
    s.tolerance = g.gap;
    return s;
  }
  // overlapping: the inscribed prism's exact SAT depth is the lower bound; the
  // cylinder's own overlap along each axis is an upper bound, the best three seed
  // the refinement
  const Vector3d offset = c.pos - b.pos;
  double prism_depth = kInf;
  Vector3d prism_axis = Vector3d::UnitZ();
  std::array<double, 3> seed_value = {kInf, kInf, kInf};
  std::array<Vector3d, 3> seed_dir;
  auto test = [&](Vector3d n) {
    const double len = n.norm();
    if (len < 1e-9) return;
    n /= len;
    const double eb = Extent(b, n);
    const double op = Overlap(PrismExtent(c, n), eb, n, offset);
    if (op < prism_depth) prism_depth = op, prism_axis = n;
    const double oc = Overlap(Extent(c, n), eb, n, offset);
    for (int i = 0; i < 3; ++i)
      if (oc < seed_value[i]) {
        for (int j = 2; j > i; --j) seed_value[j] = seed_value[j - 1], seed_dir[j] = seed_dir[j - 1];
        seed_value[i] = oc;
        seed_dir[i] = n;
        break;
      }
  };
  const Vector3d cx = c.rot.col(0), cy = c.rot.col(1), cz = c.rot.col(2);
  const double step = 2.0 * kPi / kPrismSides;
  for (int i = 0; i < 3; ++i) {
    test(b.rot.col(i));             // the box's faces
    test(cz.cross(b.rot.col(i)));   // side edges x box edges
  }
  test(cz);                          // the caps
  for (int k = 0; k < kPrismSides / 2; ++k) {
    // a side face's normal, and a cap edge's direction crossed with the box's edges
    const double face = (k + 0.5) * step, edge = k * step + 0.5 * kPi + 0.5 * step;
    test(std::cos(face) * cx + std::sin(face) * cy);
    const Vector3d e = std::cos(edge) * cx + std::sin(edge) * cy;
    for (int i = 0; i < 3; ++i) test(e.cross(b.rot.col(i)));
  }
  const double lower = std::max(0.0, prism_depth);
  const double grown = c.size[0] * (1.0 - std::cos(kPi / kPrismSides));
  double depth = seed_value[0];
  Vector3d axis = seed_dir[0];
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(seed_value[i])) continue;
    Vector3d dir;
    const double v = RefineOverlap(c, b, seed_dir[i], step, &dir);
    if (v < depth) depth = v, axis = dir;
  }
  // the bracket's upper side, should the refinement have stalled above it
  if (depth > lower + grown) depth = lower + grown, axis = prism_axis;
  if (axis.dot(offset) < 0.0) axis = -axis;
  s.distance = -depth;
  s.normal = axis;
  s.point = SupportPoint(c, -axis);
  s.tolerance = std::max(0.0, depth - lower);
  return s;
}

// sphere or capsule: a segment grown by the radius
Separation RoundedSegmentBox(const Vector3d& p, const Vector3d& q, double radius,
                             const GeomShape& box) {
  Separation s = SegmentBoxSeparation(p, q, box);
  s.distance -= radius;
  s.point -= radius * s.normal;
  return s;
}

}  // namespace

double Extent(const GeomShape& s, const Vector3d& n) {
  switch (s.type) {
    case GeomType::kSphere:
      return s.size[0];
    case GeomType::kCapsule:
      return s.size[1] * std::abs(n.dot(s.rot.col(2))) + s.size[0];
    case GeomType::kCylinder: {
      const double nz = n.dot(s.rot.col(2));
      return s.size[1] * std::abs(nz) + s.size[0] * std::sqrt(std::max(0.0, n.squaredNorm() - nz * nz));
    }
    case GeomType::kBox:
      return s.size[0] * std::abs(n.dot(s.rot.col(0))) + s.size[1] * std::abs(n.dot(s.rot.col(1))) +
             s.size[2] * std::abs(n.dot(s.rot.col(2)));
    case GeomType::kPlane:
      return 0.0;
  }
  return kNaN;
}

Vector3d SupportPoint(const GeomShape& s, const Vector3d& u) {
  const double len = u.norm();
  const Vector3d n = len > 0.0 ? Vector3d(u / len) : Vector3d::Zero();
  const Vector3d z = s.rot.col(2);
  switch (s.type) {
    case GeomType::kSphere:
      return s.pos + s.size[0] * n;
    case GeomType::kCapsule:
      return s.pos + Sign(n.dot(z)) * s.size[1] * z + s.size[0] * n;
    case GeomType::kCylinder: {
      const double nz = n.dot(z);
      const Vector3d side = n - nz * z;
      const double sl = side.norm();
      return s.pos + Sign(nz) * s.size[1] * z + (sl > 1e-12 ? Vector3d(s.size[0] / sl * side) : Vector3d::Zero());
    }
    case GeomType::kBox: {
      Vector3d p = s.pos;
      for (int i = 0; i < 3; ++i) p += Sign(n.dot(s.rot.col(i))) * s.size[i] * s.rot.col(i);
      return p;
    }
    case GeomType::kPlane:
      return s.pos;
  }
  return s.pos;
}

double BoundingRadius(const GeomShape& s) {
  switch (s.type) {
    case GeomType::kSphere:
      return s.size[0];
    case GeomType::kCapsule:
      return s.size[0] + s.size[1];
    case GeomType::kCylinder:
      return std::hypot(s.size[0], s.size[1]);
    case GeomType::kBox:
      return s.size.norm();
    case GeomType::kPlane:
      return kInf;
  }
  return kInf;
}

double PointBoxDistance(const Vector3d& p, const GeomShape& box) {
  const Vector3d local = box.rot.transpose() * (p - box.pos);
  double outside = 0.0, inside = -kInf;
  for (int i = 0; i < 3; ++i) {
    const double e = std::abs(local[i]) - box.size[i];
    if (e > 0.0) outside += e * e;
    inside = std::max(inside, e);
  }
  return outside > 0.0 ? std::sqrt(outside) : std::min(inside, 0.0);
}

double PlaneDistance(const GeomShape& a, const Vector3d& point, const Vector3d& normal) {
  return normal.dot(a.pos - point) - Extent(a, normal);
}

Separation PlaneSeparation(const GeomShape& a, const Vector3d& point, const Vector3d& normal) {
  Separation s;
  s.distance = normal.dot(a.pos - point) - Extent(a, normal);
  s.point = SupportPoint(a, -normal);
  s.normal = normal;
  return s;
}

Separation SegmentBoxSeparation(const Vector3d& p, const Vector3d& q, const GeomShape& box) {
  const Matrix3d rt = box.rot.transpose();
  const Vector3d p0 = rt * (p - box.pos), d = rt * (q - p);
  const Vector3d& h = box.size;
  Separation s;
  if (SegmentMeetsBox(p0, d, h)) {
    // the least overlap over the facet normals of box (+) segment (box frame)
    const Vector3d mid = p0 + 0.5 * d;
    const double dl = d.norm();
    double depth = kInf;
    Vector3d axis = Vector3d::UnitZ();
    auto test = [&](Vector3d n) {
      const double len = n.norm();
      if (len < 1e-9 * std::max(dl, 1e-300)) return;
      n /= len;
      const double ov = 0.5 * std::abs(n.dot(d)) + h.dot(n.cwiseAbs()) - std::abs(n.dot(mid));
      if (ov < depth) depth = ov, axis = n.dot(mid) >= 0.0 ? n : Vector3d(-n);
    };
    for (int i = 0; i < 3; ++i) test(Vector3d::Unit(i));
    if (dl > 0.0)
      for (int i = 0; i < 3; ++i) test(d.cross(Vector3d::Unit(i)));
    // the segment's point deepest against the axis
    const double ad = axis.dot(d);
    const double t = ad > 0.0 ? 0.0 : (ad < 0.0 ? 1.0 : 0.5);
    s.distance = depth > 0.0 ? -depth : 0.0;
    s.normal = box.rot * axis;
    s.point = box.pos + box.rot * (p0 + t * d);
    return s;
  }
  const double t = ClosestSegmentParameter(p0, d, h);
  const Vector3d on_segment = p0 + t * d;
  const Vector3d on_box = on_segment.cwiseMax(-h).cwiseMin(h);
  const Vector3d gap = on_segment - on_box;
  s.distance = gap.norm();
  s.point = box.pos + box.rot * on_segment;
  s.normal = s.distance > 0.0 ? Vector3d(box.rot * (gap / s.distance)) : Vector3d(box.rot * on_segment.normalized());
  return s;
}

Separation GeomSeparation(const GeomShape& a, const GeomShape& zone, double cutoff) {
  if (zone.type == GeomType::kPlane) return PlaneSeparation(a, zone.pos, zone.rot.col(2));
  if (zone.type != GeomType::kBox) return NaNSeparation();
  switch (a.type) {
    case GeomType::kSphere:
      return RoundedSegmentBox(a.pos, a.pos, a.size[0], zone);
    case GeomType::kCapsule: {
      const Vector3d half = a.size[1] * a.rot.col(2);
      return RoundedSegmentBox(a.pos - half, a.pos + half, a.size[0], zone);
    }
    case GeomType::kCylinder:
      return CylinderBox(a, zone, cutoff);
    case GeomType::kBox:
      return BoxBox(a, zone, cutoff);
    case GeomType::kPlane:
      break;
  }
  return NaNSeparation();
}

}  // namespace handjog::scenario
