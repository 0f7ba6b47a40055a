// Proof that the safety checks can fail: with a stage of the safety layer switched off
// by a fixture config, the matching scenario fails on ground truth and the fuzz run
// reports violations; with the cell's real config the same runs pass.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "scenario/fuzz.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

const std::string kSrc = HANDJOG_SOURCE_DIR;

const ExpectationResult* Find(const ScenarioResult& r, const std::string& name) {
  for (const auto& e : r.expectations)
    if (e.name == name) return &e;
  return nullptr;
}

ScenarioResult RunWith(const std::string& scenario, const std::string& safety) {
  ScenarioSpec spec = LoadScenario(kSrc + "/scenarios/" + scenario);
  if (!safety.empty()) spec.safety = kSrc + "/" + safety;
  RunOptions o;
  o.render = false;
  o.write = false;
  return RunScenario(spec, o);
}

TEST(SafetyProof, ZonesOffLetTheWallStopScenarioFail) {
  const ScenarioResult ok = RunWith("safety_wall_table.yaml", "");
  EXPECT_TRUE(ok.passed);
  const ScenarioResult bad = RunWith("safety_wall_table.yaml", "tests/fixtures/safety_zones_off.yaml");
  EXPECT_FALSE(bad.passed);
  const ExpectationResult* z = Find(bad, "zone_clearance");
  ASSERT_NE(z, nullptr);
  EXPECT_FALSE(z->passed);
  EXPECT_GT(z->measured, 1.0);  // mm beyond the table guard
}

TEST(SafetyProof, SelfCollisionOffLetsTheFoldTouch) {
  const ScenarioResult ok = RunWith("safety_fold_gripper.yaml", "");
  EXPECT_TRUE(ok.passed);
  const ScenarioResult bad =
      RunWith("safety_fold_gripper.yaml", "tests/fixtures/safety_self_collision_off.yaml");
  const ExpectationResult* s = Find(bad, "no_self_contact");
  ASSERT_NE(s, nullptr);
  EXPECT_FALSE(s->passed) << s->detail;
  EXPECT_FALSE(bad.passed);
}

TEST(SafetyProof, FuzzReportsViolationsWithZonesOffAndNoneWithTheCellConfig) {
  const std::string out = (std::filesystem::temp_directory_path() / "handjog_fuzz_proof").string();
  FuzzOptions o;
  o.traces = 13;  // run 12 of seed 3 takes a fingertip through the right wall
  o.seed = 3;
  o.jobs = 2;
  o.shrink_runs = 0;  // tests/scenario/fuzz_test.cc proves the shrinking
  o.out_dir = out + "/off";
  o.safety = kSrc + "/tests/fixtures/safety_zones_off.yaml";
  const FuzzResult bad = RunFuzz(o);
  EXPECT_EQ(bad.runs, 13);
  EXPECT_FALSE(bad.ok());
  EXPECT_GT(bad.violations[0] + bad.violations[3], 0);  // zone penetration or obstacle contact
  EXPECT_TRUE(std::filesystem::exists(o.out_dir + "/fuzz.json"));
  o.out_dir = out + "/on";
  o.safety = kSrc + "/models/cell_safety.yaml";
  const FuzzResult good = RunFuzz(o);
  EXPECT_TRUE(good.ok()) << good.json.dump(2);
}

}  // namespace
}  // namespace handjog::scenario
