#include <cmath>
#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "kinematics/kinematics.h"

namespace handjog::kinematics {
namespace {

// a random symmetric positive definite 6x6 matrix whose condition number is about
// `spread` (eigenvalues from 1 down to 1 / spread, random eigenvectors)
Matrix6d RandomSpd(double spread, std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Matrix6d g;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) g(i, j) = n(*rng);
  const Eigen::HouseholderQR<Matrix6d> qr(g);
  const Matrix6d q = qr.householderQ();
  Vector6d d;
  for (int i = 0; i < 6; ++i) d[i] = std::pow(spread, -static_cast<double>(i) / 5.0);
  return q * d.asDiagonal() * q.transpose();
}

TEST(Cholesky6, FactorsAndSolvesAsEigensLlt) {
  std::mt19937 rng(618);
  for (int trial = 0; trial < 500; ++trial) {
    const double spread = std::pow(10.0, trial % 9);   // condition 1 .. 1e8
    const Matrix6d a = RandomSpd(spread, &rng);
    const Eigen::Matrix<double, 6, 3> b = Eigen::Matrix<double, 6, 3>::Random();
    Cholesky6 mine;
    ASSERT_TRUE(mine.Compute(a)) << trial;
    const Eigen::LLT<Matrix6d> theirs(a);
    ASSERT_EQ(theirs.info(), Eigen::Success);
    const Eigen::Matrix<double, 6, 3> x = mine.Solve(b), y = theirs.solve(b);
    // the same formulas in another order of sums: within rounding times the condition
    EXPECT_LE((x - y).norm(), 1e-13 * spread * y.norm()) << trial;
    // and a backward-stable solution of a x = b (residual within rounding of |a| |x|)
    EXPECT_LE((a * x - b).norm(), 1e-14 * a.norm() * x.norm()) << trial;
    // one column as the three
    const Eigen::Matrix<double, 6, 1> one = mine.Solve(Eigen::Matrix<double, 6, 1>(b.col(1)));
    EXPECT_EQ(one, x.col(1));
  }
}

TEST(Cholesky6, ReadsOnlyTheLowerTriangle) {
  std::mt19937 rng(7);
  const Matrix6d a = RandomSpd(100.0, &rng);
  Matrix6d upper_spoiled = a;
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) upper_spoiled(i, j) = std::nan("");
  Cholesky6 clean, spoiled;
  ASSERT_TRUE(clean.Compute(a));
  ASSERT_TRUE(spoiled.Compute(upper_spoiled));
  const Vector6d b = Vector6d::Ones();
  EXPECT_EQ(clean.Solve(Eigen::Matrix<double, 6, 1>(b)), spoiled.Solve(Eigen::Matrix<double, 6, 1>(b)));
}

TEST(Cholesky6, RefusesWhatEigenRefuses) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    Matrix6d a = RandomSpd(10.0, &rng);
    // shift the spectrum so that the smallest eigenvalue lands on either side of 0
    // (kept away from 0 itself, where either verdict is rounding)
    const double shift = (trial % 2 == 0 ? 1.0 : -1.0) * 0.05 - 0.1;
    a.diagonal().array() += shift;
    Cholesky6 mine;
    const Eigen::LLT<Matrix6d> theirs(a);
    EXPECT_EQ(mine.Compute(a), theirs.info() == Eigen::Success) << trial;
  }
  Matrix6d zero = Matrix6d::Zero();
  Cholesky6 mine;
  EXPECT_FALSE(mine.Compute(zero));
  Matrix6d negative = -Matrix6d::Identity();
  EXPECT_FALSE(mine.Compute(negative));
}

TEST(Cholesky6, DampedGramIsJJtPlusLambdaSquared) {
  std::mt19937 rng(140);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    Matrix6d j;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) j(r, c) = u(rng);
    const double lambda = 0.01 * (trial % 7);
    Matrix6d expected = j * j.transpose();
    expected.diagonal().array() += lambda * lambda;
    const Matrix6d got = DampedGram(j, lambda);
    EXPECT_LE((got - expected).cwiseAbs().maxCoeff(), 1e-15 * 6) << trial;
    EXPECT_EQ(got, got.transpose()) << trial;   // exactly symmetric
  }
}

}  // namespace
}  // namespace handjog::kinematics
