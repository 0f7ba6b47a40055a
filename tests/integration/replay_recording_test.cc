// A recorded Leap session replays through the scenario runner exactly like the
// scripted trace it was recorded from: scenarios/replay_recording.yaml replays
// traces/record_demo.jsonl (recorded through `handjog leap-serve` + `handjog trace
// record`, see traces/README.md); the same scenario on traces/record_demo.yaml must
// give the same verdict, the same figures and the same ground-truth path.

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "common/files.h"
#include "hand/leap_json.h"
#include "hand/trace.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

using handjog::testing::kRoot;

TEST(ReplayRecording, TheCommittedRecordingIsItsTraceOnTheWire) {
  // the version message the service sent, then exactly what `trace expand` writes:
  // if traces/record_demo.yaml changes, record the .jsonl again (traces/README.md)
  std::ifstream rec(kRoot + "/traces/record_demo.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(rec, line));
  EXPECT_EQ(line, R"({"serviceVersion":"handjog-leap-serve","version":6})");
  std::ostringstream expanded;
  hand::WriteTraceJsonl(hand::LoadTraceFile(kRoot + "/traces/record_demo.yaml"), expanded);
  std::istringstream want(expanded.str());
  std::string want_line;
  long lines = 0;
  while (std::getline(want, want_line)) {
    ASSERT_TRUE(std::getline(rec, line)) << "the recording ends after " << lines << " frames";
    ASSERT_EQ(line, want_line) << "frame line " << lines + 1;
    ++lines;
  }
  EXPECT_FALSE(std::getline(rec, line)) << "the recording has more lines than the trace";
  EXPECT_EQ(lines, 351);   // 3.5 s at 100 Hz, both ends
}

TEST(ReplayRecording, ReplaysExactlyLikeTheScriptedTrace) {
  RunOptions o;
  o.write = false;
  o.render = false;
  const ScenarioSpec recorded_spec = LoadScenario(kRoot + "/scenarios/replay_recording.yaml");
  ASSERT_NE(recorded_spec.trace.find("record_demo.jsonl"), std::string::npos);
  ScenarioSpec scripted_spec = recorded_spec;
  scripted_spec.trace = kRoot + "/traces/record_demo.yaml";
  scripted_spec.name = "replay_scripted";
  const ScenarioResult recorded = RunScenario(recorded_spec, o);
  const ScenarioResult scripted = RunScenario(scripted_spec, o);

  // the same verdict and the same measured figures, expectation by expectation
  EXPECT_TRUE(recorded.passed);
  EXPECT_EQ(recorded.passed, scripted.passed);
  ASSERT_EQ(recorded.expectations.size(), scripted.expectations.size());
  for (std::size_t i = 0; i < recorded.expectations.size(); ++i) {
    const ExpectationResult& a = recorded.expectations[i];
    const ExpectationResult& b = scripted.expectations[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.passed, b.passed) << a.name;
    EXPECT_EQ(a.measured, b.measured) << a.name;
    EXPECT_EQ(a.detail, b.detail) << a.name;
  }
  EXPECT_EQ(recorded.report["status_cycles"], scripted.report["status_cycles"]);
  EXPECT_EQ(recorded.report["engaged_cycles"], scripted.report["engaged_cycles"]);

  // the twin's joint positions cycle by cycle (MuJoCo qpos), and the TCP they put
  // the arm at
  const auto robot = kinematics::RobotModel::FromUrdfFile(kRoot + "/models/irb140.urdf");
  const auto& ra = recorded.recording.samples;
  const auto& sa = scripted.recording.samples;
  ASSERT_EQ(ra.size(), sa.size());
  ASSERT_GT(ra.size(), 800u);   // 3.5 s of 4 ms cycles
  double max_dq = 0.0, max_tcp_mm = 0.0, path_mm = 0.0;
  long identical = 0;
  for (std::size_t k = 0; k < ra.size(); ++k) {
    ASSERT_EQ(ra[k].t, sa[k].t);
    max_dq = std::max(max_dq, (ra[k].q - sa[k].q).cwiseAbs().maxCoeff());
    identical += ra[k].q == sa[k].q;
    const Vector3d pa = kinematics::TcpPose(robot, ra[k].q).translation();
    const Vector3d pb = kinematics::TcpPose(robot, sa[k].q).translation();
    max_tcp_mm = std::max(max_tcp_mm, (pa - pb).norm() * 1e3);
    if (k > 0) path_mm += (pa - kinematics::TcpPose(robot, ra[k - 1].q).translation()).norm() * 1e3;
  }
  EXPECT_LE(max_tcp_mm, 1e-6);
  EXPECT_GT(path_mm, 50.0);   // it did move: the comparison means something
  std::printf("[ figures ] %zu cycles, TCP path %.1f mm; recorded vs scripted: max |dq| %.3g rad, "
              "max TCP difference %.3g mm, %ld of %zu cycles bit-identical\n",
              ra.size(), path_mm, max_dq, max_tcp_mm, identical, ra.size());
}

}  // namespace
}  // namespace handjog::scenario
