#include "kinematics/kinematics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "common/mujoco_model.h"
#include "kinematics/robot_model.h"

namespace handjog::kinematics {
namespace {

using handjog::testing::FailOnMujocoWarning;
using handjog::testing::IdOf;
using handjog::testing::LoadMjcf;

constexpr double kPi = 3.14159265358979323846;
constexpr int kSamples = 1000;
constexpr unsigned kSeed = 140;

RobotModel Irb140() {
  return RobotModel::FromUrdfFile(handjog::testing::kRoot + "/models/irb140.urdf");
}

Vector6d RandomConfiguration(const RobotModel& model, std::mt19937* rng) {
  Vector6d q;
  for (int i = 0; i < kNumJoints; ++i) {
    std::uniform_real_distribution<double> u(model.lower()[i], model.upper()[i]);
    q[i] = u(*rng);
  }
  return q;
}

Isometry3d SitePose(const mjData* d, int site) {
  Isometry3d t = Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    t.translation()[r] = d->site_xpos[3 * site + r];
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = d->site_xmat[9 * site + 3 * r + c];
  }
  return t;
}

double RotationDistance(const Matrix3d& a, const Matrix3d& b) {
  return RotationError(a, b).norm();
}

// compares our FK and Jacobian with MuJoCo's on one MJCF file, over seeded samples
struct Comparison {
  double max_tcp_pos = 0, max_tcp_rot = 0, max_tool0_pos = 0, max_tool0_rot = 0;
  double max_jac_lin = 0, max_jac_ang = 0;
};

Comparison CompareWithMujoco(const std::string& file, int samples) {
  FailOnMujocoWarning no_warnings;
  const RobotModel model = Irb140();
  auto mj = LoadMjcf(file);
  Comparison out;
  EXPECT_TRUE(mj.model) << mj.load_error;
  if (!mj.model) return out;
  const mjModel* m = mj.model.get();
  mjData* d = mj.data.get();
  int qadr[kNumJoints], dadr[kNumJoints];
  for (int i = 0; i < kNumJoints; ++i) {
    const std::string name = "joint_" + std::to_string(i + 1);
    const int j = IdOf(m, mjOBJ_JOINT, name.c_str());
    qadr[i] = m->jnt_qposadr[j];
    dadr[i] = m->jnt_dofadr[j];
  }
  const int tcp = IdOf(m, mjOBJ_SITE, "tcp");
  const int tool0 = IdOf(m, mjOBJ_SITE, "tool0");
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);

  std::mt19937 rng(kSeed);
  for (int s = 0; s < samples; ++s) {
    const Vector6d q = RandomConfiguration(model, &rng);
    for (int i = 0; i < kNumJoints; ++i) d->qpos[qadr[i]] = q[i];
    mj_kinematics(m, d);
    mj_comPos(m, d);

    ChainFrames f;
    ComputeFrames(model, q, &f);
    const Isometry3d mj_tcp = SitePose(d, tcp), mj_tool0 = SitePose(d, tool0);
    out.max_tcp_pos = std::max(out.max_tcp_pos, (f.tcp.translation() - mj_tcp.translation()).norm());
    out.max_tcp_rot = std::max(out.max_tcp_rot, RotationDistance(f.tcp.linear(), mj_tcp.linear()));
    out.max_tool0_pos =
        std::max(out.max_tool0_pos, (f.tool0.translation() - mj_tool0.translation()).norm());
    out.max_tool0_rot =
        std::max(out.max_tool0_rot, RotationDistance(f.tool0.linear(), mj_tool0.linear()));
    EXPECT_TRUE(TcpPose(model, q).isApprox(f.tcp, 0.0));

    const Matrix6d jac = JacobianFromFrames(model, f);
    mj_jacSite(m, d, jacp.data(), jacr.data(), tcp);
    for (int i = 0; i < kNumJoints; ++i) {
      for (int r = 0; r < 3; ++r) {
        out.max_jac_lin = std::max(out.max_jac_lin, std::abs(jac(r, i) - jacp[r * m->nv + dadr[i]]));
        out.max_jac_ang =
            std::max(out.max_jac_ang, std::abs(jac(3 + r, i) - jacr[r * m->nv + dadr[i]]));
      }
    }
  }
  return out;
}

