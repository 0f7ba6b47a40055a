// ControlStack: one cycle end to end (gestures -> teleop -> safety) under the input
// watchdog, against the ideal robot (tests/common/ideal_backend.h), and the
// real-time promise: after Configure, Step performs zero heap allocations.

#include "stack/control_stack.h"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <new>

#include <gtest/gtest.h>

#include "common/files.h"
#include "common/ideal_backend.h"
#include "core/allocation_counter.h"  // replaces operator new: this binary only
#include "hand/trace.h"
#include "hand/trace_source.h"
#include "kinematics/kinematics.h"
#include "safety/safety_config.h"
#include "safety/safety_config_yaml.h"
#include "teach/action.h"
#include "teach/trajectory.h"
#include "teleop/menu_view.h"

namespace handjog::stack {
namespace {

using ::handjog::testing::kRoot;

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

// drives the stack with the trace's frames at 250 Hz against the ideal robot and
// calls f(now, result) each cycle
template <class F>
void Drive(ControlStack& stack, const hand::Trace& trace, F f) {
  hand::TraceSource source(trace);
  testing::IdealBackend robot(StartState().position, 0.004);
  testing::DriveIdeal(stack, source, robot, SecondsToNs(trace.duration_s), SecondsToNs(0.004), f);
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
  // one fresh frame, then nothing: 100 ms later it is not stale yet, one cycle
  // after that the stack holds with a status
  stack.Step(0, &trace.frames[0], state);
  EXPECT_FALSE(stack.Step(SecondsToNs(0.100), nullptr, state).status.Has(SafetyCode::kHaltStaleInput));
  const StepResult& r = stack.Step(SecondsToNs(0.104), nullptr, state);
  EXPECT_TRUE(r.status.Has(SafetyCode::kHaltStaleInput));
  EXPECT_EQ(r.command.velocity, Vector6d::Zero());
}

TEST(ControlStack, TheStaleLimitIsTheWatchdogsOneValue) {
  StackConfig c = MakeConfig();
  c.watchdog.stale_input_s = 0.2;
  ControlStack stack;
  stack.Configure(c);
  EXPECT_EQ(stack.watchdog().config().stale_input_s, 0.2);
  const hand::Trace trace = WallStopTrace();
  RobotState state = StartState();
  stack.Start(state, 0);
  stack.Step(0, &trace.frames[0], state);
  EXPECT_FALSE(stack.Step(SecondsToNs(0.2), nullptr, state).status.Has(SafetyCode::kHaltStaleInput));
  EXPECT_TRUE(stack.Step(SecondsToNs(0.204), nullptr, state).status.Has(SafetyCode::kHaltStaleInput));
}

TEST(ControlStack, ABadWatchdogConfigNamesTheField) {
  StackConfig c = MakeConfig();
  c.watchdog.stale_input_s = 0.0;
  ControlStack stack;
  try {
    stack.Configure(c);
    FAIL() << "configured with stale_input_s = 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "stale_input_s must be positive and finite");
  }
  c = MakeConfig();
  c.watchdog.softener_s = -1.0;
  try {
    stack.Configure(c);
    FAIL() << "configured with softener_s = -1";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "softener_s must be non-negative and finite");
  }
}

TEST(ControlStack, LinkLossHoldsDisengagesAndResynchronisesOnReturn) {
  ControlStack stack;
  stack.Configure(MakeConfig());
  const hand::Trace trace = WallStopTrace();
  hand::TraceSource source(trace);
  testing::IdealBackend robot(StartState().position, 0.004);
  HandFrame frame;
  stack.Start(robot.ReadState(), 0);
  TimeNs now = 0;
  auto cycle = [&]() -> const StepResult& {
    const bool fresh = source.Poll(now, &frame);
    const StepResult& r = stack.Step(now, fresh ? &frame : nullptr, robot.ReadState());
    robot.WriteCommand(r.command);
    now += SecondsToNs(0.004);
    return r;
  };
  // engaged by 2.5 s (the clap at 1 s)
  while (now < SecondsToNs(2.5)) cycle();
  ASSERT_TRUE(stack.last().engaged);
  // the link drops: hold and disengage at once
  robot.set_valid(false);
  const StepResult& lost = cycle();
  EXPECT_TRUE(lost.status.Has(SafetyCode::kHaltLinkLost));
  EXPECT_FALSE(lost.engaged);
  // the robot "moved" while the link was down: the first state after it is the
  // reference the next command starts from
  Vector6d moved = robot.state().position;
  moved[0] += 0.05;
  robot = testing::IdealBackend(moved, 0.004);
  const StepResult& back = cycle();
  EXPECT_FALSE(back.status.Has(SafetyCode::kHaltLinkLost));
  EXPECT_EQ(back.command.position, moved);
  EXPECT_FALSE(back.engaged);   // motion resumes only after a fresh clap
}

// Issue 16, item 10: a measured state that jumps (a fake robot whose joint 1 reads
// 1 rad further from one cycle to the next and then stands there) holds the stack
// with kHaltInconsistentState, disengaged; after resync_samples consistent cycles it
// resynchronises with the robot, and motion resumes only after a fresh clap.
TEST(ControlStack, AJumpInTheMeasuredStateHoldsResynchronisesAndNeedsANewEngage) {
  ControlStack stack;
  stack.Configure(MakeConfig());
  const int resync = stack.config().state_check.resync_samples;
  const hand::Trace trace = WallStopTrace();
  hand::TraceSource source(trace);
  testing::IdealBackend robot(StartState().position, 0.004);
  HandFrame frame;
  stack.Start(robot.ReadState(), 0);
  TimeNs now = 0;
  bool follow = true;   // the fake robot follows the commands, or stands still
  auto cycle = [&]() -> const StepResult& {
    const bool fresh = source.Poll(now, &frame);
    const StepResult& r = stack.Step(now, fresh ? &frame : nullptr, robot.ReadState());
    if (follow) robot.WriteCommand(r.command);
    now += SecondsToNs(0.004);
    return r;
  };
  // engaged and jogging down by 2.5 s (the clap at 1 s): no fault while it moves
  while (now < SecondsToNs(2.5)) {
    const StepResult& r = cycle();
    EXPECT_FALSE(r.status.Has(SafetyCode::kHaltInconsistentState)) << NsToSeconds(now);
  }
  ASSERT_TRUE(stack.last().engaged);
  ASSERT_GT(stack.last().command.velocity.norm(), 0.0);
  const Vector6d before = stack.safety().reference();
  // the measured joint 1 jumps by 1 rad and the robot stands there
  Vector6d jumped = robot.state().position;
  jumped[0] += 1.0;
  robot = testing::IdealBackend(jumped, 0.004);
  follow = false;
  for (int k = 0; k < resync; ++k) {
    const StepResult& r = cycle();
    EXPECT_TRUE(r.status.Has(SafetyCode::kHaltInconsistentState)) << k;
    EXPECT_EQ(r.status.worst, SafetyCode::kHaltInconsistentState) << k;
    EXPECT_FALSE(r.engaged) << k;
    // held at the old reference (a controlled stop), never toward the jumped state
    EXPECT_LT((r.command.position - before).cwiseAbs().maxCoeff(), 0.01) << k;
  }
  EXPECT_EQ(stack.state_check().faults(), 1);
  EXPECT_GT(stack.state_check().worst_ratio(), 10.0);
  // the resync_samples-th consistent state ends the fault: the reference is the robot's
  const StepResult& back = cycle();
  EXPECT_FALSE(back.status.Has(SafetyCode::kHaltInconsistentState));
  EXPECT_FALSE(back.engaged);
  EXPECT_EQ(back.command.position, jumped);
  EXPECT_EQ(back.command.velocity, Vector6d::Zero());
  follow = true;
  // the hands still ask to jog down (until 5.5 s), but nothing moves before a clap
  while (now < SecondsToNs(6.5)) {
    const StepResult& r = cycle();
    EXPECT_FALSE(r.engaged) << NsToSeconds(now);
    EXPECT_EQ(r.command.velocity, Vector6d::Zero()) << NsToSeconds(now);
    EXPECT_FALSE(r.status.Has(SafetyCode::kHaltInconsistentState)) << NsToSeconds(now);
  }
  // the clap at 6.6 s engages again
  while (now < SecondsToNs(7.0)) cycle();
  EXPECT_TRUE(stack.last().engaged);
  EXPECT_EQ(stack.state_check().faults(), 1);
}

TEST(ControlStack, TheStateCheckAllowsTopSpeedAndASlowerRobotSide) {
  safety::StateConsistency check;
  Vector6d top;
  top << 4, 4, 4, 6, 6, 8;
  check.Configure(top, 0.004, safety::StateCheckConfig{});
  RobotState s = StartState();
  check.Start(s, 0);
  TimeNs now = 0;
  // joint 6 at 3x its top speed every cycle: just inside the tolerance
  for (int k = 0; k < 10; ++k) {
    now += SecondsToNs(0.004);
    s.position[5] += 3 * 8 * 0.004 * 0.999;
    EXPECT_FALSE(check.Update(now, s).inconsistent) << k;
  }
  // a robot side that sends every third cycle: the same state twice, then three
  // periods of motion at once, is consistent
  for (int k = 0; k < 12; ++k) {
    now += SecondsToNs(0.004);
    if (k % 3 == 2) s.position[0] += 3 * 4 * 0.004 * 3 * 0.99;
    EXPECT_FALSE(check.Update(now, s).inconsistent) << k;
  }
  // 3x the top speed and a bit, in one period: a fault
  now += SecondsToNs(0.004);
  s.position[1] += 3 * 4 * 0.004 * 1.01;
  EXPECT_TRUE(check.Update(now, s).inconsistent);
  EXPECT_EQ(check.faults(), 1);
  // a non-finite position is a fault too; a link loss (invalid) is not judged and
  // the first valid state after it is the new baseline
  safety::StateConsistency c2;
  c2.Configure(top, 0.004, safety::StateCheckConfig{});
  RobotState t = StartState();
  c2.Start(t, 0);
  t.position[2] = NAN;
  EXPECT_TRUE(c2.Update(SecondsToNs(0.004), t).inconsistent);
  t = StartState();
  t.valid = false;
  EXPECT_FALSE(c2.Update(SecondsToNs(0.008), t).inconsistent);
  t.valid = true;
  t.position[0] += 2.0;
  EXPECT_FALSE(c2.Update(SecondsToNs(0.012), t).inconsistent);
  EXPECT_THROW(c2.Configure(top, 0.004, safety::StateCheckConfig{0.5, 25}), std::invalid_argument);
  EXPECT_THROW(c2.Configure(top, 0.004, safety::StateCheckConfig{3.0, 0}), std::invalid_argument);
}

TEST(ControlStack, APlaybackRunsWithoutTheHands) {
  ControlStack stack;
  StackConfig c = MakeConfig();
  c.mode = teleop::TeleopMode::kIdle;
  stack.Configure(c);
  // a smooth action within the planning limits: joint 1 from 0 to 0.2 rad
  Vector6d q1 = StartState().position;
  q1[0] = 0.2;
  teach::Action a;
  a.name = "turn";
  a.period_s = 0.004;
  a.samples = teach::JointBlend(c.robot, StartState().position, q1, 0.0,
                                teach::PlanningLimits(c.robot, c.safety), 0.004);
  // the robot starts elsewhere, so the playback approaches first
  Vector6d q0 = StartState().position;
  q0[1] = 0.1;
  testing::IdealBackend robot(q0, 0.004);
  stack.Start(robot.ReadState(), 0);
  stack.teach().StartPlayback(a);
  const std::size_t approach = stack.teach().player().approach_samples();
  ASSERT_GT(approach, 10u);
  // no hand frame ever: the playback still commands every sample, unsoftened, and
  // once it ends the stack holds on stale input where the action ended
  long played = 0;
  bool ended = false;
  for (TimeNs now = 0; !ended; now += SecondsToNs(0.004)) {
    ASSERT_LT(now, SecondsToNs(10.0));
    const StepResult& r = stack.Step(now, nullptr, robot.ReadState());
    robot.WriteCommand(r.command);
    if (r.teach_status.playing) {
      ++played;
      EXPECT_FALSE(r.status.Has(SafetyCode::kHaltStaleInput)) << NsToSeconds(now);
      EXPECT_EQ(r.softener, 1.0);
      if (played == 1) {
        EXPECT_LT((r.command.position - q0).norm(), 1e-12);
      }
    } else {
      ended = true;
      EXPECT_TRUE(r.teach_status.play_done);
      EXPECT_FALSE(r.teach_status.play_stopped);
      EXPECT_TRUE(r.status.Has(SafetyCode::kHaltStaleInput));
      EXPECT_LT((r.command.position - q1).norm(), 1e-12);
    }
  }
  // the approach and every sample but the last (where it ends) commanded once
  EXPECT_EQ(played, static_cast<long>(approach + a.samples.size() - 1));
}

TEST(ControlStack, TheMenuStateProjectsToTheScreensView) {
  ControlStack stack;
  StackConfig c = MakeConfig();
  c.mode = teleop::TeleopMode::kIdle;
  stack.Configure(c);
  const RobotState state = StartState();
  stack.Start(state, 0);
  const StepResult& r = stack.Step(0, nullptr, state);
  const teleop::MenuView v = teleop::ViewOf(r.menu, r.options, r.joint);
  EXPECT_EQ(v.id, teleop::MenuId::kMain);
  EXPECT_STREQ(v.items[0].label, "Teaching");
  EXPECT_STREQ(v.items[4].label, "Specular imitation");
  EXPECT_EQ(v.page, 0);
  EXPECT_EQ(v.page_count, 1);
  for (bool on : v.active) EXPECT_FALSE(on);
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
