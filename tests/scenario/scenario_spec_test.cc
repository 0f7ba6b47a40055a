// Scenario files: what they hold once loaded, and the exact one-line message each
// kind of mistake gives (file:line: what).

#include "scenario/scenario_spec.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/files.h"
#include "core/errors.h"

namespace handjog::scenario {
namespace {

namespace fs = std::filesystem;

std::string Write(const std::string& name, const std::string& text) {
  // a folder per file and test: writing the same name again in a test replaces it
  return ::handjog::testing::WriteText(::handjog::testing::TempDir(name) / name, text);
}

std::string ErrorOf(const std::string& file) {
  try {
    LoadScenario(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kHead = "version: 1\ntrace: traces/wall_stop.yaml\n";

TEST(ScenarioSpec, LoadsWallStop) {
  const ScenarioSpec s = LoadScenario(handjog::testing::kRoot + "/scenarios/wall_stop.yaml");
  EXPECT_EQ(s.name, "wall_stop");
  EXPECT_EQ(s.mode, "linear");
  EXPECT_EQ(s.speed, "fast");
  EXPECT_DOUBLE_EQ(s.start_q[4], M_PI / 2);
  EXPECT_EQ(s.control_period_s, 0.004);
  ASSERT_EQ(s.expect.size(), 5u);
  EXPECT_EQ(s.expect[0].kind, "wall_stop");
  EXPECT_EQ(s.render.times_s.size(), 4u);
  EXPECT_TRUE(fs::exists(s.trace));
  EXPECT_TRUE(fs::exists(s.cell));
}

TEST(ScenarioSpec, DefaultsNameToTheFileStemAndFindsFilesInTheSourceTree) {
  const std::string f = Write("named_by_stem.yaml", kHead + "expect:\n  - joint_range: {}\n");
  const ScenarioSpec s = LoadScenario(f);
  EXPECT_EQ(s.name, "named_by_stem");
  EXPECT_EQ(fs::path(s.trace).filename(), "wall_stop.yaml");
  EXPECT_TRUE(fs::exists(s.trace));
}

TEST(ScenarioSpec, Errors) {
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {"trace: traces/wall_stop.yaml\nexpect:\n  - joint_range: {}\n",
       ":1: the scenario needs 'version'"},
      {kHead + "modus: linear\nexpect:\n  - joint_range: {}\n",
       ":3: unknown key 'modus' in the scenario (expected one of: version, name, description, "},
      {kHead + "mode: circular\nexpect:\n  - joint_range: {}\n",
       ":3: unknown mode 'circular' (expected one of: linear, joint"},
      {kHead + "joint: 7\nexpect:\n  - joint_range: {}\n", ":3: joint 7.0 is outside [1, 6]"},
      {kHead + "expect: []\n", ":3: expect must be a non-empty list of expectations"},
      {kHead + "expect:\n  - wall_stop: {point: tcp}\n", ":4: wall_stop needs 'wall'"},
      {kHead + "expect:\n  - wall_stop: {wall: front, speed: 3}\n",
       ":4: unknown key 'speed' in wall_stop (expected one of: wall, point, max_penetration_mm, "
       "rest_within_mm)"},
      {kHead + "expect:\n  - joint_limit_stop: {joint: 2, side: middle}\n",
       ":4: unknown side 'middle' (expected one of: lower, upper)"},
      {kHead + "expect:\n  - tcp_speed_max: {max_mm_s: fast}\n",
       ":4: max_mm_s must be a number, not 'fast'"},
      {kHead + "expect:\n  - joint_range: {}\nrender: {width: 8}\n", ":5: width 8.0 is outside [16, 4096]"},
      {kHead + "expect:\n  - joint_range: {}\n  - joint_range: {}\n  - {a: 1, b: 2}\n",
       ":6: an expectation is a mapping with one key, its kind"},
      {kHead + "expect:\n  - no_contact: {allow: pad_left}\n",
       ":4: no_contact 'allow' must be a list of [robot geom, geom] pairs"},
      {kHead + "expect:\n  - no_contact: {allow: [[pad_left, box, table]]}\n",
       ":4: no_contact 'allow' entries are [robot geom, geom] pairs, not a list"},
      {kHead + "expect:\n  - tcp_speed_max: {max_mm_s: 255, sites: tcp}\n",
       ":4: tcp_speed_max 'sites' must be a non-empty list of site names, not 'tcp'"},
      {kHead + "expect:\n  - tcp_speed_max: {max_mm_s: 255, sites: []}\n",
       ":4: tcp_speed_max 'sites' must be a non-empty list of site names, not a list"},
      {kHead + "expect:\n  - tcp_speed_max: {max_mm_s: 255, site: tcp}\n",
       ":4: unknown key 'site' in tcp_speed_max (expected one of: max_mm_s, sites)"},
      {kHead + "expect:\n  - angular_speed_max: {site: tcp}\n", ":4: angular_speed_max needs 'max_deg_s'"},
      {kHead + "expect:\n  - angular_speed_max: {max_deg_s: -1}\n",
       ":4: max_deg_s must be >= 0, not -1.0"},
      {kHead + "expect:\n  - angular_speed_max: {max_deg_s: 58.44, sites: [tcp]}\n",
       ":4: unknown key 'sites' in angular_speed_max (expected one of: max_deg_s, site)"},
      {kHead + "expect:\n  - zone_clearance: {allow: [[pad_left]]}\n",
       ":4: zone_clearance 'allow' entries are [robot geom, geom] pairs, not a list"},
      {kHead + "expect:\n  - zone_clearance: {allow: pad_left}\n",
       ":4: zone_clearance 'allow' must be a list of [robot geom, geom] pairs"},
      {"version: 1\ntrace: nowhere.yaml\nexpect:\n  - joint_range: {}\n",
       ":2: file 'nowhere.yaml' not found"},
      {"version: 1\ntrace: [a\n", ":3: YAML syntax error: "},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string f = Write("case" + std::to_string(i++) + ".yaml", c.text);
    const std::string e = ErrorOf(f);
    EXPECT_EQ(e.rfind(f + c.message, 0), 0u) << "got: " << e << "\nwanted: " << f << c.message;
  }
}

TEST(ScenarioSpec, TheFuzzsSpeedExpectationsParse) {
  // binding: the fuzz emits exactly these lines
  const std::string f = Write("fuzz_speeds.yaml",
                              kHead + "expect:\n"
                                      "  - tcp_speed_max: {max_mm_s: 255, sites: [tcp, tool0]}\n"
                                      "  - angular_speed_max: {max_deg_s: 58.44}\n"
                                      "  - zone_clearance: {max_penetration_mm: 1, allow: [[pad_left, box], [pad_right, box]]}\n");
  EXPECT_EQ(ErrorOf(f), "(no error)");
  const ScenarioSpec s = LoadScenario(f);
  ASSERT_EQ(s.expect.size(), 3u);
  EXPECT_EQ(s.expect[1].kind, "angular_speed_max");
  EXPECT_EQ(s.expect[1].line, 5);
}

TEST(ScenarioSpec, UnreadableFile) {
  EXPECT_EQ(ErrorOf("/nonexistent/s.yaml"), "/nonexistent/s.yaml: cannot read the scenario file");
}

}  // namespace
}  // namespace handjog::scenario
