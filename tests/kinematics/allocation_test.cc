// Proves the kinematics cycle functions never touch the heap: global operator new and
// delete are replaced for this test binary by versions that count calls.

#include <array>
#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include <gtest/gtest.h>

#include "common/files.h"
#include "core/allocation_counter.h"  // replaces operator new: this binary only
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"

namespace handjog::kinematics {
namespace {

TEST(AllocationTest, CounterSeesAllocations) {
  const long before = AllocationCount();
  auto* p = new std::array<double, 64>();
  static std::array<double, 64>* volatile escape;  // so the pair cannot be elided
  escape = p;
  delete escape;
  EXPECT_EQ(AllocationCount() - before, 1);
}

TEST(AllocationTest, CycleFunctionsDoNotAllocate) {
  // configure (allocates freely)
  const RobotModel model =
      RobotModel::FromUrdfFile(handjog::testing::kRoot + "/models/irb140.urdf");
  Vector6d q;
  q << 0.3, 0.2, -0.5, 0.4, 0.8, -0.3;
  const Vector6d twist = (Vector6d() << 0.1, -0.05, 0.2, 0.3, -0.1, 0.05).finished();
  ChainFrames frames;
  std::array<Vector6d, 8> solutions;
  double sink = 0.0;

  // cycle: no allocation allowed
  const long before = AllocationCount();
  for (int i = 0; i < 100; ++i) {
    q[0] += 1e-3;
    ComputeFrames(model, q, &frames);
    const Matrix6d jac = TcpJacobian(model, q);
    const Matrix6d jac2 = JacobianFromFrames(model, frames);
    const auto pj = PointJacobian(model, frames, 3, frames.joint[4].translation());
    const Vector6d qd = DampedLeastSquares(jac, twist, 0.05);
    sink += MinSingularValue(jac2) + qd[0] + pj(0, 0);
    // the safety cycle's shortcuts
    JointScrews screws;
    ComputeScrews(model, frames, &screws);
    sink += PointGradient(screws, 3, frames.joint[4].translation(), Vector3d::UnitZ())[0];
    sink += DampedLeastSquares(jac, Eigen::Matrix<double, 6, 3>(Eigen::Matrix<double, 6, 3>::Identity()), 0.05)(0, 0);
    sink += SingularValuesAbove(jac, 0.04) ? 1.0 : 0.0;
    sink += RotationError(frames.tool0.linear(), frames.tcp.linear()).norm();
    sink += TcpPose(model, q).translation().x();
    sink += AnalyticIk(model, frames.tcp, &solutions);
  }
  const long during = AllocationCount() - before;
  EXPECT_EQ(during, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace handjog::kinematics
