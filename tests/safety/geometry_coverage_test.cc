// The proof that the robot's one safety geometry (models/cell_safety.yaml, shapes)
// covers the robot as MuJoCo models it (models/lab_cell.xml, read through MuJoCo):
//   - coverage: at 10^4 random poses over the full joint ranges and the fingers'
//     whole travel, every robot collision geom's surface, sampled at most 2 mm
//     apart, and a 10 mm grid through its inside (so a void between shapes inside a
//     geom would show too) lie inside the union of the shapes placed by our own
//     kinematics;
//   - excess: no point of any shape lies more than 15 mm from the geoms it covers
//     (its link's geoms; a finger's over the finger's whole travel), so the shapes
//     cannot simply be made enormous;
//   - and fixtures with one shape removed or shrunk by 10 mm fail the coverage.
// Editing the MJCF without the safety config fails here.

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/mujoco_model.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "safety/geometry.h"
#include "safety/limits.h"
#include "safety/safety_config.h"
#include "safety/safety_config_yaml.h"

namespace handjog::safety {
namespace {

using handjog::testing::kRoot;
constexpr double kSpacing = 0.002;    // m: surface samples at most this far apart
constexpr double kMaxExcess = 0.015;  // m: how far a shape may reach beyond its geoms
constexpr double kOnSurface = 1e-9;   // m: a sample on a shape's boundary is inside
constexpr double kFingerTravel = 0.04;

using Points = Eigen::Matrix3Xd;

// Samples of a geom's surface in its own frame (MuJoCo's geom_size convention),
// neighbours at most kSpacing apart.
Points SurfaceSamples(int type, const double* size) {
  std::vector<Vector3d> p;
  auto steps = [](double length) { return std::max(1, static_cast<int>(std::ceil(length / kSpacing))); };
  auto ring = [&](double r, double z) {
    if (r <= 0.0) {
      p.emplace_back(0, 0, z);
      return;
    }
    const int n = std::max(3, steps(2 * M_PI * r));
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * k / n;
      p.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  };
  auto disc = [&](double r, double z) {
    const int n = steps(r);
    for (int i = 0; i <= n; ++i) ring(r * i / n, z);
  };
  // the rings of a hemisphere of radius r about (0, 0, z0), toward `side`
  auto dome = [&](double r, double z0, double side) {
    const int n = steps(0.5 * M_PI * r);
    for (int i = 0; i <= n; ++i) {
      const double phi = 0.5 * M_PI * i / n;
      ring(r * std::cos(phi), z0 + side * r * std::sin(phi));
    }
  };
  switch (type) {
    case mjGEOM_BOX: {
      const Vector3d h(size[0], size[1], size[2]);
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        const int nb = steps(2 * h[b]), nc = steps(2 * h[c]);
        for (double side : {-1.0, 1.0})
          for (int i = 0; i <= nb; ++i)
            for (int j = 0; j <= nc; ++j) {
              Vector3d q;
              q[a] = side * h[a];
              q[b] = -h[b] + 2 * h[b] * i / nb;
              q[c] = -h[c] + 2 * h[c] * j / nc;
              p.push_back(q);
            }
      }
      break;
    }
    case mjGEOM_CYLINDER:
    case mjGEOM_CAPSULE: {
      const double r = size[0], h = size[1];
      const int nz = steps(2 * h);
      for (int i = 0; i <= nz; ++i) ring(r, -h + 2 * h * i / nz);
      if (type == mjGEOM_CYLINDER) {
        disc(r, -h);
        disc(r, h);
      } else {
        dome(r, h, 1.0);
        dome(r, -h, -1.0);
      }
      break;
    }
    case mjGEOM_SPHERE:
      dome(size[0], 0.0, 1.0);
      dome(size[0], 0.0, -1.0);
      break;
    default:
      ADD_FAILURE() << "no surface samples for geom type " << type;
  }
  Points out(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = p[i];
  return out;
}

// A grid through the inside of a geom (its own frame), 10 mm apart.
Points InteriorSamples(int type, const double* size) {
  constexpr double kGrid = 0.010;
  Vector3d h;
  if (type == mjGEOM_BOX) h = Vector3d(size[0], size[1], size[2]);
  else if (type == mjGEOM_SPHERE) h = Vector3d::Constant(size[0]);
  else h = Vector3d(size[0], size[0], size[1] + (type == mjGEOM_CAPSULE ? size[0] : 0.0));
  std::vector<Vector3d> p;
  for (double x = -h.x() + kGrid / 2; x < h.x(); x += kGrid)
    for (double y = -h.y() + kGrid / 2; y < h.y(); y += kGrid)
      for (double z = -h.z() + kGrid / 2; z < h.z(); z += kGrid) {
        const Vector3d q(x, y, z);
        const double radial = std::hypot(x, y);
        const bool in = type == mjGEOM_BOX ? true
                        : type == mjGEOM_SPHERE ? q.norm() < size[0]
                        : type == mjGEOM_CYLINDER ? radial < size[0]
                        : (q - Vector3d(0, 0, std::clamp(z, -size[1], size[1]))).norm() < size[0];
        if (in) p.push_back(q);
      }
  Points out(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = p[i];
  return out;
}

// Samples of a shape's surface in its link's frame, at most kSpacing apart.
Points ShapeSamples(const Shape& s) {
  if (s.kind == ShapeKind::kBox) {
    const double h[3] = {s.half[0], s.half[1], s.half[2]};
    Points local = SurfaceSamples(mjGEOM_BOX, h);
    return (s.axes * local).colwise() + s.center;
  }
  const Vector3d axis = s.b - s.a;
  const double len = axis.norm();
  const double size[2] = {s.radius, 0.5 * len};
  Points local = SurfaceSamples(len > 0 ? mjGEOM_CAPSULE : mjGEOM_SPHERE, size);
  const Matrix3d r = len > 0 ? Matrix3d(Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), axis / len))
                             : Matrix3d::Identity();
  return (r * local).colwise() + Vector3d(0.5 * (s.a + s.b));
}

// Distance (>= 0) of world point p from geom g as placed in d (0 inside it).
double GeomDistance(const mjModel* m, const mjData* d, int g, const Vector3d& p) {
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->geom_xmat + 9 * g);
  const Vector3d l = r.transpose() * (p - Vector3d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                                                   d->geom_xpos[3 * g + 2]));
  const double* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX: {
      const Vector3d h(s[0], s[1], s[2]);
      return (l - l.cwiseMax(-h).cwiseMin(h)).norm();
    }
    case mjGEOM_CYLINDER: {
      const double dr = std::max(0.0, std::hypot(l.x(), l.y()) - s[0]);
      const double dz = std::max(0.0, std::abs(l.z()) - s[1]);
      return std::hypot(dr, dz);
    }
    case mjGEOM_CAPSULE: {
      const double z = std::clamp(l.z(), -s[1], s[1]);
      return std::max(0.0, (l - Vector3d(0, 0, z)).norm() - s[0]);
    }
    case mjGEOM_SPHERE:
      return std::max(0.0, l.norm() - s[0]);
    default:
      return std::numeric_limits<double>::infinity();
  }
}

