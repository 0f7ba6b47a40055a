// The MuJoCo twin's axis drives: holding a pose under gravity, tracking a moving
// reference, the watchdog bringing the arm to standstill, and load-time errors.

#include "backend/sim/sim_backend.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/files.h"
#include "core/errors.h"

namespace handjog::backend {
namespace {

const std::string kCell = handjog::testing::kRoot + "/models/lab_cell.xml";
constexpr double kPeriod = 0.004;

Vector6d Pose() {
  Vector6d q;
  q << 0.3, 0.2, 0.1, 0.5, 1.2, -0.4;
  return q;
}

// steps the twin for `seconds`, writing `cmd` every control period if `send`
void StepFor(SimBackend& sim, double seconds, JointCommand* cmd, bool send) {
  const int steps = static_cast<int>(std::lround(seconds / NsToSeconds(sim.timestep())));
  const int per_cycle = static_cast<int>(std::lround(kPeriod / NsToSeconds(sim.timestep())));
  for (int i = 0; i < steps; ++i) {
    if (send && i % per_cycle == 0) {
      sim.WriteCommand(*cmd);
      cmd->position += cmd->velocity * kPeriod;
    }
    sim.Step();
  }
}

TEST(SimBackend, HoldsAPoseUnderGravity) {
  auto sim = SimBackend::Load(kCell);
  sim->Reset(Pose());
  JointCommand hold;
  hold.position = Pose();
  StepFor(*sim, 1.0, &hold, true);
  const RobotState s = sim->ReadState();
  EXPECT_LT((s.position - Pose()).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT(s.velocity.cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(sim->warning_count(), 0);
  EXPECT_EQ(s.stamp, SecondsToNs(1.0));
}

TEST(SimBackend, TracksAMovingReference) {
  auto sim = SimBackend::Load(kCell);
  sim->Reset(Pose());
  JointCommand cmd;
  cmd.position = Pose();
  cmd.velocity << 0.3, -0.2, 0.2, 0.5, -0.4, 0.6;  // rad/s, constant
  StepFor(*sim, 0.5, &cmd, true);
  const RobotState s = sim->ReadState();
  // the reference of the last command interpolated to now is where the next
  // command would start
  // 0.5 mrad is about 0.4 mm at the TCP: the drive lags by less than that
  EXPECT_LT((s.position - cmd.position).cwiseAbs().maxCoeff(), 5e-4);
  EXPECT_LT((s.velocity - cmd.velocity).cwiseAbs().maxCoeff(), 2e-3);
}

TEST(SimBackend, WatchdogBringsTheArmToStandstill) {
  auto sim = SimBackend::Load(kCell);
  sim->Reset(Pose());
  JointCommand cmd;
  cmd.position = Pose();
  cmd.velocity << 0.5, 0.3, -0.3, 0.8, 0.6, 1.0;
  StepFor(*sim, 0.3, &cmd, true);
  ASSERT_GT(sim->ReadState().velocity.norm(), 0.5);
  // the commands stop: within the watchdog and its ramp the axes come to rest
  StepFor(*sim, 0.6, &cmd, false);
  const RobotState s = sim->ReadState();
  EXPECT_LT(s.velocity.cwiseAbs().maxCoeff(), 1e-4);
  // and they did not run on: at most watchdog + half the ramp of travel at speed
  const double travel_limit = 0.5 * (sim->drive().watchdog_s + 0.05 + kPeriod) + 1e-3;
  EXPECT_LT(std::abs(s.position[0] - cmd.position[0]), travel_limit);
}

TEST(SimBackend, GripperReadsAsAFractionClosed) {
  auto sim = SimBackend::Load(kCell);
  sim->Reset(Pose(), 0.0);
  EXPECT_NEAR(sim->ReadState().gripper, 0.0, 1e-12);
  sim->Reset(Pose(), 1.0);
  EXPECT_NEAR(sim->ReadState().gripper, 1.0, 1e-12);
}

TEST(SimBackend, KnowsWhichGeomsAreTheRobots) {
  auto sim = SimBackend::Load(kCell);
  const mjModel* m = sim->model();
  EXPECT_FALSE(sim->IsRobotGeom(mj_name2id(m, mjOBJ_GEOM, "table")));
  EXPECT_FALSE(sim->IsRobotGeom(mj_name2id(m, mjOBJ_GEOM, "box")));
  int robot = 0;
  for (int g = 0; g < m->ngeom; ++g) robot += sim->IsRobotGeom(g);
  EXPECT_GT(robot, 8);  // base, six links, gripper, fingers
}

TEST(SimBackend, TwinsSharingOneModelStepExactlyLikeOneOfItsOwn) {
  // two twins over one model, stepped interleaved, and a twin with its own model
  const MjModelPtr model = LoadMjcf(kCell);
  auto a = SimBackend::Share(model.get(), kCell);
  auto b = SimBackend::Share(model.get(), kCell);
  auto own = SimBackend::Load(kCell);
  EXPECT_TRUE(a->shares_model());
  EXPECT_FALSE(own->shares_model());
  EXPECT_EQ(a->model(), model.get());
  for (SimBackend* s : {a.get(), b.get(), own.get()}) s->Reset(Pose());
  JointCommand ca, cb, co;
  ca.position = cb.position = co.position = Pose();
  ca.velocity << 0.3, -0.2, 0.2, 0.5, -0.4, 0.6;
  cb.velocity = -ca.velocity;
  co.velocity = ca.velocity;
  for (int cycle = 0; cycle < 100; ++cycle) {
    StepFor(*a, kPeriod, &ca, true);
    StepFor(*b, kPeriod, &cb, true);
    StepFor(*own, kPeriod, &co, true);
  }
  // bit for bit: the shared model is only read, each twin's state is its own
  const RobotState sa = a->ReadState(), so = own->ReadState();
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(sa.position[i], so.position[i]) << "joint " << i + 1;
    EXPECT_EQ(sa.velocity[i], so.velocity[i]) << "joint " << i + 1;
  }
  EXPECT_LT(b->ReadState().position[0], Pose()[0] - 0.1);  // b went the other way
}

TEST(SimBackend, ASharedModelKeepsItsTimestep) {
  const MjModelPtr model = LoadMjcf(kCell);
  auto sim = SimBackend::Share(model.get(), kCell);
  const double dt = model->opt.timestep;
  sim->SetTimestep(dt);  // the model's own step: nothing to change
  EXPECT_EQ(sim->timestep(), SecondsToNs(dt));
  try {
    sim->SetTimestep(0.002);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "physics timestep 0.002000 s: the twin shares its model (read-only), whose step is "
              "0.001000 s");
  }
  EXPECT_EQ(model->opt.timestep, dt);
}

TEST(SimBackend, MissingModelIsAnInputErrorNamingTheFile) {
  try {
    SimBackend::Load("/nonexistent/cell.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/cell.xml: cannot load MJCF: ", 0), 0u)
        << e.what();
  }
}

TEST(SimBackend, LoadMjcfNamesTheFile) {
  try {
    LoadMjcf("/nonexistent/cell.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/cell.xml: cannot load MJCF: ", 0), 0u)
        << e.what();
  }
}

TEST(SimBackend, ModelWithoutTheArmIsAnInputError) {
  try {
    SimBackend::Load(handjog::testing::kRoot + "/tests/fixtures/no_robot.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("model has no joint named 'joint_1'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace handjog::backend
