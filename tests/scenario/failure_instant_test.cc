// When an expectation first failed (ExpectationResult::failed_at_s, the report's
// first_failure_s): the instant a violation began, seen by the monitor as it
// happened, which the frames, plots and the suite page show.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "common/files.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

using handjog::testing::kRoot;

ScenarioResult RunQuiet(const ScenarioSpec& spec) {
  RunOptions o;
  o.render = false;
  o.write = false;
  return RunScenario(spec, o);
}

const ExpectationResult& Named(const ScenarioResult& r, const std::string& name) {
  for (const auto& e : r.expectations)
    if (e.name == name) return e;
  ADD_FAILURE() << "no expectation " << name;
  static const ExpectationResult kNone;
  return kNone;
}

TEST(FailureInstant, AWallStopFailsWhereThePenetrationBegins) {
  // the table guard is gone from the safety config: the TCP goes through the table
  const ScenarioSpec spec = LoadScenario(kRoot + "/tests/fixtures/wall_stop_unguarded.yaml");
  const ScenarioResult r = RunQuiet(spec);
  ASSERT_FALSE(r.passed);
  const ExpectationResult& wall = Named(r, "wall_stop(table)");
  ASSERT_TRUE(wall.failed_at_s.has_value());
  const double t = *wall.failed_at_s;
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, r.report["sim_time_s"].get<double>() - 1.0) << "the fall-back end time, not the instant";
  // the same run cut just before that instant has not entered the table yet; cut
  // just after, it has
  ScenarioSpec before = spec, after = spec;
  before.duration_s = t - 0.002;
  after.duration_s = t + 0.002;
  EXPECT_EQ(Named(RunQuiet(before), "wall_stop(table)").measured, 0.0);
  EXPECT_GT(Named(RunQuiet(after), "wall_stop(table)").measured, 0.0);
  // the run's first failure is the earliest of its failures
  ASSERT_TRUE(r.first_failure_s.has_value());
  for (const auto& e : r.expectations) {
    if (e.passed) continue;
    EXPECT_LE(*r.first_failure_s, *e.failed_at_s) << e.name;
  }
  EXPECT_EQ(r.report["first_failure_s"].get<double>(), *r.first_failure_s);
}

TEST(FailureInstant, AContactFailsAtTheStepItTouches) {
  const ScenarioResult r = RunQuiet(LoadScenario(kRoot + "/tests/fixtures/wall_stop_unguarded.yaml"));
  const ExpectationResult& contact = Named(r, "no_contact");
  ASSERT_FALSE(contact.passed);
  ASSERT_TRUE(contact.failed_at_s.has_value());
  // its detail names the first touch: "<geom> touched <geom> at t = 2.910"
  const std::size_t at = contact.detail.find("at t = ");
  ASSERT_NE(at, std::string::npos) << contact.detail;
  EXPECT_NEAR(*contact.failed_at_s, std::atof(contact.detail.c_str() + at + 7), 1e-3);
}

TEST(FailureInstant, WhatOnlyTheEndJudgesFailsAtTheEnd) {
  // tool0 cannot have moved 5 m: judged on where it ends, so failed at the end
  ScenarioSpec spec = LoadScenario(kRoot + "/scenarios/wall_stop.yaml");
  spec.expect.push_back({"moved", 0, YAML::Load("{point: tool0, min_mm: 5000}")});
  const ScenarioResult r = RunQuiet(spec);
  const ExpectationResult& moved = Named(r, "moved(tool0)");
  ASSERT_FALSE(moved.passed);
  ASSERT_TRUE(moved.failed_at_s.has_value());
  EXPECT_DOUBLE_EQ(*moved.failed_at_s, r.report["sim_time_s"].get<double>());
}

TEST(FailureInstant, APassingRunHasNone) {
  const ScenarioResult r = RunQuiet(LoadScenario(kRoot + "/scenarios/wall_stop.yaml"));
  ASSERT_TRUE(r.passed);
  EXPECT_FALSE(r.first_failure_s.has_value());
  EXPECT_FALSE(r.report.contains("first_failure_s"));
  for (const auto& e : r.expectations) EXPECT_FALSE(e.failed_at_s.has_value()) << e.name;
  for (const auto& e : r.report["expectations"]) EXPECT_FALSE(e.contains("failed_at_s"));
}

}  // namespace
}  // namespace handjog::scenario
