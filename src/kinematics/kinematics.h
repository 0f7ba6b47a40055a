#pragma once
// Forward kinematics, the geometric Jacobian and damped least squares for a
// RobotModel. All functions are pure, allocation-free and noexcept: real-time safe.

#include <array>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "core/types.h"
#include "kinematics/robot_model.h"

namespace handjog::kinematics {

// Frames of one configuration, all in the base frame: joint i's frame (after its
// rotation) for i = 0..5, then tool0 and tcp.
struct ChainFrames {
  std::array<Isometry3d, kNumJoints> joint;
  Isometry3d tool0 = Isometry3d::Identity();
  Isometry3d tcp = Isometry3d::Identity();
};

// Every frame of configuration q (rad).
void ComputeFrames(const RobotModel& model, const Vector6d& q, ChainFrames* out) noexcept;

// Pose of the TCP in the base frame.
Isometry3d TcpPose(const RobotModel& model, const Vector6d& q) noexcept;

// Geometric Jacobian of the TCP point in the base frame: rows 0..2 linear velocity
// (m/s per rad/s), rows 3..5 angular velocity, so twist = J * qd.
Matrix6d TcpJacobian(const RobotModel& model, const Vector6d& q) noexcept;

// Same Jacobian from precomputed frames.
Matrix6d JacobianFromFrames(const RobotModel& model, const ChainFrames& f) noexcept;

// Geometric Jacobian of an arbitrary point p (base frame) rigidly attached to the
// link after joint `link` (0..5): only columns 0..link are non-zero. 3 x 6, linear part.
Eigen::Matrix<double, 3, 6> PointJacobian(const RobotModel& model, const ChainFrames& f,
                                          int link, const Vector3d& p) noexcept;

// The joints' axes in the base frame (z_i) and their moments about the base origin
// (o_i x z_i, o_i on the axis): Plucker lines, once per configuration, from which
// the velocity of any point along any direction is two dot products per joint.
struct JointScrews {
  std::array<Vector3d, kNumJoints> axis{};
  std::array<Vector3d, kNumJoints> moment{};
};
void ComputeScrews(const RobotModel& model, const ChainFrames& f, JointScrews* out) noexcept;

// PointJacobian(link, p)^T n, the joint-space gradient of n . p for a point p on
// the link after joint `link` (-1..5; columns after `link` are 0): for joint i,
// (z_i x (p - o_i)) . n = z_i . (p x n) + n . (o_i x z_i). About a third of the
// flops of the Jacobian and its product (the safety filter makes one per constraint).
Vector6d PointGradient(const JointScrews& s, int link, const Vector3d& p, const Vector3d& n) noexcept;

// The same gradient for many points of one link along one direction n (a wall's
// normal), affine in the point: PointGradient(s, link, p, n) = rows p + offset, row i
// of rows (n x z_i)^T and offset_i = n . (o_i x z_i) (rows after `link` zero). Made
// once per link and direction; each point then costs one 6x3 product.
struct PlaneGradient {
  Eigen::Matrix<double, 6, 3> rows = Eigen::Matrix<double, 6, 3>::Zero();
  Vector6d offset = Vector6d::Zero();
  Vector6d At(const Vector3d& p) const noexcept { return rows * p + offset; }
};
void ComputePlaneGradient(const JointScrews& s, int link, const Vector3d& n,
                          PlaneGradient* out) noexcept;

// Damped least squares: qd = J^T (J J^T + lambda^2 I)^-1 twist. J J^T + lambda^2 I
// is symmetric positive definite unless J is singular and lambda 0: a Cholesky
// factor, with a pivoted LU where that fails.
Vector6d DampedLeastSquares(const Matrix6d& jacobian, const Vector6d& twist,
                            double lambda) noexcept;
// The same for three twists (columns) at once, over one factorisation.
Eigen::Matrix<double, 6, 3> DampedLeastSquares(const Matrix6d& jacobian,
                                               const Eigen::Matrix<double, 6, 3>& twists,
                                               double lambda) noexcept;

// A Cholesky factor L L^T of a symmetric 6x6 matrix, written out for the fixed size
// (Eigen's LLT takes its generic blocked solvers even at 6x6: about ten times the
// instructions). Reads the lower triangle only. Compute is false where a pivot is not
// positive (the matrix is not positive definite), as Eigen::LLT's NumericalIssue; a
// NaN pivot passes, as there. Solve gives a^-1 b, to rounding what Eigen's LLT gives
// (tests/kinematics/cholesky_test.cc), and is only meaningful after a true Compute.
class Cholesky6 {
 public:
  bool Compute(const Matrix6d& a) noexcept;
  template <int N>
  Eigen::Matrix<double, 6, N> Solve(const Eigen::Matrix<double, 6, N>& b) const noexcept {
    Eigen::Matrix<double, 6, N> x;
#pragma GCC unroll 6
    for (int c = 0; c < N; ++c) {
      // forward: L y = b
      double y[kNumJoints];
#pragma GCC unroll 6
      for (int i = 0; i < kNumJoints; ++i) {
        double v = b(i, c);
#pragma GCC unroll 6
        for (int k = 0; k < i; ++k) v -= l_[i][k] * y[k];
        y[i] = v * inv_diag_[i];
      }
      // back: L^T x = y
#pragma GCC unroll 6
      for (int i = kNumJoints - 1; i >= 0; --i) {
        double v = y[i];
#pragma GCC unroll 6
        for (int k = i + 1; k < kNumJoints; ++k) v -= l_[k][i] * x(k, c);
        x(i, c) = v * inv_diag_[i];
      }
    }
    return x;
  }