TEST(KinematicsTest, ForwardKinematicsMatchesMujocoRobot) {
  const Comparison c = CompareWithMujoco("irb140.xml", kSamples);
  RecordProperty("max_tcp_pos_error_m", std::to_string(c.max_tcp_pos));
  std::printf("irb140.xml over %d samples: tcp %.3g m %.3g rad, tool0 %.3g m %.3g rad, "
              "jacobian %.3g lin %.3g ang\n",
              kSamples, c.max_tcp_pos, c.max_tcp_rot, c.max_tool0_pos, c.max_tool0_rot,
              c.max_jac_lin, c.max_jac_ang);
  EXPECT_LT(c.max_tcp_pos, 1e-9);
  EXPECT_LT(c.max_tcp_rot, 1e-9);
  EXPECT_LT(c.max_tool0_pos, 1e-9);
  EXPECT_LT(c.max_tool0_rot, 1e-9);
  EXPECT_LT(c.max_jac_lin, 1e-9);
  EXPECT_LT(c.max_jac_ang, 1e-9);
}

TEST(KinematicsTest, ForwardKinematicsMatchesMujocoLabCell) {
  const Comparison c = CompareWithMujoco("lab_cell.xml", kSamples);
  std::printf("lab_cell.xml over %d samples: tcp %.3g m %.3g rad\n", kSamples, c.max_tcp_pos,
              c.max_tcp_rot);
  EXPECT_LT(c.max_tcp_pos, 1e-9);
  EXPECT_LT(c.max_tcp_rot, 1e-9);
  EXPECT_LT(c.max_tool0_pos, 1e-9);
  EXPECT_LT(c.max_tool0_rot, 1e-9);
  EXPECT_LT(c.max_jac_lin, 1e-9);
  EXPECT_LT(c.max_jac_ang, 1e-9);
}

TEST(KinematicsTest, JacobianMatchesCentralDifferences) {
  const RobotModel model = Irb140();
  std::mt19937 rng(kSeed + 1);
  const double h = 1e-6;
  double max_lin = 0, max_ang = 0;
  for (int s = 0; s < kSamples; ++s) {
    const Vector6d q = RandomConfiguration(model, &rng);
    const Matrix6d jac = TcpJacobian(model, q);
    for (int i = 0; i < kNumJoints; ++i) {
      Vector6d plus = q, minus = q;
      plus[i] += h;
      minus[i] -= h;
      const Isometry3d tp = TcpPose(model, plus), tm = TcpPose(model, minus);
      const Vector3d lin = (tp.translation() - tm.translation()) / (2 * h);
      const Vector3d ang = RotationError(tm.linear(), tp.linear()) / (2 * h);
      max_lin = std::max(max_lin, (lin - jac.block<3, 1>(0, i)).norm());
      max_ang = std::max(max_ang, (ang - jac.block<3, 1>(3, i)).norm());
    }
  }
  std::printf("finite differences over %d samples: %.3g lin %.3g ang\n", kSamples, max_lin,
              max_ang);
  EXPECT_LT(max_lin, 1e-6);
  EXPECT_LT(max_ang, 1e-6);
}

TEST(KinematicsTest, PointJacobianMatchesTcpJacobian) {
  const RobotModel model = Irb140();
  const Vector6d q = (Vector6d() << 0.3, 0.2, -0.5, 0.4, 0.8, -0.3).finished();
  ChainFrames f;
  ComputeFrames(model, q, &f);
  const Matrix6d jac = JacobianFromFrames(model, f);
  const auto tcp = PointJacobian(model, f, 5, f.tcp.translation());
  EXPECT_TRUE(tcp.isApprox(jac.topRows<3>(), 1e-15));
  // a point on link 2 moves with joints 1 and 2 only
  const Vector3d elbow = f.joint[2].translation();
  const auto on_link2 = PointJacobian(model, f, 1, elbow);
  EXPECT_TRUE(on_link2.rightCols<4>().isZero(0.0));
  EXPECT_GT(on_link2.col(1).norm(), 0.3);
  EXPECT_NEAR(on_link2.col(1).norm(), 0.360, 1e-12);
}

TEST(KinematicsTest, DampedLeastSquaresInvertsAtRegularPose) {
  const RobotModel model = Irb140();
  const Vector6d q = (Vector6d() << 0.3, 0.2, -0.5, 0.4, 0.8, -0.3).finished();
  const Matrix6d jac = TcpJacobian(model, q);
  const Vector6d twist = (Vector6d() << 0.1, -0.05, 0.2, 0.3, -0.1, 0.05).finished();
  const Vector6d qd = DampedLeastSquares(jac, twist, 0.0);
  EXPECT_LT((jac * qd - twist).norm(), 1e-9);
  // damping shrinks the joint speed
  EXPECT_LT(DampedLeastSquares(jac, twist, 0.1).norm(), qd.norm());
  EXPECT_GT(MinSingularValue(jac), 0.01);
}

