// End-to-end: the runner and the handjog binary on real scenario files. These prove
// the checks can fail, that bad input gives exit 2 with one line naming file and
// line, and that a scenario is bit-identical from run to run.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/files.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

namespace fs = std::filesystem;
using handjog::testing::CommandResult;
using handjog::testing::kRoot;
using handjog::testing::TempDir;
using handjog::testing::WriteText;

// the binary with these arguments, its stdout and stderr together
CommandResult Handjog(const std::string& args) {
  return handjog::testing::RunCommand(std::string(HANDJOG_BINARY) + " " + args + " 2>&1");
}

const ExpectationResult* Find(const ScenarioResult& r, const std::string& name) {
  for (const auto& e : r.expectations)
    if (e.name == name) return &e;
  return nullptr;
}

TEST(ScenarioIntegration, WallStopPassesOnGroundTruth) {
  RunOptions o;
  o.write = false;
  const ScenarioResult r = RunScenario(LoadScenario(kRoot + "/scenarios/wall_stop.yaml"), o);
  ASSERT_TRUE(r.passed);
  const ExpectationResult* w = Find(r, "wall_stop(table)");
  ASSERT_NE(w, nullptr);
  EXPECT_LE(w->measured, 0.0);  // penetration, mm
}

TEST(ScenarioIntegration, RemovingTheWallFromTheSafetyConfigFailsTheCheck) {
  RunOptions o;
  o.write = false;
  const ScenarioResult r =
      RunScenario(LoadScenario(kRoot + "/tests/fixtures/wall_stop_unguarded.yaml"), o);
  EXPECT_FALSE(r.passed);
  const ExpectationResult* w = Find(r, "wall_stop(table)");
  ASSERT_NE(w, nullptr);
  EXPECT_FALSE(w->passed);
  EXPECT_GT(w->measured, 1.0);  // the TCP went more than a millimetre through the wall
}

TEST(ScenarioIntegration, SameScenarioTwiceGivesBitIdenticalReports) {
  const fs::path out = TempDir("determinism");
  RunOptions o;
  o.render = false;
  o.out_dir = (out / "a").string();
  ScenarioResult a = RunScenario(LoadScenario(kRoot + "/scenarios/wall_stop.yaml"), o);
  o.out_dir = (out / "b").string();
  ScenarioResult b = RunScenario(LoadScenario(kRoot + "/scenarios/wall_stop.yaml"), o);
  // what differs from run to run by design: the wall time and the finishing instant
  for (const char* k : {"wall_time_s", "finished_at"}) {
    a.report.erase(k);
    b.report.erase(k);
  }
  EXPECT_EQ(a.report.dump(), b.report.dump());
  EXPECT_GT(a.report["control_cycles"].get<long>(), 1000);
}

TEST(HandjogCli, WallStopExitsZeroAndWritesReportAndFrames) {
  const fs::path out = TempDir("cli_pass");
  const CommandResult r = Handjog("scenario " + kRoot + "/scenarios/wall_stop.yaml --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "wall_stop" / "report.json"));
  EXPECT_TRUE(fs::exists(out / "wall_stop" / "frame_0005.000s.png")) << r.output;
  EXPECT_NE(r.output.find("1 passed, 0 failed"), std::string::npos) << r.output;
}

TEST(HandjogCli, FailedExpectationExitsOne) {
  const fs::path out = TempDir("cli_fail");
  const CommandResult r =
      Handjog("scenario " + kRoot + "/tests/fixtures/wall_stop_unguarded.yaml --no-render --out " +
          out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL wall_stop_unguarded"), std::string::npos) << r.output;
}

// bad input: exit 2, exactly one line, naming the file and the line
void ExpectBadInput(const CommandResult& r, const std::string& expected_line) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "handjog: " + expected_line + "\n");
}

TEST(HandjogCli, MalformedScenarioNamesFileAndLine) {
  const fs::path d = TempDir("bad_scenario");
  const std::string f = WriteText(d / "bad.yaml",
                                  "version: 1\n"
                                  "trace: traces/wall_stop.yaml\n"
                                  "start_pose_deg: [0, 0, 0, 0, 90]\n"
                                  "expect:\n"
                                  "  - moved: {min_mm: 1}\n");
  ExpectBadInput(Handjog("scenario " + f), f + ":3: start_pose_deg must be a list of 6 numbers, not a list");
}

TEST(HandjogCli, UnsafeStartStatesAreRefusedNamingJointOrGeom) {
  // each fixture's comment derives its figure
  const std::string d = kRoot + "/tests/fixtures/";
  ExpectBadInput(Handjog("scenario " + d + "start_past_joint_limit.yaml --no-render"),
                 d + "start_past_joint_limit.yaml: start_pose_deg: joint 5 at 116.0 deg is outside "
                     "its range [-115.0, 115.0] by 1.0 deg");
  ExpectBadInput(Handjog("scenario " + d + "start_below_table_guard.yaml --no-render"),
                 d + "start_below_table_guard.yaml: start pose: link_3 is 106.1 mm beyond wall table");
  ExpectBadInput(Handjog("scenario " + d + "start_in_cabinet.yaml --no-render"),
                 d + "start_in_cabinet.yaml: start pose: link_5 touches cabinet (33.2 mm deep)");
}

