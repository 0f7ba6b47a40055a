// The fuzz campaign (src/scenario/fuzz.h): its generator (deterministic, start poses
// the safety layer accepts, every kind of hunt, traces that load), its threads
// (--jobs 2 reports exactly what --jobs 1 does) and its shrinking (a deliberately
// failing campaign's shrunk replays fail the same property and are smaller).

#include "scenario/fuzz.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "common/files.h"
#include "core/errors.h"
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

// every file of a folder's runs/, by name, with its text
std::map<std::string, std::string> RunFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir / "runs")) files[e.path().filename().string()] = ReadText(e.path());
  return files;
}

TEST(FuzzShards, ThreeShardsMergedAreTheWholeCampaign) {
  // zones off, so that there are failures, shrunk replays and their files to merge:
  // runs 3 and 11 of seed 5 (3 s each) cross the left wall, in shards 1 and 3 of 3
  const fs::path out = testing::TempDir("");
  FuzzOptions o;
  o.traces = 12;
  o.seed = 5;
  o.duration_s = 3.0;
  o.safety = kRoot + "/tests/fixtures/safety_zones_off.yaml";
  o.shrink_runs = 6;
  o.jobs = 2;
  o.out_dir = (out / "whole").string();
  const FuzzResult whole = RunFuzz(o);
  std::vector<std::string> dirs;
  std::set<int> failing_shards;
  o.shards = 3;
  for (int k : {2, 3, 1}) {  // in any order
    o.shard = k;
    o.jobs = 1;
    o.out_dir = (out / ("shard" + std::to_string(k))).string();
    const FuzzResult s = RunFuzz(o);
    EXPECT_EQ(s.runs, 4);
    EXPECT_EQ(s.json["shard"], (nlohmann::json{{"index", k}, {"count", 3}}));
    EXPECT_EQ(s.json["campaign"]["traces"], 12);
    EXPECT_EQ(s.json["campaign"]["seed"], 5);
    // a shard's runs are its slice: i mod 3 == k - 1
    for (const auto& f : s.json["failures"]) {
      EXPECT_EQ(f["run"].get<int>() % 3, k - 1);
      failing_shards.insert(k);
    }
    dirs.push_back(o.out_dir);
  }
  const FuzzResult merged = MergeFuzzShards(dirs, (out / "merged").string());

  ASSERT_FALSE(whole.ok());
  // failures from more than one shard, so that the merge orders them
  EXPECT_GT(failing_shards.size(), 1u);
  const nlohmann::json a = Deterministic(whole.json), b = Deterministic(merged.json);
  for (const auto& [key, value] : a.items()) EXPECT_EQ(value, b[key]) << key;
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.dump(2), b.dump(2));
  EXPECT_EQ(Deterministic(nlohmann::json::parse(ReadText(out / "whole" / "fuzz.json"))).dump(2),
            Deterministic(nlohmann::json::parse(ReadText(out / "merged" / "fuzz.json"))).dump(2));
  EXPECT_EQ(merged.json["jobs"], 3);  // the shards' threads
  EXPECT_EQ(merged.violations, whole.violations);
  EXPECT_EQ(merged.violation_steps, whole.violation_steps);
  EXPECT_EQ(merged.runs, 12);
  EXPECT_FALSE(merged.ok());
  // the failing runs and their shrunk replays, byte for byte
  const auto files = RunFiles(out / "whole");
  EXPECT_GT(files.size(), 2u);
  EXPECT_EQ(files, RunFiles(out / "merged"));
}

TEST(FuzzShards, TheFlagIsKOfN) {
  int k = 0, n = 0;
  EXPECT_EQ(ParseFuzzShard("2/8", &k, &n), "");
  EXPECT_EQ(k, 2);
  EXPECT_EQ(n, 8);
  EXPECT_EQ(ParseFuzzShard("1/1", &k, &n), "");
  EXPECT_EQ(ParseFuzzShard("0/3", &k, &n), "'0/3': K must be in 1..3");
  EXPECT_EQ(ParseFuzzShard("4/3", &k, &n), "'4/3': K must be in 1..3");
  EXPECT_EQ(ParseFuzzShard("1/0", &k, &n), "'1/0': N must be in 1..100000");
  EXPECT_EQ(ParseFuzzShard("1/100001", &k, &n), "'1/100001': N must be in 1..100000");
  for (const char* bad : {"2", "2/", "/3", "-1/3", "1/3/4", "a/b", " 1/3", "1.0/3", "1/3x", ""})
    EXPECT_EQ(ParseFuzzShard(bad, &k, &n), "'" + std::string(bad) + "' is not K/N (shard K of N, e.g. 2/8)");
  EXPECT_EQ(k, 1);  // unchanged by the refusals
  EXPECT_EQ(n, 1);
}