TEST(KinematicsTest, DampedLeastSquaresStaysBoundedAtSingularity) {
  const RobotModel model = Irb140();
  const Matrix6d jac = TcpJacobian(model, Vector6d::Zero());  // joint 5 = 0
  const Vector6d twist = (Vector6d() << 0, 0, 0, 0, 0, 1).finished();
  const Vector6d qd = DampedLeastSquares(jac, twist, 0.05);
  EXPECT_TRUE(qd.allFinite());
  EXPECT_LT(qd.norm(), 1.0 / 0.05);
}

TEST(KinematicsTest, MinSingularValueAtSingularities) {
  const RobotModel model = Irb140();
  // wrist: joint 5 = 0 aligns axes 4 and 6
  Vector6d q = (Vector6d() << 0.3, 0.2, -0.5, 0.4, 0.0, -0.3).finished();
  EXPECT_LT(MinSingularValue(TcpJacobian(model, q)), 1e-12);
  // elbow: joint 3 = -90 deg puts the forearm in line with the upper arm
  q << 0.3, 0.2, -kPi / 2, 0.4, 0.8, -0.3;
  ChainFrames f;
  ComputeFrames(model, q, &f);
  const Vector3d upper = f.joint[2].translation() - f.joint[1].translation();
  const Vector3d fore = f.joint[4].translation() - f.joint[2].translation();
  EXPECT_NEAR(upper.normalized().dot(fore.normalized()), 1.0, 1e-15);
  EXPECT_LT(MinSingularValue(TcpJacobian(model, q)), 1e-12);
  // away from all three
  q << 0.3, 0.2, -0.5, 0.4, 0.8, -0.3;
  EXPECT_GT(MinSingularValue(TcpJacobian(model, q)), 0.01);
}

TEST(KinematicsTest, ShoulderSingularity) {
  const RobotModel model = Irb140();
  // wrist centre on axis 1: 0.070 + 0.360 sin q2 + 0.380 cos(q2 + q3) = 0
  const double q2 = -0.4;
  const double q3 = -std::acos(-(0.070 + 0.360 * std::sin(q2)) / 0.380) - q2;
  const Vector6d q = (Vector6d() << 0.3, q2, q3, 0.4, 0.8, -0.3).finished();
  ChainFrames f;
  ComputeFrames(model, q, &f);
  EXPECT_NEAR(std::hypot(f.joint[4].translation().x(), f.joint[4].translation().y()), 0.0,
              1e-15);
  EXPECT_LT(MinSingularValue(TcpJacobian(model, q)), 1e-12);
}

TEST(KinematicsTest, RotationErrorExactValues) {
  const Matrix3d from = Eigen::AngleAxisd(0.4, Vector3d::UnitX()).toRotationMatrix();
  const Matrix3d step = Eigen::AngleAxisd(0.3, Vector3d::UnitZ()).toRotationMatrix();
  const Vector3d e = RotationError(from, step * from);
  EXPECT_NEAR((e - Vector3d(0, 0, 0.3)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(RotationError(from, from).isZero(0.0));
  // close to a half turn the shortest rotation is returned
  const Matrix3d half = Eigen::AngleAxisd(kPi - 1e-6, Vector3d::UnitY()).toRotationMatrix();
  EXPECT_NEAR(RotationError(Matrix3d::Identity(), half).norm(), kPi - 1e-6, 1e-9);
}

TEST(KinematicsTest, AnalyticIkReproducesPoses) {
  const RobotModel model = Irb140();
  std::mt19937 rng(kSeed + 2);
  double max_pos = 0, max_rot = 0;
  int total = 0, original_found = 0;
  for (int s = 0; s < kSamples; ++s) {
    const Vector6d q = RandomConfiguration(model, &rng);
    const Isometry3d target = TcpPose(model, q);
    std::array<Vector6d, 8> sol;
    const int n = AnalyticIk(model, target, &sol);
    ASSERT_GE(n, 1) << q.transpose();
    total += n;
    bool found = false;
    for (int k = 0; k < n; ++k) {
      const Isometry3d t = TcpPose(model, sol[k]);
      max_pos = std::max(max_pos, (t.translation() - target.translation()).norm());
      max_rot = std::max(max_rot, RotationDistance(t.linear(), target.linear()));
      EXPECT_TRUE((sol[k].array() >= model.lower().array()).all());
      EXPECT_TRUE((sol[k].array() <= model.upper().array()).all());
      bool same = true;
      for (int i = 0; i < kNumJoints; ++i) {
        same = same && std::abs(std::remainder(sol[k][i] - q[i], 2 * kPi)) < 1e-6;
      }
      found = found || same;
    }
    original_found += found ? 1 : 0;
  }
  std::printf("analytic IK over %d poses: %d solutions, original found %d, max %.3g m %.3g rad\n",
              kSamples, total, original_found, max_pos, max_rot);
  EXPECT_LT(max_pos, 1e-9);
  EXPECT_LT(max_rot, 1e-9);
  EXPECT_EQ(original_found, kSamples);
}

TEST(KinematicsTest, AnalyticIkOutOfReach) {
  const RobotModel model = Irb140();
  Isometry3d far = TcpPose(model, Vector6d::Zero());
  far.translation() = Vector3d(2.0, 0, 0.5);
  std::array<Vector6d, 8> sol;
  EXPECT_EQ(AnalyticIk(model, far, &sol), 0);
}

}  // namespace
}  // namespace handjog::kinematics

