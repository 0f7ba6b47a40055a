#include "teach/trajectory.h"

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "kinematics/kinematics.h"
#include "teach_fixture.h"

namespace handjog::teach {
namespace {

using testing::Cell;
using testing::Deg;
using testing::Home;
using testing::PickAndPlace;
using testing::Robot;

std::string SpecError(const std::string& spec) {
  try {
    ParseBuildSpec(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(BuildSpec, ParsesRepeatsAndRests) {
  const std::vector<BuildItem> s = ParseBuildSpec("pick,wave*3,rest:1.5,place");
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].name, "pick");
  EXPECT_EQ(s[0].repeats, 1);
  EXPECT_EQ(s[1].name, "wave");
  EXPECT_EQ(s[1].repeats, 3);
  EXPECT_EQ(s[2].name, "");
  EXPECT_DOUBLE_EQ(s[2].rest_s, 1.5);
  EXPECT_EQ(s[3].name, "place");
}

TEST(BuildSpec, NamesTheBadItem) {
  EXPECT_EQ(SpecError(""), "build spec is empty");
  EXPECT_EQ(SpecError("pick,,place"), "build spec \"pick,,place\": item 2 is empty");
  EXPECT_EQ(SpecError("pick,wave*0"),
            "build spec \"pick,wave*0\": item 2 \"wave*0\": a repeat needs a count 1..1000, e.g. wave*3");
  EXPECT_EQ(SpecError("wave*x"),
            "build spec \"wave*x\": item 1 \"wave*x\": a repeat needs a count 1..1000, e.g. wave*3");
  EXPECT_EQ(SpecError("rest:-1"),
            "build spec \"rest:-1\": item 1 \"rest:-1\": a rest needs seconds in (0, 600], e.g. rest:1.5");
  EXPECT_EQ(SpecError("a/b"),
            "build spec \"a/b\": item 1 \"a/b\": the name has a character outside [A-Za-z0-9_.-]");
}

TEST(JointBlend, IsSmoothAndWithinEveryPlanningLimit) {
  const MotionLimits lim = PlanningLimits(Robot(), Cell());
  const Vector6d q0 = Home(), q1 = Deg(40, 30, -10, 20, 40, -60);
  const std::vector<ActionSample> b = JointBlend(Robot(), q0, q1, 0.0, lim, 0.004);
  ASSERT_GT(b.size(), 10u);
  EXPECT_EQ(b.front().q, q0);
  EXPECT_LT((b.back().q - q1).norm(), 1e-12);
  EXPECT_EQ(b.back().qd, Vector6d::Zero());
  double vmax_tcp = 0.0;
  for (std::size_t k = 0; k + 1 < b.size(); ++k) {
    const Vector6d v = (b[k + 1].q - b[k].q) / 0.004;
    for (int j = 0; j < 6; ++j) EXPECT_LE(std::abs(v[j]), lim.joint_speed[j] * 1.001);
    vmax_tcp = std::max(vmax_tcp, (kinematics::TcpPose(Robot(), b[k + 1].q).translation() -
                                   kinematics::TcpPose(Robot(), b[k].q).translation()).norm() / 0.004);
    if (k > 0) {
      const Vector6d a = (b[k + 1].q - 2 * b[k].q + b[k - 1].q) / (0.004 * 0.004);
      EXPECT_LE(a.cwiseAbs().maxCoeff(), lim.joint_accel * 1.01);
    }
  }
  EXPECT_LE(vmax_tcp, lim.tcp_speed);
  // starts and ends at rest
  EXPECT_LT(b.front().qd.norm(), 1e-3);
}

TEST(TimeScaled, HalfSpeedTakesTwiceAsLongOnTheSamePath) {
  const Action a = PickAndPlace(0.004, nullptr);
  const Action h = TimeScaled(a, 0.5);
  EXPECT_NEAR(h.duration_s(), 2 * a.duration_s(), 0.004);
  EXPECT_EQ(h.samples.back().q, a.samples.back().q);
  EXPECT_LT((h.samples[200].q - a.samples[100].q).norm(), 1e-12);
  EXPECT_THROW(TimeScaled(a, 0.0), InputError);
  EXPECT_THROW(TimeScaled(a, 5.0), InputError);
}

TEST(Compose, RepeatAndRestMakeAValidActionWithBlends) {
  const MotionLimits lim = PlanningLimits(Robot(), Cell());
  Action wave;
  wave.name = "wave";
  wave.period_s = 0.004;
  wave.samples = JointBlend(Robot(), Home(), Deg(30, 0, 0, 0, 90, 0), 0.0, lim, 0.004);
  Action pick = PickAndPlace(0.004, nullptr);
  auto load = [&](const std::string& n) -> Action {
    if (n == "wave") return wave;
    if (n == "pick") return pick;
    throw InputError("no action named \"" + n + "\"");
  };
  const Action b = Compose(ParseBuildSpec("pick,wave*3,rest:1.5"), load, Robot(), lim, 0.004);
  // pick + blend + 3 waves with 2 blends back to the wave's start + 1.5 s rest
  const double blend = static_cast<double>(
      JointBlend(Robot(), Deg(30, 0, 0, 0, 90, 0), Home(), 0.0, lim, 0.004).size() - 1) * 0.004;
  EXPECT_NEAR(b.duration_s(), pick.duration_s() + 3 * wave.duration_s() + 2 * blend + 1.5, 0.02);
  for (std::size_t k = 0; k < b.samples.size(); ++k) ASSERT_NEAR(b.samples[k].t, k * 0.004, 1e-9);
  // the rest holds the last pose
  EXPECT_EQ(b.samples.back().q, b.samples[b.samples.size() - 300].q);
  const std::vector<std::string> problems = ValidateAction(b, Robot(), Cell());
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_THROW(Compose(ParseBuildSpec("pick,nothing"), load, Robot(), lim, 0.004), InputError);
  EXPECT_THROW(Compose(ParseBuildSpec("rest:1"), load, Robot(), lim, 0.004), InputError);
}

// A sample at joint angles q with the gripper at g (0 open .. 1 closed).
ActionSample At(const Vector6d& q, double g = 0.0) {
  ActionSample s;
  s.q = q;
  s.gripper = g;
  return s;
}

// An action of these samples, 4 ms apart.
Action Timed(const std::string& name, std::vector<ActionSample> samples) {
  Action a;
  a.name = name;
  a.period_s = 0.004;
  a.samples = std::move(samples);
  for (std::size_t k = 0; k < a.samples.size(); ++k) a.samples[k].t = a.period_s * k;
  return a;
}

// Of the IK solutions for a TCP pose, the one nearest to `near`.
Vector6d NearestIk(const Isometry3d& pose, const Vector6d& near) {
  std::array<Vector6d, 8> sol;
  const int n = kinematics::AnalyticIk(Robot(), pose, &sol);
  EXPECT_GT(n, 0);
  Vector6d best = n > 0 ? sol[0] : near;
  for (int i = 1; i < n; ++i)
    if ((sol[i] - near).norm() < (best - near).norm()) best = sol[i];
  return best;
}

TEST(Validate, RefusesLimitsSpeedsAndWalls) {
  Action a = Timed("bad", {At(Home()), At(Home())});
  EXPECT_TRUE(ValidateAction(a, Robot(), Cell()).empty());
  // beyond joint 1's limit
  a.samples[1].q[0] = Robot().upper()[0] + 0.1;
  std::vector<std::string> p = ValidateAction(a, Robot(), Cell());
  ASSERT_FALSE(p.empty());
  bool limit = false, speed = false;
  for (const auto& line : p) {
    limit |= line.find("joint 1 at ") != std::string::npos;
    speed |= line.find("joint 1 speed") != std::string::npos;
  }
  EXPECT_TRUE(limit) << p.front();
  EXPECT_TRUE(speed) << p.front();
  // down through the table: shoulder and elbow forward until the TCP is below z = 0.22
  a.samples[1].q = Deg(0, 70, 30, 0, 60, 0);
  a.samples[0].q = a.samples[1].q;
  const double z = kinematics::TcpPose(Robot(), a.samples[1].q).translation().z();
  ASSERT_LT(z, 0.22);
  p = ValidateAction(a, Robot(), Cell());
  bool wall = false;
  for (const auto& line : p) wall |= line.find("wall table") != std::string::npos;
  EXPECT_TRUE(wall) << (p.empty() ? "" : p[0]);
}

// The pose that grasps the cube: tool straight down (as Deg(0, 15, -15, 0, 90, 0)),
// TCP lowered to 0.2525 m, where the open fingertips stop over the table wall; the
// fingertips_closed sphere (17.5 mm past the TCP, z 0.235) is then inside the cube.
Vector6d GraspPose() {
  Isometry3d pose = kinematics::TcpPose(Robot(), Deg(0, 15, -15, 0, 90, 0));
  pose.translation().z() = 0.2525;
  return NearestIk(pose, Deg(0, 15, -15, 0, 90, 0));
}

bool MentionsTheCube(const std::vector<std::string>& p) {
  for (const auto& line : p)
    if (line.find("enters keep-out box box") != std::string::npos) return true;
  return false;
}

TEST(Validate, FollowsTheGripRulesOverTheCube) {
  const Vector6d grasp = GraspPose();
  // open around the cube, then closed on it (holding): no problem
  EXPECT_TRUE(ValidateAction(Timed("grasp", {At(grasp), At(grasp), At(grasp, 1.0)}), Robot(),
                             Cell()).empty());
  // a closed gripper that does not hold the cube may not reach that pose: closed
  // at a pose 50 mm up, then down (the 50 mm in one step also breaks the TCP cap)
  Isometry3d above = kinematics::TcpPose(Robot(), grasp);
  above.translation().z() += 0.05;
  const Vector6d up = NearestIk(above, grasp);
  EXPECT_TRUE(MentionsTheCube(ValidateAction(
      Timed("grasp", {At(up, 1.0), At(up, 1.0), At(grasp, 1.0)}), Robot(), Cell())));
  // nor may it, opened there and closed again above the cube
  EXPECT_TRUE(MentionsTheCube(ValidateAction(
      Timed("grasp", {At(grasp), At(up, 1.0), At(up, 1.0), At(grasp, 1.0)}), Robot(), Cell())));
}

TEST(Segment, PickAndPlaceGivesItsFiveNaturalPieces) {
  std::vector<std::pair<double, double>> pauses;
  const Action a = PickAndPlace(0.004, &pauses);
  ASSERT_EQ(pauses.size(), 2u);
  const Segmentation s = Segment(a);
  ASSERT_EQ(s.pieces.size(), 5u);   // approach, grasp, carry, release, retreat
  ASSERT_EQ(s.boundaries_s.size(), 4u);
  EXPECT_NEAR(s.boundaries_s[0], pauses[0].first, 0.2);
  EXPECT_NEAR(s.boundaries_s[1], pauses[0].second, 0.2);
  EXPECT_NEAR(s.boundaries_s[2], pauses[1].first, 0.2);
  EXPECT_NEAR(s.boundaries_s[3], pauses[1].second, 0.2);
  EXPECT_EQ(s.pieces[0].begin, 0u);
  EXPECT_EQ(s.pieces.back().end, a.samples.size() - 1);
  for (std::size_t i = 1; i < s.pieces.size(); ++i) EXPECT_EQ(s.pieces[i].begin, s.pieces[i - 1].end);
  // the grasp piece contains the gripper closing; the pieces are valid actions
  const Action grasp = PieceOf(a, s.pieces[1], 2);
  EXPECT_EQ(grasp.name, "pick_and_place_seg2");
  EXPECT_EQ(grasp.samples.front().gripper, 0.0);
  EXPECT_EQ(grasp.samples.back().gripper, 1.0);
  EXPECT_DOUBLE_EQ(grasp.samples.front().t, 0.0);
  for (std::size_t i = 0; i < s.pieces.size(); ++i)
  {
    const std::vector<std::string> problems =
        ValidateAction(PieceOf(a, s.pieces[i], static_cast<int>(i + 1)), Robot(), Cell());
    EXPECT_TRUE(problems.empty()) << problems.front();
  }
}

TEST(Segment, APlainPauseCutsInItsMiddleAndShortStillnessDoesNot) {
  const MotionLimits lim = PlanningLimits(Robot(), Cell());
  Action a;
  a.name = "two_moves";
  a.period_s = 0.004;
  auto add = [&a](std::vector<ActionSample> piece) {
    for (std::size_t k = a.samples.empty() ? 0 : 1; k < piece.size(); ++k) {
      piece[k].t = a.samples.size() * 0.004;
      a.samples.push_back(piece[k]);
    }
  };
  const Vector6d p1 = Deg(20, 10, 0, 0, 80, 0), p2 = Deg(-20, 10, 0, 0, 80, 0);
  add(JointBlend(Robot(), Home(), p1, 0.0, lim, 0.004));
  const double t_pause = a.duration_s();
  add(std::vector<ActionSample>(251, a.samples.back()));   // 1.0 s still
  add(JointBlend(Robot(), p1, p2, 0.0, lim, 0.004));
  add(std::vector<ActionSample>(13, a.samples.back()));    // 0.05 s: too short to count
  add(JointBlend(Robot(), p2, Home(), 0.0, lim, 0.004));
  const Segmentation s = Segment(a);
  ASSERT_EQ(s.pieces.size(), 2u);
  EXPECT_NEAR(s.boundaries_s[0], t_pause + 0.5, 0.2);
}

}  // namespace
}  // namespace handjog::teach
