// RunSuite: --jobs N gives the reports --jobs 1 gives, byte for byte but for the
// wall times, the finish time and the run id; results come back in input order.

#include "scenario/suite_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/files.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {
namespace fs = std::filesystem;
using handjog::testing::kRoot;
using handjog::testing::ReadText;

// two cells' worth of configs (the fixture has its own safety file), frames
// rendered on both threads at once, one scenario over a LabComm link
std::vector<ScenarioSpec> Specs() {
  std::vector<ScenarioSpec> s;
  for (const char* f : {"/scenarios/wall_stop.yaml", "/tests/fixtures/wall_stop_unguarded.yaml",
                        "/scenarios/joint_limit.yaml", "/scenarios/joint_limit_labcomm_joint.yaml"})
    s.push_back(LoadScenario(kRoot + f));
  return s;
}

nlohmann::json Comparable(nlohmann::json j) {
  for (const char* k : {"wall_time_s", "finished_at", "run_id"}) j.erase(k);
  return j;
}

TEST(RunSuite, TwoJobsGiveTheReportsOfOne) {
  const fs::path out = handjog::testing::TempDir("suite_jobs");
  const std::vector<ScenarioSpec> specs = Specs();
  RunOptions o;
  o.out_dir = (out / "one").string();
  o.run_id = "one";
  std::vector<std::size_t> order;
  SuiteCallbacks cb;
  cb.result = [&](std::size_t i, const ScenarioResult&) { order.push_back(i); };
  const std::vector<ScenarioResult> one = RunSuite(specs, o, 1, cb);
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3}));
  o.out_dir = (out / "two").string();
  o.run_id = "two";
  order.clear();
  std::vector<std::size_t> done;
  cb.progress = [&](std::size_t d) { done.push_back(d); };
  const std::vector<ScenarioResult> two = RunSuite(specs, o, 2, cb);
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3}));  // input order
  EXPECT_EQ(done.back(), 4u);

  ASSERT_EQ(one.size(), specs.size());
  ASSERT_EQ(two.size(), specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::string& name = specs[i].name;
    EXPECT_EQ(one[i].name, name);
    EXPECT_EQ(two[i].name, name);
    EXPECT_EQ(two[i].report.value("run_id", ""), "two");
    const fs::path a = out / "one" / name, b = out / "two" / name;
    EXPECT_EQ(Comparable(handjog::testing::ReadJson(a / "report.json")).dump(),
              Comparable(handjog::testing::ReadJson(b / "report.json")).dump())
        << name;
    EXPECT_EQ(ReadText(a / "series.csv"), ReadText(b / "series.csv")) << name;
    // the frames too, rendered one at a time under the suite's mutex
    ASSERT_EQ(one[i].frames.size(), two[i].frames.size()) << name;
    for (std::size_t f = 0; f < one[i].frames.size(); ++f)
      EXPECT_EQ(ReadText(one[i].frames[f]), ReadText(two[i].frames[f])) << one[i].frames[f];
  }
  EXPECT_FALSE(one[1].passed);  // the fixture fails, in both
  EXPECT_FALSE(two[1].passed);
  EXPECT_GT(one[0].frames.size(), 0u);
  fs::remove_all(out);
}

TEST(RunSuite, ThreadsAndGlobs) {
  EXPECT_EQ(SuiteThreads(2, 5), 2);
  EXPECT_EQ(SuiteThreads(8, 3), 3);
  EXPECT_EQ(SuiteThreads(1, 0), 1);
  EXPECT_GE(SuiteThreads(0, 1000), 1);
  EXPECT_TRUE(GlobMatches("safety_wall_*", "safety_wall_table"));
  EXPECT_TRUE(GlobMatches("wall_stop*", "wall_stop"));
  EXPECT_TRUE(GlobMatches("joint_jog_[14]??", "joint_jog_123"));
  EXPECT_FALSE(GlobMatches("wall_stop", "wall_stop_labcomm_joint"));
  EXPECT_FALSE(GlobMatches("safety_*", "wall_stop"));
}

}  // namespace
}  // namespace handjog::scenario