 private:
  double l_[kNumJoints][kNumJoints] = {};  // L, row-major, lower triangle
  double inv_diag_[kNumJoints] = {};       // 1 / L(i, i)
};

// J J^T + lambda^2 I (symmetric, both triangles), the matrix damped least squares
// factors.
Matrix6d DampedGram(const Matrix6d& jacobian, double lambda) noexcept;

// One factorisation of J J^T + lambda^2 I, solved for any twists afterwards:
// Solve(b) = DampedLeastSquares(J, b, lambda), the same operations, without factoring
// again (the cycle's twist and its unit translations share one). Fixed-size.
class DampedSolver {
 public:
  void Factor(const Matrix6d& jacobian, double lambda) noexcept;
  template <int N>
  Eigen::Matrix<double, 6, N> Solve(const Eigen::Matrix<double, 6, N>& twists) const noexcept {
    if (cholesky_) return jacobian_.transpose() * llt_.Solve(twists);
    return jacobian_.transpose() * lu_.solve(twists);
  }
  double lambda() const noexcept { return lambda_; }
  // Forgets the factorisation (FactoredFor is false until the next Factor).
  void Clear() noexcept { factored_ = false; }
  // Whether Factor was last called with this Jacobian (bitwise) and damping.
  bool FactoredFor(const Matrix6d& jacobian, double lambda) const noexcept {
    return factored_ && lambda == lambda_ && jacobian == jacobian_;
  }
  bool FactoredFor(const Matrix6d& jacobian) const noexcept {
    return factored_ && jacobian == jacobian_;
  }

 private:
  bool factored_ = false;
  Matrix6d jacobian_ = Matrix6d::Zero();
  double lambda_ = 0.0;
  Cholesky6 llt_;
  Eigen::PartialPivLU<Matrix6d> lu_;
  bool cholesky_ = true;
};

// Whether every singular value of J is above sigma (> 0): J^T J - sigma^2 I has a
// Cholesky factor. About a tenth of MinSingularValueFast's cost, so the cycle needs
// the smallest singular value itself only near a singularity.
bool SingularValuesAbove(const Matrix6d& jacobian, double sigma) noexcept;

// Smallest singular value of the Jacobian (0 at a singularity).
double MinSingularValue(const Matrix6d& jacobian) noexcept;

// The same from the eigenvalues of J^T J: several times faster than the SVD, for
// the control cycle. Absolute error about sqrt(machine epsilon) * |J| (~1e-8 here)
// near a singularity, where the SVD is exact to ~1e-16; the same to ~1e-12 elsewhere.
double MinSingularValueFast(const Matrix6d& jacobian) noexcept;

// Orientation error as a rotation vector (rad): the rotation taking `from` to `to`,
// expressed in the base frame.
Vector3d RotationError(const Matrix3d& from, const Matrix3d& to) noexcept;

// Closed-form inverse kinematics of an ortho-parallel-wrist arm (the IRB 140 form):
// all joint frames aligned with the base at q = 0, axes z, y, y, x, y, x, joint 1's
// axis through the base origin, no lateral (y) offsets, axes 4, 5, 6 meeting at the
// wrist centre. The link lengths come from `model`, not from constants.
// Writes up to 8 solutions for the TCP pose `tcp_pose` (base frame) to `solutions`
// (shoulder front/back x elbow up/down x wrist flip), each within the model's limits
// with every joint taken at the representative q + 2 pi k closest to 0 that is in
// range, and returns how many; 0 when the pose is out of reach or the model does not
// have this form. Singular poses: joint 5 = 0 gives one wrist solution with joint 4 =
// 0; a wrist centre on axis 1 takes joint 1 = 0 (or pi). Real-time safe.
int AnalyticIk(const RobotModel& model, const Isometry3d& tcp_pose,
               std::array<Vector6d, 8>* solutions) noexcept;

}  // namespace handjog::kinematics
