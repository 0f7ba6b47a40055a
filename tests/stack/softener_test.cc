// ControlStack's softener (control guide, "Hands surveillance", the input watchdog's
// ramp): after a loss of tracking the factor on every command ramps linearly from 0
// to 1 over watchdog.softener_s, and only after a loss: the first sight of the hands
// is not softened.

#include <vector>

#include <gtest/gtest.h>

#include "common/files.h"
#include "common/ideal_backend.h"
#include "hand/trace.h"
#include "hand/trace_source.h"
#include "safety/safety_config.h"
#include "safety/safety_config_yaml.h"
#include "stack/control_stack.h"

namespace handjog::stack {
namespace {

using ::handjog::testing::kRoot;

// a clap at 0.5 s engages linear mode with the hands still, 150 mm apart, at the
// origin (a zero twist); both hands lost on [1.0, 1.5) s; no noise
constexpr const char* kLossTrace = R"(version: 1
duration_s: 4.0
hands:
  left:
    start: {palm_mm: [-75, 200, 0]}
  right:
    start: {palm_mm: [75, 200, 0]}
events:
  - {t: 0.5, clap: {}}
  - {t: 1.0, lost: both, until: 1.5}
)";

struct Cycle {
  TimeNs now;
  double softener;
  MotionKind kind;
};

// runs the stack at 250 Hz over the trace against the ideal robot
std::vector<Cycle> DriveLoss() {
  StackConfig c;
  c.robot = kinematics::RobotModel::FromUrdfFile(kRoot + "/models/irb140.urdf");
  c.safety = safety::LoadSafetyConfig(kRoot + "/models/cell_safety.yaml");
  ControlStack stack;
  stack.Configure(c);
  const hand::Trace trace = hand::LoadTraceString(kLossTrace, "loss trace");
  hand::TraceSource source(trace);
  Vector6d q;
  q << 0, 0, 0, 0, M_PI / 2, 0;
  testing::IdealBackend robot(q, 0.004);
  std::vector<Cycle> out;
  testing::DriveIdeal(stack, source, robot, SecondsToNs(trace.duration_s), 4'000'000,
                      [&out](TimeNs now, const StepResult& r) {
                        out.push_back({now, r.softener, r.request.kind});
                      });
  return out;
}

TEST(SoftenerTest, RampsLinearlyOverTwoSecondsAfterALossOnly) {
  const std::vector<Cycle> cycles = DriveLoss();
  ASSERT_EQ(cycles.size(), 1001u);
  const TimeNs loss = 1'000'000'000, back = 1'500'000'000, full = 3'500'000'000;
  int ramp_cycles = 0;
  for (const Cycle& c : cycles) {
    if (c.now < loss) {
      // the first sight of the hands is not a reacquisition
      EXPECT_EQ(c.softener, 1.0) << "t = " << NsToSeconds(c.now);
    } else if (c.now < back) {
      // lost: a hold, whatever the factor
      EXPECT_EQ(c.kind, MotionKind::kHold) << "t = " << NsToSeconds(c.now);
    } else if (c.now < full) {
      // 0 on the cycle the hands are back, then (t - 1.5 s) / 2 s
      EXPECT_DOUBLE_EQ(c.softener, NsToSeconds(c.now - back) / 2.0)
          << "t = " << NsToSeconds(c.now);
      // still engaged (1.5 s < 2.5 s of loss): the zero twist at the origin, softened
      EXPECT_EQ(c.kind, MotionKind::kTwist) << "t = " << NsToSeconds(c.now);
      ++ramp_cycles;
    } else {
      EXPECT_EQ(c.softener, 1.0) << "t = " << NsToSeconds(c.now);
    }
  }
  EXPECT_EQ(ramp_cycles, 500);
  // engaged by the clap: a zero twist, not a hold, before the loss
  EXPECT_EQ(cycles[200].kind, MotionKind::kTwist);
  EXPECT_EQ(cycles[375].now, back);
  EXPECT_EQ(cycles[375].softener, 0.0);
  EXPECT_DOUBLE_EQ(cycles[625].softener, 0.5);
}

}  // namespace
}  // namespace handjog::stack
