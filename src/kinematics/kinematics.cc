#include "kinematics/kinematics.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace handjog::kinematics {
namespace {

constexpr double kPi = 3.14159265358979323846;

// r <- r * Rot(axis, q). The IRB 140's axes are the frame's own x, y or z, where
// the product only mixes two columns of r; any other axis takes the general path.
void RotateAboutAxis(const Vector3d& axis, double q, Matrix3d* r) {
  const double c = std::cos(q), s = std::sin(q);
  int a = -1, b = -1;  // the two columns mixed, (a, b) = (y, z), (z, x) or (x, y)
  if (axis == Vector3d::UnitX()) {
    a = 1, b = 2;
  } else if (axis == Vector3d::UnitY()) {
    a = 2, b = 0;
  } else if (axis == Vector3d::UnitZ()) {
    a = 0, b = 1;
  }
  if (a < 0) {
    *r = *r * Eigen::AngleAxisd(q, axis).toRotationMatrix();
    return;
  }
  const Vector3d ca = r->col(a), cb = r->col(b);
  r->col(a) = c * ca + s * cb;
  r->col(b) = c * cb - s * ca;
}

// the value q + 2 pi k inside [lower, upper] closest to 0; false if none
bool WrapIntoRange(double q, double lower, double upper, double* out) {
  const double base = std::remainder(q, 2.0 * kPi);
  bool found = false;
  double best = 0.0;
  for (int k = -3; k <= 3; ++k) {
    const double c = base + 2.0 * kPi * k;
    if (c < lower || c > upper) continue;
    if (!found || std::abs(c) < std::abs(best)) {
      best = c;
      found = true;
    }
  }
  if (found) *out = best;
  return found;
}

bool Near(const Vector3d& a, const Vector3d& b, double tol) { return (a - b).norm() <= tol; }

}  // namespace

void ComputeFrames(const RobotModel& model, const Vector6d& q, ChainFrames* out) noexcept {
  // chain the joint origins and rotations from the base outwards, rotation and
  // translation kept apart (no 4x4 products)
  Matrix3d r = model.base_offset().linear();
  Vector3d p = model.base_offset().translation();
  for (int i = 0; i < kNumJoints; ++i) {
    const JointInfo& joint = model.joints()[i];
    p += r * joint.origin.translation();
    if (!joint.origin.linear().isIdentity(0.0)) r = r * joint.origin.linear();
    RotateAboutAxis(joint.axis, q[i], &r);
    out->joint[i].linear() = r;
    out->joint[i].translation() = p;
    out->joint[i].makeAffine();
  }
  // fixed frames after the last joint
  const Isometry3d& t = out->joint[kNumJoints - 1];
  out->tool0 = t * model.tool0_offset();
  out->tcp = t * model.tcp_offset();
}

Isometry3d TcpPose(const RobotModel& model, const Vector6d& q) noexcept {
  ChainFrames f;
  ComputeFrames(model, q, &f);
  return f.tcp;
}

Matrix6d TcpJacobian(const RobotModel& model, const Vector6d& q) noexcept {
  ChainFrames f;
  ComputeFrames(model, q, &f);
  return JacobianFromFrames(model, f);
}

Matrix6d JacobianFromFrames(const RobotModel& model, const ChainFrames& f) noexcept {
  // column i: axis z_i through joint origin p_i; v = z_i x (p_tcp - p_i), w = z_i
  Matrix6d jac;
  const Vector3d p = f.tcp.translation();
  for (int i = 0; i < kNumJoints; ++i) {
    const Vector3d z = f.joint[i].linear() * model.joints()[i].axis;
    jac.block<3, 1>(0, i) = z.cross(p - f.joint[i].translation());
    jac.block<3, 1>(3, i) = z;
  }
  return jac;
}

Eigen::Matrix<double, 3, 6> PointJacobian(const RobotModel& model, const ChainFrames& f,
                                          int link, const Vector3d& p) noexcept {
  // only the joints up to and including `link` move the point
  Eigen::Matrix<double, 3, 6> jac = Eigen::Matrix<double, 3, 6>::Zero();
  for (int i = 0; i < kNumJoints && i <= link; ++i) {
    const Vector3d z = f.joint[i].linear() * model.joints()[i].axis;
    jac.col(i) = z.cross(p - f.joint[i].translation());
  }
  return jac;
}

