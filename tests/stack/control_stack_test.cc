// ControlStack: one cycle end to end (gestures -> teleop -> safety), and the
// real-time promise: after Configure, Step performs zero heap allocations.

#include "stack/control_stack.h"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <new>

#include <gtest/gtest.h>

#include "core/allocation_counter.h"  // replaces operator new: this binary only
#include "hand/trace.h"
#include "kinematics/kinematics.h"
#include "safety/safety_config.h"
#include "safety/safety_config_yaml.h"

namespace handjog::stack {
namespace {

const std::string kRoot = HANDJOG_SOURCE_DIR;

StackConfig MakeConfig() {
  StackConfig c;
  c.robot = kinematics::RobotModel::FromUrdfFile(kRoot + "/models/irb140.urdf");
  c.safety = safety::LoadSafetyConfig(kRoot + "/models/cell_safety.yaml");
  c.mode = teleop::TeleopMode::kLinear;
  c.teleop.speed = teleop::SpeedOption::kFast;
  return c;
}

RobotState StartState() {
  RobotState s;
  s.position << 0, 0, 0, 0, M_PI / 2, 0;
  s.valid = true;
  return s;
}

// the scripted wall_stop trace (clap, hands down, hands back, clap), noiseless so
// the sphere is exactly 300 mm wide
hand::Trace WallStopTrace() {
  std::ifstream in(kRoot + "/traces/wall_stop.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto at = text.find("noise:");
  text.erase(at, text.find('\n', at) - at);
  return hand::LoadTraceString(text, "wall_stop (noiseless)");
}

// drives the stack with the trace's frames at 250 Hz, the state following the
// command exactly (an ideal robot), and calls f(now, result) each cycle
template <class F>
void Drive(ControlStack& stack, const hand::Trace& trace, F f) {
  RobotState state = StartState();
  stack.Start(state, 0);
  std::size_t next = 0;
  const TimeNs period = SecondsToNs(0.004);
  for (TimeNs now = 0; now <= SecondsToNs(trace.duration_s); now += period) {
    const HandFrame* fresh = nullptr;
    while (next < trace.frames.size() && trace.frames[next].timestamp <= now) fresh = &trace.frames[next++];
    const StepResult& r = stack.Step(now, fresh, state);
    state.position = r.command.position + r.command.velocity * 0.004;
    state.velocity = r.command.velocity;
    state.stamp = now;
    f(now, r);
  }
}

TEST(ControlStack, ClapEngagesAndHandsBelowOriginJogDown) {
  ControlStack stack;
  stack.Configure(MakeConfig());
  const hand::Trace trace = WallStopTrace();
  bool engaged_seen = false;
  double min_vz = 0.0;
  Drive(stack, trace, [&](TimeNs now, const StepResult& r) {
    if (now < SecondsToNs(0.9)) {
      EXPECT_FALSE(r.engaged) << NsToSeconds(now);
    }
    if (now > SecondsToNs(1.2) && now < SecondsToNs(6.0)) {
      EXPECT_TRUE(r.engaged) << NsToSeconds(now);
      engaged_seen = true;
    }
    if (r.request.kind == MotionKind::kTwist) min_vz = std::min(min_vz, r.request.twist[2]);
    if (now > SecondsToNs(7.0)) {
      EXPECT_FALSE(r.engaged);
    }
  });
  EXPECT_TRUE(engaged_seen);
  // hands 150 mm down, sphere 300 mm (modulation 2), Fast (3): 0.040 * 3 * 2
  EXPECT_NEAR(min_vz, -0.240, 1e-12);
}

TEST(ControlStack, StaleInputHolds) {
  ControlStack stack;
  stack.Configure(MakeConfig());
  const hand::Trace trace = WallStopTrace();
  RobotState state = StartState();
  stack.Start(state, 0);
  // one fresh frame, then nothing: after 100 ms the stack must hold with a status
  stack.Step(0, &trace.frames[0], state);
  const StepResult& r = stack.Step(SecondsToNs(0.104), nullptr, state);
  EXPECT_TRUE(r.status.Has(SafetyCode::kHaltStaleInput));
  EXPECT_EQ(r.command.velocity, Vector6d::Zero());
}

TEST(ControlStack, StepAllocatesNothingAfterConfigure) {
  ControlStack stack;
  stack.Configure(MakeConfig());
  const hand::Trace trace = WallStopTrace();
  long cycles = 0;
  long moving = 0;
  const long before = AllocationCount();
  CountAllocations(true);
  Drive(stack, trace, [&](TimeNs, const StepResult& r) {
    ++cycles;
    if (r.command.velocity.norm() > 0.0) ++moving;
  });
  CountAllocations(false);
  // the counter itself works: an allocation while counting is seen
  CountAllocations(true);
  auto* probe = new int(1);
  CountAllocations(false);
  delete probe;
  EXPECT_EQ(AllocationCount() - before, 1) << "allocations in " << cycles << " cycles";
  EXPECT_GT(moving, 100);  // the run really moved: engaged, jogging, walls
}

}  // namespace
}  // namespace handjog::stack
