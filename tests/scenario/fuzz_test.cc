// The fuzz campaign (src/scenario/fuzz.h): its generator (deterministic, start poses
// the safety layer accepts, every kind of hunt, traces that load), its threads
// (--jobs 2 reports exactly what --jobs 1 does) and its shrinking (a deliberately
// failing campaign's shrunk replays fail the same property and are smaller).

#include "scenario/fuzz.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "common/files.h"
#include "hand/trace.h"
#include "safety/safety_config_yaml.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

namespace fs = std::filesystem;
using handjog::testing::kRoot;
constexpr double kDeg = M_PI / 180.0;

struct CellFiles {
  kinematics::RobotModel robot = kinematics::RobotModel::FromUrdfFile(kRoot + "/models/irb140.urdf");
  safety::SafetyConfig safety = safety::LoadSafetyConfig(kRoot + "/models/cell_safety.yaml");
};
const CellFiles& Files() {
  static const CellFiles files;
  return files;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FuzzProperties, ExpectationLinesAreFilledFromTheCampaignsFiles) {
  const safety::SafetyConfig& cell = Files().safety;
  std::vector<std::string> kinds(kFuzzViolationKinds.begin(), kFuzzViolationKinds.end());
  EXPECT_EQ(kinds, (std::vector<std::string>{"zone_penetration", "joint_range", "joint_speed",
                                             "obstacle_contact", "self_contact", "nan",
                                             "cartesian_speed", "angular_speed"}));
  // the pads may touch and press into the graspable cube: a grasp
  EXPECT_EQ(FuzzExpectation(kFuzzProperties[0], "/r.urdf", cell),
            "zone_clearance: {max_penetration_mm: 1, allow: [[pad_left, box], [pad_right, box]]}");
  EXPECT_EQ(FuzzExpectation(kFuzzProperties[2], "/r.urdf", cell),
            "joint_speed_max: {factor: 1.01, urdf: /r.urdf}");
  EXPECT_EQ(FuzzExpectation(kFuzzProperties[3], "/r.urdf", cell),
            "no_contact: {allow: [[pad_left, box], [pad_right, box]]}");
  EXPECT_EQ(FuzzExpectation(kFuzzProperties[5], "/r.urdf", cell), "");
  // the speed caps: 0.25 m/s and 1 rad/s x 1.02
  EXPECT_EQ(FuzzExpectation(kFuzzProperties[6], "/r.urdf", cell),
            "tcp_speed_max: {max_mm_s: 255.000, sites: [tcp, tool0]}");
  EXPECT_EQ(FuzzExpectation(kFuzzProperties[7], "/r.urdf", cell),
            "angular_speed_max: {max_deg_s: 58.442}");
}

TEST(FuzzGenerator, CasesAreDeterministic) {
  FuzzCell one(Files().robot, Files().safety), other(Files().robot, Files().safety);
  const FuzzCase a = GenerateFuzzCase(9, 4, 4.0, one);
  const FuzzCase b = GenerateFuzzCase(9, 4, 4.0, other);
  EXPECT_EQ(FuzzTraceYaml(a), FuzzTraceYaml(b));
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.start_deg, b.start_deg);
  EXPECT_NE(FuzzTraceYaml(a), FuzzTraceYaml(GenerateFuzzCase(9, 5, 4.0, one)));
}

TEST(FuzzGenerator, TheCellsZonesAreEveryWallAndBox) {
  const FuzzCell cell(Files().robot, Files().safety);
  std::vector<std::string> names;
  for (const FuzzZone& z : cell.zones()) names.push_back(z.name);
  EXPECT_EQ(names, (std::vector<std::string>{"wall:front", "wall:back", "wall:left", "wall:right",
                                             "wall:ceiling", "wall:table", "box:table",
                                             "box:cabinet", "box:box", "box:back_wall"}));
  // the URDF's ranges less 0.12 rad: joint 3 runs -230..50 deg
  EXPECT_DOUBLE_EQ(cell.range_deg()[2][0], (-4.014257279586958 + 0.12) / kDeg);
  EXPECT_DOUBLE_EQ(cell.range_deg()[2][1], (0.8726646259971648 - 0.12) / kDeg);
}