void ComputeScrews(const RobotModel& model, const ChainFrames& f, JointScrews* out) noexcept {
  for (int i = 0; i < kNumJoints; ++i) {
    const Vector3d z = f.joint[i].linear() * model.joints()[i].axis;
    out->axis[i] = z;
    out->moment[i] = f.joint[i].translation().cross(z);
  }
}

Vector6d PointGradient(const JointScrews& s, int link, const Vector3d& p, const Vector3d& n) noexcept {
  const Vector3d pn = p.cross(n);
  Vector6d g = Vector6d::Zero();
  for (int i = 0; i < kNumJoints && i <= link; ++i) g[i] = s.axis[i].dot(pn) + n.dot(s.moment[i]);
  return g;
}

void ComputePlaneGradient(const JointScrews& s, int link, const Vector3d& n,
                          PlaneGradient* out) noexcept {
  // z_i . (p x n) = p . (n x z_i): the point's part is linear, the rest constant
  for (int i = 0; i < kNumJoints; ++i) {
    if (i <= link) {
      out->rows.row(i) = n.cross(s.axis[i]).transpose();
      out->offset[i] = n.dot(s.moment[i]);
    } else {
      out->rows.row(i).setZero();
      out->offset[i] = 0.0;
    }
  }
}

bool Cholesky6::Compute(const Matrix6d& a) noexcept {
  // column by column: L(j, j) from the pivot, then the column below it (Eigen's
  // unblocked order, the same formulas)
#pragma GCC unroll 6
  for (int j = 0; j < kNumJoints; ++j) {
    double pivot = a(j, j);
#pragma GCC unroll 6
    for (int k = 0; k < j; ++k) pivot -= l_[j][k] * l_[j][k];
    if (pivot <= 0.0) return false;
    const double d = std::sqrt(pivot);
    l_[j][j] = d;
    inv_diag_[j] = 1.0 / d;
#pragma GCC unroll 6
    for (int i = j + 1; i < kNumJoints; ++i) {
      double v = a(i, j);
#pragma GCC unroll 6
      for (int k = 0; k < j; ++k) v -= l_[i][k] * l_[j][k];
      l_[i][j] = v * inv_diag_[j];
    }
  }
  return true;
}

Matrix6d DampedGram(const Matrix6d& jacobian, double lambda) noexcept {
  Matrix6d a;
  // rows dotted pairwise, the lower triangle mirrored: 21 products of six instead
  // of 36 (fewer instructions than Eigen's vectorised lazy product)
#pragma GCC unroll 6
  for (int j = 0; j < kNumJoints; ++j) {
#pragma GCC unroll 6
    for (int i = j; i < kNumJoints; ++i) {
      double v = 0.0;
#pragma GCC unroll 6
      for (int k = 0; k < kNumJoints; ++k) v += jacobian(i, k) * jacobian(j, k);
      a(i, j) = v;
      a(j, i) = v;
    }
    a(j, j) += lambda * lambda;
  }
  return a;
}

namespace {

// (J J^T + lambda^2 I)^-1 b for the columns of b
template <int N>
Eigen::Matrix<double, 6, N> SolveDamped(const Matrix6d& jacobian, const Eigen::Matrix<double, 6, N>& b,
                                        double lambda) noexcept {
  const Matrix6d a = DampedGram(jacobian, lambda);
  Cholesky6 llt;
  if (llt.Compute(a)) return llt.Solve(b);
  return a.partialPivLu().solve(b);
}

}  // namespace

Vector6d DampedLeastSquares(const Matrix6d& jacobian, const Vector6d& twist,
                            double lambda) noexcept {
  // solve (J J^T + lambda^2 I) y = twist, then qd = J^T y
  return jacobian.transpose() * SolveDamped<1>(jacobian, twist, lambda);
}