struct RobotGeom {
  int id = -1;
  std::string name;
  int link = -1;        // as the config counts links: -1 base .. 5
  Points samples;       // surface and inside, geom frame
};

struct Coverage {
  long points = 0;             // samples checked, summed over poses
  long uncovered = 0;          // samples outside every shape
  double worst = 0.0;          // m: the farthest an uncovered sample lies outside
  std::string worst_geom;
  int poses = 0;
};

class GeometryCoverage : public handjog::testing::LabCellTest {
 protected:
  void SetUp() override {
    LabCellTest::SetUp();
    if (HasFatalFailure()) return;
    robot_ = kinematics::RobotModel::FromUrdfFile(kRoot + "/models/irb140.urdf");
    for (int i = 0; i < kNumJoints; ++i)
      qadr_[i] = m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, ("joint_" + std::to_string(i + 1)).c_str())];
    finger_adr_[0] = m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, "finger_left")];
    finger_adr_[1] = m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, "finger_right")];
    // every collision geom of a body under base_link, with the link that carries it
    const int root = mj_name2id(m_, mjOBJ_BODY, "base_link");
    for (int g = 0; g < m_->ngeom; ++g) {
      if (!m_->geom_contype[g] && !m_->geom_conaffinity[g]) continue;
      int body = m_->geom_bodyid[g], link = -2;
      for (int b = body; b > 0; b = m_->body_parentid[b]) {
        const std::string n = mj_id2name(m_, mjOBJ_BODY, b);
        if (link == -2 && n.rfind("link_", 0) == 0) link = std::stoi(n.substr(5)) - 1;
        if (b == root) {
          if (link == -2) link = -1;
          RobotGeom rg;
          rg.id = g;
          rg.name = mj_id2name(m_, mjOBJ_GEOM, g);
          rg.link = link;
          const Points surface = SurfaceSamples(m_->geom_type[g], m_->geom_size + 3 * g);
          const Points inside = InteriorSamples(m_->geom_type[g], m_->geom_size + 3 * g);
          rg.samples.resize(3, surface.cols() + inside.cols());
          rg.samples << surface, inside;
          geoms_.push_back(rg);
          break;
        }
      }
    }
  }
  // Poses q (rad) and finger opening (m) on the twin.
  void Pose(const Vector6d& q, double opening) {
    for (int i = 0; i < kNumJoints; ++i) d_->qpos[qadr_[i]] = q[i];
    d_->qpos[finger_adr_[0]] = d_->qpos[finger_adr_[1]] = opening;
    mj_kinematics(m_, d_);
  }

  // Checks every geom's surface samples against the union of c's shapes at `poses`
  // random poses (seeded).
  Coverage Check(const SafetyConfig& c, int poses, std::uint64_t seed) {
    Coverage cov;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> opening(0.0, kFingerTravel);
    std::vector<PlacedShape> placed(c.shapes.size());
    std::vector<char> covered;
    for (int pose = 0; pose < poses; ++pose) {
      Vector6d q;
      for (int i = 0; i < kNumJoints; ++i)
        q[i] = std::uniform_real_distribution<double>(robot_.lower()[i], robot_.upper()[i])(rng);
      Pose(q, opening(rng));
      kinematics::ChainFrames f;
      kinematics::ComputeFrames(robot_, q, &f);
      for (std::size_t k = 0; k < c.shapes.size(); ++k)
        PlaceShape(c.shapes[k], LinkFrame(f, c.shapes[k].link), &placed[k]);
      for (const RobotGeom& g : geoms_) {
        const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d_->geom_xmat + 9 * g.id);
        const Vector3d t(d_->geom_xpos[3 * g.id], d_->geom_xpos[3 * g.id + 1], d_->geom_xpos[3 * g.id + 2]);
        const Eigen::Index n = g.samples.cols();
        covered.assign(static_cast<std::size_t>(n), 0);
        long left = n;
        // the geom's own link first: it covers nearly everything
        for (int pass = 0; pass < 2 && left > 0; ++pass) {
          for (std::size_t k = 0; k < c.shapes.size() && left > 0; ++k) {
            if ((c.shapes[k].link == g.link) != (pass == 0)) continue;
            left = Cover(placed[k], r, t, g.samples, &covered);
          }
        }
        cov.points += n;
        if (left == 0) continue;
        const Points w = (r * g.samples).colwise() + t;
        for (Eigen::Index i = 0; i < n; ++i) {
          if (covered[i]) continue;
          ++cov.uncovered;
          double out = std::numeric_limits<double>::infinity();
          for (const PlacedShape& s : placed) out = std::min(out, Outside(s, w.col(i)));
          if (out > cov.worst) {
            cov.worst = out;
            cov.worst_geom = g.name;
          }
        }
      }
      ++cov.poses;
    }
    return cov;
  }

  // Marks the points (geom frame, the geom at rotation r and position t) that lie
  // inside shape s, its boundary included; returns how many are still uncovered.
  static long Cover(const PlacedShape& s, const Matrix3d& r, const Vector3d& t,
                    const Points& local, std::vector<char>* covered) {
    long left = 0;
    const Eigen::Index n = local.cols();
    if (s.kind == ShapeKind::kBox) {
      // straight from the geom's frame to the box's
      const Matrix3d rot = s.axes.transpose() * r;
      const Vector3d off = s.axes.transpose() * (t - s.center);
      const Vector3d h = s.half.array() + kOnSurface;
      for (Eigen::Index i = 0; i < n; ++i) {
        char& c = (*covered)[static_cast<std::size_t>(i)];
        if (c) continue;
        const Vector3d l = rot * local.col(i) + off;
        c = std::abs(l.x()) <= h.x() && std::abs(l.y()) <= h.y() && std::abs(l.z()) <= h.z();
        left += !c;
      }
      return left;
    }
    const Vector3d u = s.p1 - s.p0;
    const double uu = u.squaredNorm();
    const Vector3d off = t - s.p0;
    const double r2 = std::pow(s.radius + kOnSurface, 2);
    for (Eigen::Index i = 0; i < n; ++i) {
      char& c = (*covered)[static_cast<std::size_t>(i)];
      if (c) continue;
      const Vector3d w = r * local.col(i) + off;
      const double along = uu > 0.0 ? std::clamp(u.dot(w) / uu, 0.0, 1.0) : 0.0;
      c = (w - along * u).squaredNorm() <= r2;
      left += !c;
    }
    return left;
  }

  // How far p lies outside shape s (<= 0 inside).
  static double Outside(const PlacedShape& s, const Vector3d& p) {
    if (s.kind == ShapeKind::kBox) {
      const Vector3d l = s.axes.transpose() * (p - s.center);
      const Vector3d o = l - l.cwiseMax(-s.half).cwiseMin(s.half);
      return o.norm() > 0 ? o.norm() : (l.cwiseAbs() - s.half).maxCoeff();
    }
    Vector3d a, b;
    return SegmentDistance(s.p0, s.p1, p, p, &a, &b) - s.radius;
  }

  kinematics::RobotModel robot_;
  std::array<int, kNumJoints> qadr_{};
  std::array<int, 2> finger_adr_{};
  std::vector<RobotGeom> geoms_;
};