namespace handjog::kinematics {
namespace {

// the control cycle's fast smallest singular value agrees with the SVD's
TEST(MinSingularValueFast, AgreesWithTheSvd) {
  const RobotModel m = RobotModel::FromUrdfFile(handjog::testing::kRoot + "/models/irb140.urdf");
  std::mt19937 rng(11);
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    Vector6d q;
    for (int j = 0; j < kNumJoints; ++j)
      q[j] = std::uniform_real_distribution<double>(m.lower()[j], m.upper()[j])(rng);
    const Matrix6d jac = TcpJacobian(m, q);
    worst = std::max(worst, std::abs(MinSingularValueFast(jac) - MinSingularValue(jac)));
  }
  EXPECT_LT(worst, 1e-6);
  // at the wrist singularity both are (near) zero
  Vector6d wrist;
  wrist << 0.2, 0.3, -0.4, 0.5, 0.0, 0.1;
  EXPECT_LT(MinSingularValueFast(TcpJacobian(m, wrist)), 1e-7);
}

}  // namespace
}  // namespace handjog::kinematics

namespace handjog::kinematics {
namespace {

// The cycle's shortcuts give what the plain forms give, at random poses.

// a value in [-1, 1] from std::rand
double Uniform() { return 2.0 * std::rand() / RAND_MAX - 1.0; }
Vector3d RandomVector() {
  const double x = Uniform(), y = Uniform(), z = Uniform();
  return Vector3d(x, y, z);
}

// fn(frames, screws) at 200 random poses (+-2.5 rad a joint) drawn from `seed`
template <class Fn>
void AtRandomPoses(const RobotModel& model, unsigned seed, Fn fn) {
  std::srand(seed);
  for (int trial = 0; trial < 200; ++trial) {
    Vector6d q;
    for (int i = 0; i < kNumJoints; ++i) q[i] = 2.5 * Uniform();
    ChainFrames f;
    ComputeFrames(model, q, &f);
    JointScrews s;
    ComputeScrews(model, f, &s);
    fn(f, s);
  }
}

TEST(KinematicsShortcuts, PointGradientIsThePointJacobianAlongTheNormal) {
  const RobotModel model = Irb140();
  AtRandomPoses(model, 7, [&](const ChainFrames& f, const JointScrews& s) {
    const Vector3d p = RandomVector();
    const Vector3d n = RandomVector().normalized();
    for (int link = -1; link < kNumJoints; ++link) {
      const Vector6d plain = PointJacobian(model, f, link, p).transpose() * n;
      EXPECT_LT((PointGradient(s, link, p, n) - plain).norm(), 1e-13) << "link " << link;
    }
  });
}

TEST(KinematicsShortcuts, PlaneGradientIsPointGradientAtEveryPoint) {
  const RobotModel model = Irb140();
  AtRandomPoses(model, 13, [&](const ChainFrames& f, const JointScrews& s) {
    const Vector3d n = RandomVector().normalized();
    for (int link = -1; link < kNumJoints; ++link) {
      PlaneGradient rows;
      rows.rows.setConstant(7.0);   // stale rows of another link must not survive
      rows.offset.setConstant(7.0);
      ComputePlaneGradient(s, link, n, &rows);
      // one set of rows serves every point of the link
      for (int point = 0; point < 4; ++point) {
        const Vector3d p = RandomVector();
        const Vector6d plain = PointJacobian(model, f, link, p).transpose() * n;
        EXPECT_LT((rows.At(p) - plain).norm(), 1e-13) << "link " << link;
        EXPECT_LT((rows.At(p) - PointGradient(s, link, p, n)).norm(), 1e-13) << "link " << link;
      }
    }
  });
}

TEST(KinematicsShortcuts, ThreeTwistsAtOnceEqualThreeSolves) {
  const RobotModel model = Irb140();
  const Vector6d q = (Vector6d() << 0.3, 0.2, -0.5, 0.4, 0.8, -0.3).finished();
  const Matrix6d jac = TcpJacobian(model, q);
  Eigen::Matrix<double, 6, 3> twists = Eigen::Matrix<double, 6, 3>::Random();
  for (double lambda : {0.0, 0.01, 0.05}) {
    const Eigen::Matrix<double, 6, 3> all = DampedLeastSquares(jac, twists, lambda);
    for (int c = 0; c < 3; ++c)
      EXPECT_LT((all.col(c) - DampedLeastSquares(jac, Vector6d(twists.col(c)), lambda)).norm(), 1e-12);
  }
  // a singular Jacobian without damping takes the LU route and stays what it was
  Matrix6d singular = TcpJacobian(model, Vector6d::Zero());
  const Vector6d twist = (Vector6d() << 0, 0, 0, 0, 0, 1).finished();
  EXPECT_TRUE(DampedLeastSquares(singular, twist, 0.05).allFinite());
}

TEST(KinematicsShortcuts, OneFactorisationSolvesAsDampedLeastSquares) {
  const RobotModel model = Irb140();
  const Vector6d q = (Vector6d() << 0.3, 0.2, -0.5, 0.4, 0.8, -0.3).finished();
  const Matrix6d jac = TcpJacobian(model, q);
  const Vector6d twist = (Vector6d() << 0.1, -0.2, 0.05, 0.3, 0.0, -0.1).finished();
  Eigen::Matrix<double, 6, 3> unit = Eigen::Matrix<double, 6, 3>::Zero();
  unit.topRows<3>().setIdentity();
  DampedSolver solver;
  EXPECT_FALSE(solver.FactoredFor(jac));
  for (double lambda : {0.0, 0.01, 0.05}) {
    solver.Factor(jac, lambda);
    EXPECT_TRUE(solver.FactoredFor(jac, lambda));
    EXPECT_FALSE(solver.FactoredFor(jac, lambda + 0.001));
    // the same operations: bitwise what the one-shot forms give
    EXPECT_EQ(solver.Solve(twist), DampedLeastSquares(jac, twist, lambda));
    EXPECT_EQ(solver.Solve(unit), DampedLeastSquares(jac, unit, lambda));
  }
  // another Jacobian is not this factorisation's, nor is anything after Clear
  EXPECT_FALSE(solver.FactoredFor(TcpJacobian(model, Vector6d::Zero())));
  solver.Clear();
  EXPECT_FALSE(solver.FactoredFor(jac));
  // a singular Jacobian without damping: the LU route, as DampedLeastSquares (both
  // give the same values, NaN where the LU divides by a zero pivot)
  const Matrix6d singular = TcpJacobian(model, Vector6d::Zero());
  solver.Factor(singular, 0.0);
  const Vector6d kept = solver.Solve(twist), fresh = DampedLeastSquares(singular, twist, 0.0);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(std::isnan(kept[i]), std::isnan(fresh[i])) << i;
    if (!std::isnan(fresh[i])) {
      EXPECT_EQ(kept[i], fresh[i]) << i;
    }
  }
}

TEST(KinematicsShortcuts, SingularValuesAboveAgreesWithTheSvd) {
  const RobotModel model = Irb140();
  std::srand(11);
  int near = 0, far = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Vector6d q;
    for (int i = 0; i < kNumJoints; ++i) q[i] = 2.5 * (2.0 * std::rand() / RAND_MAX - 1.0);
    // a third of the poses on the wrist's or the elbow's singular band
    if (trial % 3 == 1) q[4] = 0.02 * (2.0 * std::rand() / RAND_MAX - 1.0);
    if (trial % 3 == 2) q[2] = -M_PI / 2 + 0.02 * (2.0 * std::rand() / RAND_MAX - 1.0);
    const Matrix6d jac = TcpJacobian(model, q);
    const double sigma = MinSingularValue(jac);
    for (double onset : {0.01, 0.04, 0.1}) {
      if (std::abs(sigma - onset) < 1e-9) continue;  // too close to call either way
      EXPECT_EQ(SingularValuesAbove(jac, onset), sigma > onset) << "sigma " << sigma << " onset " << onset;
      (sigma > onset ? far : near) += 1;
    }
  }
  EXPECT_GT(near, 100);   // both sides were really tried
  EXPECT_GT(far, 100);
}

}  // namespace
}  // namespace handjog::kinematics