// 400 cases: each loads, starts where the safety layer allows, and the hunts are
// what they say they are
TEST(FuzzGenerator, EveryCaseLoadsStartsClearAndHunts) {
  FuzzCell cell(Files().robot, Files().safety);
  std::map<std::string, int> starts, motions, modes, targets;
  Vector6d lo = Vector6d::Constant(1e9), hi = Vector6d::Constant(-1e9);
  for (int i = 0; i < 400; ++i) {
    const FuzzCase c = GenerateFuzzCase(4, i, 4.0, cell);
    SCOPED_TRACE("case " + std::to_string(i));
    ++starts[c.start];
    ++motions[c.motion];
    ++modes[c.mode];
    if (!c.target.empty()) ++targets[c.target];
    ASSERT_TRUE(cell.StartOk(c.start_deg));
    if (c.start == "uniform") {
      for (int j = 0; j < kNumJoints; ++j) {
        lo[j] = std::min(lo[j], c.start_deg[j]);
        hi[j] = std::max(hi[j], c.start_deg[j]);
      }
    } else {
      EXPECT_LT(cell.ZoneClearance(c.start_deg), 0.12) << c.start;
    }
    // a valid trace: keyframes strictly increasing in (0, duration]
    EXPECT_NO_THROW(hand::LoadTraceString(FuzzTraceYaml(c), "case"));
    double last = 0.0;
    for (const FuzzKey& k : c.keys) {
      EXPECT_GT(k.t, last);
      EXPECT_LE(k.t, c.duration_s);
      last = k.t;
    }
    if (c.motion == "punch") {
      EXPECT_EQ(c.mode, "imitation");
      // the first move of the hands goes into the zone (sensor x y z = robot y z x)
      const FuzzZone* z = nullptr;
      for (const FuzzZone& zone : cell.zones())
        if (zone.name == c.target) z = &zone;
      ASSERT_NE(z, nullptr) << c.target;
      const auto moved = std::find_if(c.keys.begin(), c.keys.end(), [](const FuzzKey& k) {
        return k.offset_mm != std::array<double, 3>{};
      });
      ASSERT_NE(moved, c.keys.end());
      const Vector3d d(moved->offset_mm[2], moved->offset_mm[0], moved->offset_mm[1]);
      const Vector3d tcp = cell.Tcp(c.start_deg);
      const Vector3d into = z->box ? Vector3d(tcp.cwiseMax(z->a).cwiseMin(z->b) - tcp) : Vector3d(-z->b);
      EXPECT_GT(d.normalized().dot(into.normalized()), 0.5) << c.target;
    }
    if (c.motion == "furniture_jog") {
      EXPECT_EQ(c.mode, "joint");
      EXPECT_TRUE(c.joint == 2 || c.joint == 3) << c.joint;
      // the hands tilt past the 28.6 deg threshold, toward the target's sign
      const double sign = c.target.back() == '+' ? 1.0 : -1.0;
      EXPECT_EQ(c.target.substr(0, 7), "joint_" + std::to_string(c.joint));
      ASSERT_GE(c.keys.size(), 2u);
      EXPECT_GT(sign * c.keys[1].rpy_deg[0], 35.0 - 1e-9);
    }
  }
  for (const char* s : kFuzzStarts) EXPECT_GT(starts[s], 20) << s;
  for (const char* m : kFuzzMotions) EXPECT_GT(motions[m], 40) << m;
  for (const char* m : {"linear", "joint", "imitation", "menu"}) EXPECT_GT(modes[m], 40) << m;
  for (const FuzzZone& z : cell.zones()) EXPECT_GT(targets[z.name], 0) << z.name;
  // uniform starts cover the whole joint space, past the old reduced box
  // (joint 1 +-150, joint 2 -60..90, joint 3 -200..40 deg)
  EXPECT_GT(std::max(-lo[0], hi[0]), 150.0);
  EXPECT_GT(hi[1], 90.0);
  EXPECT_LT(lo[2], -200.0);
}

// the numbers of a fuzz.json that must not depend on the threads: all but the two
// fields that say how it ran
nlohmann::json Deterministic(nlohmann::json j) {
  j.erase("wall_time_s");
  j.erase("jobs");
  return j;
}