SafetyConfig Cell() { return LoadSafetyConfig(kRoot + "/models/cell_safety.yaml"); }

TEST_F(GeometryCoverage, EveryRobotGeomLiesInsideTheShapesAtTenThousandPoses) {
  // the robot has the geoms the config mirrors
  ASSERT_EQ(geoms_.size(), 13u);
  const Coverage cov = Check(Cell(), 10000, 1);
  std::printf("coverage: %ld surface samples over %d poses, %ld outside every shape\n", cov.points,
              cov.poses, cov.uncovered);
  EXPECT_EQ(cov.uncovered, 0) << "deepest outside: " << cov.worst * 1e3 << " mm of " << cov.worst_geom;
  EXPECT_GT(cov.points, 10000L * 200000L);
}

TEST_F(GeometryCoverage, NoShapeReachesMoreThanFifteenMillimetresBeyondItsGeoms) {
  const SafetyConfig c = Cell();
  kinematics::ChainFrames f;
  kinematics::ComputeFrames(robot_, Vector6d::Zero(), &f);
  // a finger's geoms over its whole travel, 0.5 mm steps
  std::vector<mjData*> travel;
  for (int i = 0; i <= 80; ++i) {
    mjData* d = mj_makeData(m_);
    d->qpos[finger_adr_[0]] = d->qpos[finger_adr_[1]] = kFingerTravel * i / 80;
    mj_kinematics(m_, d);
    travel.push_back(d);
  }
  std::map<std::string, double> geom_excess;   // per geom, the farthest shape point it is nearest to
  double worst = 0.0;
  std::string worst_shape;
  for (const Shape& s : c.shapes) {
    // the shape's surface in the base frame at q = 0, where the geoms are placed
    const Isometry3d frame = LinkFrame(f, s.link);
    const Points samples = (frame.linear() * ShapeSamples(s)).colwise() + frame.translation();
    double shape_excess = 0.0;
    int covering = 0;
    for (Eigen::Index i = 0; i < samples.cols(); ++i) {
      const Vector3d x = samples.col(i);
      double best = std::numeric_limits<double>::infinity();
      std::string nearest;
      for (const RobotGeom& g : geoms_) {
        if (g.link != s.link) continue;
        ++covering;
        const bool finger = std::string(mj_id2name(m_, mjOBJ_BODY, m_->geom_bodyid[g.id])).rfind("finger", 0) == 0;
        double dist = std::numeric_limits<double>::infinity();
        for (mjData* d : travel) {
          dist = std::min(dist, GeomDistance(m_, d, g.id, x));
          if (!finger) break;
        }
        if (dist < best) {
          best = dist;
          nearest = g.name;
        }
      }
      shape_excess = std::max(shape_excess, best);
      geom_excess[nearest] = std::max(geom_excess[nearest], best);
    }
    ASSERT_GT(covering, 0) << s.name << " covers no geom of its link";
    EXPECT_LE(shape_excess, kMaxExcess) << s.name << " reaches " << shape_excess * 1e3 << " mm beyond its geoms";
    if (shape_excess > worst) {
      worst = shape_excess;
      worst_shape = s.name;
    }
  }
  for (mjData* d : travel) mj_deleteData(d);
  std::printf("excess per geom (mm):");
  for (const auto& [name, e] : geom_excess) std::printf(" %s %.1f", name.c_str(), e * 1e3);
  std::printf("\nworst shape: %s %.1f mm\n", worst_shape.c_str(), worst * 1e3);
  // every geom is nearest to some shape point
  EXPECT_EQ(geom_excess.size(), geoms_.size());
}

