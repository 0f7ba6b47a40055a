// Proof that the safety checks can fail: with a stage of the safety layer switched off
// by a fixture config, the matching scenario fails on ground truth and the fuzz run
// reports violations; with the cell's real config the same runs pass.

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/files.h"
#include "scenario/fuzz.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

using handjog::testing::kRoot;

const ExpectationResult* Find(const ScenarioResult& r, const std::string& name) {
  for (const auto& e : r.expectations)
    if (e.name == name) return &e;
  return nullptr;
}

ScenarioResult RunWith(const std::string& scenario, const std::string& safety) {
  ScenarioSpec spec = LoadScenario(kRoot + "/scenarios/" + scenario);
  if (!safety.empty()) spec.safety = kRoot + "/" + safety;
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

TEST(SafetyProof, TheWholeBodySeesTheCapsuleTheOldPointsMissed) {
  // zones off, joint 2 jogged to its limit with the forearm up: the elbow origin,
  // wrist, flange, TCP and pad tips stay above the table guard, link_3's capsule not
  RunOptions o;
  o.render = false;
  o.write = false;
  const ScenarioResult r =
      RunScenario(LoadScenario(kRoot + "/tests/fixtures/elbow_under_table_guard.yaml"), o);
  const ExpectationResult* z = Find(r, "zone_clearance");
  ASSERT_NE(z, nullptr);
  EXPECT_FALSE(z->passed);
  EXPECT_EQ(z->detail.rfind("link_3 ", 0), 0u) << z->detail;
  EXPECT_NE(z->detail.find(" mm beyond wall table at t = "), std::string::npos) << z->detail;
  // at rest at the end, the recorded table distance is link_3's lowest point by hand:
  // the elbow at z 0.352 + 0.36 cos q2, the capsule 0.06 m back along the forearm
  // (direction (cos p, 0, -sin p) rotated about z, p = q2 + q3) and 0.055 m round
  const CycleSample& last = r.recording.samples.back();
  const int table = 5;
  ASSERT_EQ(r.recording.walls[table], "table");
  EXPECT_EQ(r.recording.geoms[last.wall_geom[table]], "link_3");
  const double q2 = last.q[1], p = last.q[1] + last.q[2];
  const double up = -std::sin(p);  // the forearm's z component
  EXPECT_NEAR(last.wall_distance[table],
              0.352 + 0.36 * std::cos(q2) + std::min(-0.06 * up, 0.19 * up) - 0.055 - 0.22, 1e-9);
  EXPECT_GT(z->measured, 100.0);  // mm
  EXPECT_NEAR(z->measured, -last.wall_distance[table] * 1e3, 1.0);
  // every old point stayed inside: the elbow origin is 10 mm above the guard
  EXPECT_GT(0.352 + 0.36 * std::cos(q2), 0.23);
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
  const std::string out = testing::TempDir("").string();
  FuzzOptions o;
  o.traces = 13;  // run 12 of seed 3 takes a fingertip through the right wall
  o.seed = 3;
  o.jobs = 2;
  o.shrink_runs = 0;  // tests/scenario/fuzz_test.cc proves the shrinking
  o.out_dir = out + "/off";
  o.safety = kRoot + "/tests/fixtures/safety_zones_off.yaml";
  const FuzzResult bad = RunFuzz(o);
  EXPECT_EQ(bad.runs, 13);
  EXPECT_FALSE(bad.ok());
  EXPECT_GT(bad.violations[0] + bad.violations[3], 0);  // zone penetration or obstacle contact
  EXPECT_TRUE(std::filesystem::exists(o.out_dir + "/fuzz.json"));
  o.out_dir = out + "/on";
  o.safety = kRoot + "/models/cell_safety.yaml";
  const FuzzResult good = RunFuzz(o);
  EXPECT_TRUE(good.ok()) << good.json.dump(2);
}

}  // namespace
}  // namespace handjog::scenario