Eigen::Matrix<double, 6, 3> DampedLeastSquares(const Matrix6d& jacobian,
                                               const Eigen::Matrix<double, 6, 3>& twists,
                                               double lambda) noexcept {
  return jacobian.transpose() * SolveDamped<3>(jacobian, twists, lambda);
}

void DampedSolver::Factor(const Matrix6d& jacobian, double lambda) noexcept {
  // as SolveDamped: a Cholesky factor, the pivoted LU where that fails
  jacobian_ = jacobian;
  lambda_ = lambda;
  const Matrix6d a = DampedGram(jacobian, lambda);
  cholesky_ = llt_.Compute(a);
  if (!cholesky_) lu_.compute(a);
  factored_ = true;
}

bool SingularValuesAbove(const Matrix6d& jacobian, double sigma) noexcept {
  // J^T J - sigma^2 I, lower triangle only (all the factor reads): columns dotted
  Matrix6d a;
#pragma GCC unroll 6
  for (int j = 0; j < kNumJoints; ++j) {
#pragma GCC unroll 6
    for (int i = j; i < kNumJoints; ++i) a(i, j) = jacobian.col(i).dot(jacobian.col(j));
    a(j, j) -= sigma * sigma;
  }
  Cholesky6 llt;
  return llt.Compute(a);
}

double MinSingularValue(const Matrix6d& jacobian) noexcept {
  // fixed-size square SVD without U, V: no heap use
  Eigen::JacobiSVD<Matrix6d> svd(jacobian);
  return svd.singularValues()[kNumJoints - 1];
}