TEST(HandjogCli, UnknownExpectationNamesFileAndLine) {
  const fs::path d = TempDir("bad_expect");
  const std::string f = WriteText(d / "bad.yaml",
                                  "version: 1\n"
                                  "trace: traces/wall_stop.yaml\n"
                                  "expect:\n"
                                  "  - moved: {min_mm: 1}\n"
                                  "  - teleport: {}\n");
  const CommandResult r = Handjog("scenario " + f);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output.rfind("handjog: " + f + ":5: unknown expectation 'teleport'", 0), 0u) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

// a grasp allowance must pair a robot geom with a cell geom, both in the model
TEST(HandjogCli, NoContactAllowNamesTheBadGeom) {
  const fs::path d = TempDir("bad_allow");
  const std::string head = "version: 1\ntrace: traces/wall_stop.yaml\nexpect:\n";
  const std::string swapped = WriteText(
      d / "swapped.yaml", head + "  - no_contact: {allow: [[box, pad_left]]}\n");
  ExpectBadInput(Handjog("scenario --no-render " + swapped),
                 swapped + ":4: no_contact allow: 'box' is not a robot geom");
  const std::string furniture = WriteText(
      d / "robot_pair.yaml", head + "  - no_contact: {allow: [[pad_left, pad_right]]}\n");
  ExpectBadInput(Handjog("scenario --no-render " + furniture),
                 furniture + ":4: no_contact allow: 'pad_right' is not a cell geom");
  const std::string missing = WriteText(
      d / "missing.yaml", head + "  - no_contact: {allow: [[pad_left, crate]]}\n");
  ExpectBadInput(Handjog("scenario --no-render " + missing),
                 missing + ":4: the cell has no geom 'crate'");
}

TEST(HandjogCli, MissingTraceNamesFileAndLine) {
  const fs::path d = TempDir("missing_trace");
  const std::string f = WriteText(d / "bad.yaml",
                                  "version: 1\n"
                                  "trace: traces/does_not_exist.yaml\n"
                                  "expect:\n"
                                  "  - moved: {min_mm: 1}\n");
  const CommandResult r = Handjog("scenario " + f);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output.rfind("handjog: " + f + ":2: file 'traces/does_not_exist.yaml' not found", 0), 0u)
      << r.output;
}

TEST(HandjogCli, MalformedTraceNamesFileAndLine) {
  const fs::path d = TempDir("bad_trace");
  const std::string t = WriteText(d / "t.yaml",
                                  "version: 1\n"
                                  "duration_s: 2\n"
                                  "hands:\n"
                                  "  left:\n"
                                  "    start: {palm_mm: [0, 200]}\n");
  ExpectBadInput(Handjog("trace expand " + t + " -o " + (d / "t.jsonl").string()),
                 t + ":5: palm_mm must be a list of 3 numbers, not a list");
  EXPECT_FALSE(fs::exists(d / "t.jsonl"));
}

TEST(HandjogCli, BadFlagIsOneLineExitTwo) {
  const CommandResult r = Handjog("scenario --frobnicate x.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

TEST(HandjogCli, FuzzWithNegativeJobsIsOneLineExitTwo) {
  const CommandResult r = Handjog("fuzz --traces 2 --jobs -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "handjog: --jobs: Value -1 not in range 0 to 1024 (see handjog --help)\n");
}

TEST(HandjogCli, FuzzJobsZeroRunsOnEveryCore) {
  const fs::path d = TempDir("fuzz_jobs0");
  const CommandResult r = Handjog("fuzz --traces 3 --seed 1 --jobs 0 --out " + d.string());
  nlohmann::json j;
  ASSERT_NO_THROW(j = handjog::testing::ReadJson(d / "fuzz.json")) << r.output;
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  EXPECT_EQ(j["jobs"], std::min(cores, 3));
  EXPECT_EQ(j["runs"], 3);
  // the exit code is the verdict
  EXPECT_EQ(r.exit_code, j["passed"].get<bool>() ? 0 : 1) << r.output;
  EXPECT_NE(r.output.find("fuzz: 3 runs, seed 1, "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" on " + std::to_string(std::min(cores, 3)) + " threads\n"), std::string::npos)
      << r.output;
}

TEST(HandjogCli, TraceExpandWritesOneFramePerLine) {
  const fs::path d = TempDir("expand");
  const CommandResult r =
      Handjog("trace expand " + kRoot + "/traces/wall_stop.yaml -o " + (d / "w.jsonl").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(d / "w.jsonl");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) ++n;
  EXPECT_EQ(n, 1501);  // 7.5 s at 200 Hz, both ends
}

}  // namespace
}  // namespace handjog::scenario