TEST(FuzzShards, RunFuzzRefusesAShardOutsideTheCampaign) {
  FuzzOptions o;
  o.traces = 2;
  o.out_dir = (testing::TempDir("") / "f").string();
  o.shard = 1;
  o.shards = 3;
  try {
    RunFuzz(o);
    ADD_FAILURE() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--shard 1/3: more shards than the campaign's 2 traces");
  }
  o.shard = 0;
  try {
    RunFuzz(o);
    ADD_FAILURE() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--shard 0/3: K must be in 1..N");
  }
  EXPECT_FALSE(fs::exists(o.out_dir));
}

// The message of MergeFuzzShards' refusal, or "" when it merged.
std::string MergeRefusal(const std::vector<std::string>& dirs, const fs::path& out) {
  try {
    MergeFuzzShards(dirs, out.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FuzzShards, MergeRefusesStrangersDuplicatesAndGaps) {
  // tiny campaigns: 3 traces of 1.5 s, no failures to shrink
  const fs::path out = testing::TempDir("");
  FuzzOptions o;
  o.traces = 3;
  o.duration_s = 1.5;
  o.shrink_runs = 0;
  auto run = [&](const std::string& name, std::uint64_t seed, int k, int n) {
    o.seed = seed;
    o.shard = k;
    o.shards = n;
    o.out_dir = (out / name).string();
    RunFuzz(o);
    return o.out_dir;
  };
  const std::string a1 = run("a1", 5, 1, 2), a2 = run("a2", 5, 2, 2);
  const std::string b2 = run("b2", 6, 2, 2), c3 = run("c3", 5, 3, 3);
  const std::string whole = run("whole", 5, 0, 0);
  const fs::path m = out / "m";
  auto file = [](const std::string& dir) { return (fs::path(dir) / "fuzz.json").string(); };

  EXPECT_EQ(MergeRefusal({a1, b2}, m),
            file(b2) + ": a shard of another campaign than " + file(a1) + " (seed 6 vs 5)");
  EXPECT_EQ(MergeRefusal({a1, c3}, m),
            file(c3) + ": a shard of another campaign than " + file(a1) + " (shard count 3 vs 2)");
  EXPECT_EQ(MergeRefusal({a1, a2, a1}, m), file(a1) + ": shard 1/2 again (also " + file(a1) + ")");
  EXPECT_EQ(MergeRefusal({a2}, m), "fuzz merge: shards missing: 1/2 (1 of 2 given)");
  EXPECT_EQ(MergeRefusal({a1, whole}, m),
            file(whole) + ": not a shard's fuzz.json (no shard: run fuzz with --shard K/N)");
  EXPECT_EQ(MergeRefusal({a1, (out / "nowhere").string()}, m),
            (out / "nowhere" / "fuzz.json").string() + ": no such file (not a fuzz output folder)");
  EXPECT_EQ(MergeRefusal({a1, a2}, a2), "fuzz merge: --out " + a2 + " is one of the shard folders");
  // a shard whose run count is not its slice's (cut short, or edited)
  nlohmann::json cut = nlohmann::json::parse(ReadText(file(a2)));
  cut["runs"] = 2;
  std::ofstream(file(a2)) << cut.dump(2);
  EXPECT_EQ(MergeRefusal({a1, a2}, m),
            file(a2) + ": shard 2/2 holds 2 runs, its slice of 3 traces has 1");
  // a count that is not a number
  cut["runs"] = 1;
  cut["violations"]["nan"] = "many";
  std::ofstream(file(a2)) << cut.dump(2);
  const std::string wrong = MergeRefusal({a1, a2}, m);
  EXPECT_EQ(wrong.rfind(file(a2) + ": a field of the wrong type (", 0), 0u) << wrong;
  EXPECT_FALSE(fs::exists(m));  // nothing written by a refusal
  cut["violations"]["nan"] = 0;
  std::ofstream(file(a2)) << cut.dump(2);
  EXPECT_EQ(MergeRefusal({a1, a2}, m), "");
  EXPECT_EQ(Deterministic(nlohmann::json::parse(ReadText(m / "fuzz.json"))).dump(2),
            Deterministic(nlohmann::json::parse(ReadText(fs::path(whole) / "fuzz.json"))).dump(2));
}

}  // namespace
}  // namespace handjog::scenario