TEST(FuzzCampaign, TwoThreadsReportExactlyWhatOneDoes) {
  // the zones-off fixture, so that there are failures and shrunk replays to compare
  const fs::path out = testing::TempDir("");
  FuzzOptions o;
  o.traces = 24;
  o.seed = 3;
  o.safety = kRoot + "/tests/fixtures/safety_zones_off.yaml";
  o.shrink_runs = 12;
  o.jobs = 1;
  o.out_dir = (out / "one").string();
  const FuzzResult one = RunFuzz(o);
  o.jobs = 2;
  o.out_dir = (out / "two").string();
  const FuzzResult two = RunFuzz(o);

  EXPECT_EQ(one.errors, 0);
  EXPECT_EQ(one.json["jobs"], 1);
  EXPECT_EQ(two.json["jobs"], 2);
  const nlohmann::json a = Deterministic(one.json), b = Deterministic(two.json);
  for (const auto& [key, value] : a.items()) EXPECT_EQ(value, b[key]) << key;
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.dump(2), b.dump(2));
  // and what the two wrote: fuzz.json and every failing run and its shrunk replay
  EXPECT_EQ(Deterministic(nlohmann::json::parse(ReadText(out / "one" / "fuzz.json"))).dump(2),
            Deterministic(nlohmann::json::parse(ReadText(out / "two" / "fuzz.json"))).dump(2));
  ASSERT_GT(a["failures"].size(), 0u);
  int shrunk = 0;
  for (const auto& f : a["failures"]) {
    for (const char* key : {"scenario", "min_scenario"}) {
      if (!f.contains(key)) continue;
      const std::string s = f[key].get<std::string>();
      const std::string trace = s.substr(0, s.size() - 5) + "_trace.yaml";
      EXPECT_EQ(ReadText(out / "one" / s), ReadText(out / "two" / s)) << s;
      EXPECT_EQ(ReadText(out / "one" / trace), ReadText(out / "two" / trace)) << trace;
      EXPECT_FALSE(ReadText(out / "one" / trace).empty()) << trace;
    }
    shrunk += f.contains("min_scenario");
  }
  EXPECT_GT(shrunk, 0);
  EXPECT_EQ(one.violations, two.violations);
  EXPECT_EQ(one.violation_steps, two.violation_steps);
}

int CountOf(const YAML::Node& n) { return n && n.IsSequence() ? static_cast<int>(n.size()) : 0; }

TEST(FuzzCampaign, ShrunkReplaysFailTheSamePropertyAndAreSmaller) {
  // zones off: the arm crosses walls and enters boxes (run 12 of seed 3 does)
  const fs::path out = testing::TempDir("");
  // an earlier campaign's run does not stay among this one's
  fs::create_directories(out / "runs");
  std::ofstream(out / "runs" / "run_00099_min.yaml") << "version: 1\n";
  FuzzOptions o;
  o.traces = 13;
  o.seed = 3;
  o.jobs = 2;
  o.safety = kRoot + "/tests/fixtures/safety_zones_off.yaml";
  o.out_dir = out.string();
  const FuzzResult r = RunFuzz(o);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(fs::exists(out / "runs" / "run_00099_min.yaml"));
  EXPECT_EQ(r.json["shrink_runs_max"], 200);
  int shrunk = 0;
  for (const auto& f : r.json["failures"]) {
    if (!f.contains("min_scenario")) continue;
    ++shrunk;
    const std::string kind = f["kind"].get<std::string>();
    SCOPED_TRACE("run " + std::to_string(f["run"].get<int>()) + " " + kind);
    std::size_t k = 0;
    while (k < kNumFuzzKinds && kind != kFuzzProperties[k].kind) ++k;
    ASSERT_LT(k, kNumFuzzKinds);
    EXPECT_LE(f["shrink_runs"].get<int>(), 200);

    // (a) the shrunk replay, run the ordinary way, fails the same property
    const fs::path min_file = out / f["min_scenario"].get<std::string>();
    const ScenarioSpec spec = LoadScenario(min_file.string());
    RunOptions ro;
    ro.render = false;
    ro.write = false;
    const ScenarioResult replay = RunScenario(spec, ro);
    const auto e = std::find_if(replay.expectations.begin(), replay.expectations.end(),
                                [&](const ExpectationResult& x) { return x.name == kFuzzProperties[k].expectation; });
    ASSERT_NE(e, replay.expectations.end());
    EXPECT_FALSE(e->passed) << e->detail;

    // what the files hold is what fuzz.json says
    const YAML::Node trace = YAML::LoadFile(spec.trace);
    const int keys = CountOf(trace["hands"]["left"]["keyframes"]);
    const int events = CountOf(trace["events"]);
    EXPECT_EQ(keys, f["min_keyframes"].get<int>());
    EXPECT_EQ(CountOf(trace["hands"]["right"]["keyframes"]), keys);
    EXPECT_EQ(events, f["min_events"].get<int>());
    EXPECT_DOUBLE_EQ(spec.duration_s, f["min_duration_s"].get<double>());

    // (b) no longer and no more keyframes or events than the run, (c) less of one
    const double duration = f["duration_s"].get<double>();
    const int keys0 = f["keyframes"].get<int>(), events0 = f["events"].get<int>();
    EXPECT_LE(spec.duration_s, duration);
    EXPECT_LE(keys, keys0);
    EXPECT_LE(events, events0);
    EXPECT_TRUE(spec.duration_s < duration || keys < keys0 || events < events0);
  }
  EXPECT_GT(shrunk, 0) << r.json.dump(2);
}

}  // namespace
}  // namespace handjog::scenario