// The proof can fail: one shape removed, or shrunk by 10 mm.
TEST_F(GeometryCoverage, ARemovedOrShrunkShapeLeavesItsGeomUncovered) {
  SafetyConfig removed = Cell();
  removed.shapes.erase(std::remove_if(removed.shapes.begin(), removed.shapes.end(),
                                      [](const Shape& s) { return s.name == "link_3"; }),
                       removed.shapes.end());
  Coverage cov = Check(removed, 50, 2);
  EXPECT_GT(cov.uncovered, 0);
  EXPECT_EQ(cov.worst_geom, "link_3");

  SafetyConfig thin = Cell();
  for (Shape& s : thin.shapes)
    if (s.name == "link_3") s.radius -= 0.010;
  cov = Check(thin, 50, 3);
  EXPECT_GT(cov.uncovered, 0);
  EXPECT_EQ(cov.worst_geom, "link_3");
  EXPECT_NEAR(cov.worst, 0.010, 1e-3);

  SafetyConfig short_box = Cell();
  for (Shape& s : short_box.shapes)
    if (s.name == "link_2") s.half.z() -= 0.005;   // 10 mm shorter
  cov = Check(short_box, 50, 4);
  EXPECT_GT(cov.uncovered, 0);
  EXPECT_EQ(cov.worst_geom, "link_2");

  SafetyConfig one_box = Cell();   // link_1's column with a point of its star missing
  one_box.shapes.erase(std::remove_if(one_box.shapes.begin(), one_box.shapes.end(),
                                      [](const Shape& s) { return s.name == "link_1#2"; }),
                       one_box.shapes.end());
  cov = Check(one_box, 50, 5);
  EXPECT_GT(cov.uncovered, 0);
  EXPECT_EQ(cov.worst_geom, "link_1");
}

}  // namespace
}  // namespace handjog::safety
