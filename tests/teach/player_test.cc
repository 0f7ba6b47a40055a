#include "teach/player.h"

#include <gtest/gtest.h>

#include "kinematics/kinematics.h"
#include "safety/safety_filter.h"
#include "teach_fixture.h"

namespace handjog::teach {
namespace {

using testing::Cell;
using testing::Deg;
using testing::Home;
using testing::PickAndPlace;
using testing::Robot;

// Plays `a` from q0 through the cell's filter; returns the commanded references.
std::vector<JointCommand> Play(const Action& a, const Vector6d& q0, Player* player,
                               safety::SafetyFilter* filter) {
  RobotState st;
  st.position = q0;
  st.valid = true;
  filter->Reset(st);
  player->Start(a, q0, 0.0);
  std::vector<JointCommand> out;
  TimeNs now = 0;
  while (player->active()) {
    const MotionRequest r = player->Next(filter->reference());
    JointCommand c;
    StepStatus status;
    filter->Filter(r, 1.0, now, &c, &status);
    out.push_back(c);
    now += 4'000'000;
  }
  return out;
}

TEST(Player, ApproachesThenReproducesTheRecordedReferenceExactly) {
  const Action a = PickAndPlace(0.004, nullptr);
  safety::SafetyFilter filter;
  filter.Configure(Robot(), Cell(), 0.004);
  Player player;
  player.Configure(Robot(), Cell(), 0.004);
  const Vector6d q0 = Deg(10, -10, 10, 0, 70, 10);
  const std::vector<JointCommand> c = Play(a, q0, &player, &filter);
  const std::size_t n0 = player.approach_samples();
  ASSERT_GT(n0, 10u);
  // every sample commanded once, then the last cycle holds the final pose
  ASSERT_EQ(c.size(), n0 + a.samples.size());
  EXPECT_LT((c.back().position - a.samples.back().q).norm(), 1e-12);
  EXPECT_LT((c.front().position - q0).norm(), 1e-12);
  // once on the action, the commanded reference is the recorded one, sample by sample
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < a.samples.size(); ++k) {
    const Vector3d want = kinematics::TcpPose(Robot(), a.samples[k].q).translation();
    const Vector3d got = kinematics::TcpPose(Robot(), c[n0 + k].position).translation();
    worst = std::max(worst, (want - got).norm());
    if (a.samples[k].gripper != c[n0 + k].gripper) ADD_FAILURE() << "gripper at " << k;
  }
  EXPECT_LT(worst, 1e-6);
  // and the approach stayed within the planning speed
  const MotionLimits lim = PlanningLimits(Robot(), Cell());
  for (std::size_t k = 0; k < n0; ++k)
    for (int j = 0; j < 6; ++j) EXPECT_LE(std::abs(c[k].velocity[j]), lim.joint_speed[j] * 1.001);
}

TEST(Player, AnActionThroughTheTableWallIsStoppedAtTheWall) {
  // a hand-edited action that dives through the table guard (z = 0.22 m)
  const MotionLimits lim = PlanningLimits(Robot(), Cell());
  Action a;
  a.name = "dive";
  a.period_s = 0.004;
  a.samples = JointBlend(Robot(), Home(), Deg(0, 70, 30, 0, 60, 0), 0.0, lim, 0.004);
  ASSERT_LT(kinematics::TcpPose(Robot(), a.samples.back().q).translation().z(), 0.20);
  safety::SafetyFilter filter;
  filter.Configure(Robot(), Cell(), 0.004);
  Player player;
  player.Configure(Robot(), Cell(), 0.004);
  const std::vector<JointCommand> c = Play(a, Home(), &player, &filter);
  double zmin = 1e9;
  for (const JointCommand& cmd : c)
    zmin = std::min(zmin, kinematics::TcpPose(Robot(), cmd.position).translation().z());
  EXPECT_GE(zmin, 0.22 - 1e-6);
  EXPECT_LT(zmin, 0.30);   // it did go down to the wall
}

}  // namespace
}  // namespace handjog::teach
