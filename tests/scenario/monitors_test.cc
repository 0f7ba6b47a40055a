// Monitors of src/scenario/monitors.cc that need a run to judge: tcp_speed_max over
// several sites, and (with angular_speed_max from monitors_safety.cc) the speed caps
// of the filter in the names another engineer's fuzz emits.

#include "scenario/monitors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/files.h"
#include "core/errors.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

using handjog::testing::kRoot;
constexpr double kRadToDeg = 180.0 / M_PI;

const ExpectationResult* Find(const ScenarioResult& r, const std::string& name) {
  for (const auto& e : r.expectations)
    if (e.name == name) return &e;
  return nullptr;
}

double Figure(const ExpectationResult& e, const std::string& name) {
  for (const auto& [k, v] : e.figures)
    if (k == name) return v;
  return NAN;
}

ScenarioResult RunQuiet(const ScenarioSpec& spec) {
  RunOptions o;
  o.render = false;
  o.write = false;
  return RunScenario(spec, o);
}

TEST(TcpSpeedMax, EverySiteIsCheckedAndThePeakNamesItsSite) {
  // tests/fixtures/speed_limits_tiny.yaml: the tool turns about the still TCP at
  // 0.1 rad/s (scenarios/linear_rotation.yaml checks that within 2 %), so tool0, 0.160 m
  // from it, is the fast one
  const ScenarioResult r = RunQuiet(LoadScenario(kRoot + "/tests/fixtures/speed_limits_tiny.yaml"));
  EXPECT_FALSE(r.passed);
  const ExpectationResult* v = Find(r, "tcp_speed_max");
  const ExpectationResult* w = Find(r, "angular_speed_max");
  ASSERT_NE(v, nullptr);
  ASSERT_NE(w, nullptr);
  EXPECT_FALSE(v->passed);
  EXPECT_EQ(v->limit, 5.0);
  EXPECT_EQ(v->detail.rfind("peak speed ", 0), 0u) << v->detail;
  EXPECT_NE(v->detail.find(" mm/s of tool0 at t = "), std::string::npos) << v->detail;
  ASSERT_EQ(v->labels.size(), 1u);
  EXPECT_EQ(v->labels[0], std::make_pair(std::string("peak_site"), std::string("tool0")));
  const double tcp = Figure(*v, "peak_tcp_mm_s"), tool0 = Figure(*v, "peak_tool0_mm_s");
  EXPECT_EQ(v->measured, tool0);
  EXPECT_LT(tcp, 2.0);
  // tool0 moves as the TCP plus the turn times the 0.160 m lever, no faster
  const double omega_rad_s = w->measured / kRadToDeg;
  EXPECT_GE(tool0, 0.98 * 0.1 * 160.0);
  EXPECT_LE(tool0, tcp + omega_rad_s * 160.0 + 1e-6);
  // the turn breaks the 5 deg/s cap: at least the commanded 5.73 deg/s less 2 %
  EXPECT_FALSE(w->passed);
  EXPECT_GE(w->measured, 0.98 * 0.1 * kRadToDeg);
  EXPECT_NE(w->detail.find("peak angular speed of tcp "), std::string::npos) << w->detail;
}

TEST(TcpSpeedMax, TheFuzzsSpeedCapsHoldOnAFullSpeedJog) {
  // exactly what the fuzz emits: the T1 cap 250 mm/s + 2 % on tcp and tool0, 1 rad/s
  // + 2 % (58.44 deg/s) on the tool; wall_stop jogs at full speed into the table guard
  ScenarioSpec spec = LoadScenario(kRoot + "/scenarios/wall_stop.yaml");
  spec.expect.push_back({"tcp_speed_max", 0, YAML::Load("{max_mm_s: 255, sites: [tcp, tool0]}")});
  spec.expect.push_back({"angular_speed_max", 0, YAML::Load("{max_deg_s: 58.44}")});
  const ScenarioResult r = RunQuiet(spec);
  EXPECT_TRUE(r.passed);
  const ExpectationResult* v = nullptr;
  for (const auto& e : r.expectations)
    if (e.name == "tcp_speed_max" && e.figures.size() == 3) v = &e;
  ASSERT_NE(v, nullptr);
  EXPECT_TRUE(v->passed) << v->detail;
  // a pure translation: the flange moves with the TCP
  EXPECT_NEAR(Figure(*v, "peak_tool0_mm_s"), Figure(*v, "peak_tcp_mm_s"), 1.0);
  EXPECT_GT(v->measured, 200.0);
  const ExpectationResult* w = Find(r, "angular_speed_max");
  ASSERT_NE(w, nullptr);
  EXPECT_TRUE(w->passed) << w->detail;
}

TEST(TcpSpeedMax, AnUnknownSiteIsBadInput) {
  ScenarioSpec spec = LoadScenario(kRoot + "/scenarios/wall_stop.yaml");
  spec.expect.push_back({"tcp_speed_max", 7, YAML::Load("{max_mm_s: 255, sites: [tcp, elbow]}")});
  try {
    (void)RunQuiet(spec);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), spec.file + ":7: the cell has no site 'elbow'");
  }
  spec.expect.back() = {"angular_speed_max", 8, YAML::Load("{max_deg_s: 58.44, site: wrist}")};
  try {
    (void)RunQuiet(spec);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), spec.file + ":8: the cell has no site 'wrist'");
  }
}

}  // namespace
}  // namespace handjog::scenario