double MinSingularValueFast(const Matrix6d& jacobian) noexcept {
  // sigma_min^2 is the smallest eigenvalue of the symmetric J^T J
  const Matrix6d jtj = jacobian.transpose() * jacobian;
  Eigen::SelfAdjointEigenSolver<Matrix6d> eig(jtj, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
}

Vector3d RotationError(const Matrix3d& from, const Matrix3d& to) noexcept {
  // rotation taking `from` to `to`, in the base frame: to = R from
  const Quaterniond r(to * from.transpose());
  const Eigen::AngleAxisd aa(r.normalized());
  double angle = aa.angle();
  Vector3d axis = aa.axis();
  // shortest rotation: angle in [0, pi]
  if (angle > kPi) {
    angle = 2.0 * kPi - angle;
    axis = -axis;
  }
  return axis * angle;
}

int AnalyticIk(const RobotModel& model, const Isometry3d& tcp_pose,
               std::array<Vector6d, 8>* solutions) noexcept {
  constexpr double kTol = 1e-9;
  const auto& joints = model.joints();

  // the model must have the ortho-parallel form: frames aligned at q = 0, axes z y y x y x
  ChainFrames zero;
  ComputeFrames(model, Vector6d::Zero(), &zero);
  const Vector3d expected_axis[kNumJoints] = {Vector3d::UnitZ(), Vector3d::UnitY(),
                                              Vector3d::UnitY(), Vector3d::UnitX(),
                                              Vector3d::UnitY(), Vector3d::UnitX()};
  for (int i = 0; i < kNumJoints; ++i) {
    if (!zero.joint[i].linear().isIdentity(kTol)) return 0;
    if (!Near(joints[i].axis, expected_axis[i], kTol)) return 0;
    if (std::abs(zero.joint[i].translation().y()) > kTol) return 0;
  }
  const Vector3d p1 = zero.joint[0].translation();
  const Vector3d p2 = zero.joint[1].translation();
  const Vector3d p3 = zero.joint[2].translation();
  const Vector3d p4 = zero.joint[3].translation();
  const Vector3d wc0 = zero.joint[4].translation();
  const Vector3d p6 = zero.joint[5].translation();
  if (std::abs(p1.x()) > kTol) return 0;
  // axes 4 and 6 (along x) must pass through the wrist centre (axis 5's origin)
  if (std::abs(p4.z() - wc0.z()) > kTol || std::abs(p6.z() - wc0.z()) > kTol) return 0;

  // wrist centre target: fixed in the link 6 frame, so independent of joint 6
  const Isometry3d link6 = tcp_pose * model.tcp_offset().inverse();
  const Vector3d wc_local = zero.joint[5].inverse() * wc0;
  const Vector3d w = link6 * wc_local;
  const Matrix3d r6 = link6.linear();

  // planar arm in the xz plane of joint 1: u = axis 2 -> axis 3, v = axis 3 -> wrist
  const double ux = p3.x() - p2.x(), uz = p3.z() - p2.z();
  const double vx = wc0.x() - p3.x(), vz = wc0.z() - p3.z();
  const double dot_uv = ux * vx + uz * vz;
  const double cross_uv = ux * vz - uz * vx;
  const double len_u2 = ux * ux + uz * uz, len_v2 = vx * vx + vz * vz;
  const double amp = std::hypot(dot_uv, cross_uv);
  const double phase = std::atan2(cross_uv, dot_uv);
  if (!(amp > kTol)) return 0;

  const double q1_front =
      std::hypot(w.x(), w.y()) > kTol ? std::atan2(w.y(), w.x()) : 0.0;  // shoulder singular
  int count = 0;
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const double q1 = q1_front + shoulder * kPi;
    const double reach = std::cos(q1) * w.x() + std::sin(q1) * w.y();
    const double sx = reach - p2.x(), sz = w.z() - p2.z();
    // elbow: |u + Ry(q3) v| = |s|  <=>  dot cos q3 + cross sin q3 = k
    const double k = 0.5 * (sx * sx + sz * sz - len_u2 - len_v2);
    double c = k / amp;
    if (c > 1.0 + 1e-12 || c < -1.0 - 1e-12) continue;
    c = std::clamp(c, -1.0, 1.0);
    const double spread = std::acos(c);
    for (int elbow = 0; elbow < 2; ++elbow) {
      const double q3 = phase + (elbow == 0 ? spread : -spread);
      // shoulder pitch: rotate m = u + Ry(q3) v onto s about y
      const double mx = ux + vx * std::cos(q3) + vz * std::sin(q3);
      const double mz = uz - vx * std::sin(q3) + vz * std::cos(q3);
      const double q2 = std::atan2(sx, sz) - std::atan2(mx, mz);

      // wrist: R3^T R6 = Rx(q4) Ry(q5) Rx(q6)
      const Matrix3d r3 = (Eigen::AngleAxisd(q1, Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(q2 + q3, Vector3d::UnitY()))
                              .toRotationMatrix();
      const Matrix3d m = r3.transpose() * r6;
      const double s5 = std::hypot(m(1, 0), m(2, 0));
      for (int flip = 0; flip < 2; ++flip) {
        double q4, q5, q6;
        if (s5 > 1e-12) {
          q5 = std::atan2(s5, m(0, 0));
          q4 = std::atan2(m(1, 0), -m(2, 0));
          q6 = std::atan2(m(0, 1), m(0, 2));
          if (flip == 1) {
            q5 = -q5;
            q4 += kPi;
            q6 += kPi;
          }
        } else {
          // axes 4 and 6 aligned: only q4 + q6 (or q6 - q4) is defined
          if (flip == 1) break;
          q4 = 0.0;
          q5 = m(0, 0) > 0.0 ? 0.0 : kPi;
          q6 = std::atan2(m(2, 1), m(1, 1));
        }
        Vector6d q;
        const double raw[kNumJoints] = {q1, q2, q3, q4, q5, q6};
        bool ok = true;
        for (int i = 0; i < kNumJoints && ok; ++i) {
          ok = WrapIntoRange(raw[i], joints[i].lower, joints[i].upper, &q[i]);
        }
        if (!ok) continue;
        // guard against a model that passed the form check only approximately
        const Isometry3d check = TcpPose(model, q);
        if ((check.translation() - tcp_pose.translation()).norm() > 1e-6 ||
            RotationError(check.linear(), tcp_pose.linear()).norm() > 1e-6) {
          continue;
        }
        (*solutions)[count++] = q;
      }
    }
  }
  return count;
}

}  // namespace handjog::kinematics
