// A scenario's MCAP log read back with the project's reader (log/mcap_reader.h):
// every channel has its schema, the per-cycle channels have one message per control
// cycle, /tf places the frames where the twin's ground truth had them, and
// /expectations carries the failure of the failing fixture at the instant the report
// gives.

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "common/files.h"
#include "core/errors.h"
#include "backend/sim/sim_backend.h"
#include "kinematics/kinematics.h"
#include "log/mcap_reader.h"
#include "safety/safety_config_yaml.h"
#include "scenario/fuzz.h"
#include "scenario/mcap_observer.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"
#include "stack/control_stack.h"

namespace handjog::scenario {
namespace {

namespace fs = std::filesystem;
using handjog::testing::kRoot;

struct Logged {
  ScenarioResult result;
  fs::path dir;
};

// The fixture that fails (the TCP goes 9 mm into the table), written with its log.
const Logged& FailingRun() {
  static const Logged run = [] {
    Logged l;
    l.dir = handjog::testing::TempDir("mcap_failing");
    RunOptions o;
    o.out_dir = l.dir.string();
    o.render = false;
    o.mcap = true;
    l.result = RunScenario(LoadScenario(kRoot + "/tests/fixtures/wall_stop_unguarded.yaml"), o);
    return l;
  }();
  return run;
}

std::string LogPath() {
  const Logged& l = FailingRun();
  return (l.dir / l.result.name / "run.mcap").string();
}

nlohmann::json Json(const log::McapMessage& m) { return nlohmann::json::parse(m.data); }

Isometry3d Pose(const nlohmann::json& t) {
  const auto& p = t.at("translation");
  const auto& q = t.at("rotation");
  Isometry3d x = Isometry3d::Identity();
  x.linear() = Eigen::Quaterniond(q.at("w").get<double>(), q.at("x").get<double>(),
                                  q.at("y").get<double>(), q.at("z").get<double>())
                   .toRotationMatrix();
  x.translation() = Vector3d(p.at("x").get<double>(), p.at("y").get<double>(), p.at("z").get<double>());
  return x;
}

// The world pose of `frame` from one /tf message, composed up its parents.
Isometry3d WorldPose(const nlohmann::json& tf, const std::string& frame) {
  std::map<std::string, std::pair<std::string, Isometry3d>> parent;
  for (const auto& t : tf.at("transforms"))
    parent[t.at("child_frame_id").get<std::string>()] = {t.at("parent_frame_id").get<std::string>(),
                                                         Pose(t)};
  Isometry3d x = Isometry3d::Identity();
  std::string f = frame;
  for (int depth = 0; f != "world"; ++depth) {
    EXPECT_LT(depth, 20) << "a cycle in /tf";
    const auto it = parent.find(f);
    if (it == parent.end()) {
      ADD_FAILURE() << "frame " << f << " has no parent in /tf";
      return x;
    }
    x = it->second.second * x;
    f = it->second.first;
  }
  return x;
}

TEST(McapObserver, EveryChannelHasItsJsonSchema) {
  const log::McapReader r(LogPath());
  const std::map<std::string, std::string> expected = {
      {"/robot_description", "std_msgs/String"}, {"/joint_states", "handjog.JointState"},
      {"/tf", "foxglove.FrameTransforms"},       {"/scene", "foxglove.SceneUpdate"},
      {"/hands", "handjog.Hands"},               {"/hands/markers", "foxglove.SceneUpdate"},
      {"/gestures", "handjog.Gestures"},         {"/menu", "handjog.Menu"},
      {"/mode", "handjog.Mode"},                 {"/command", "handjog.Command"},
      {"/safety", "handjog.Safety"},             {"/expectations", "handjog.Expectation"}};
  EXPECT_EQ(r.channels().size(), expected.size());
  for (const auto& [topic, schema] : expected) {
    const log::McapChannelInfo* c = r.FindChannel(topic);
    ASSERT_NE(c, nullptr) << topic;
    EXPECT_EQ(c->message_encoding, "json") << topic;
    const log::McapSchemaInfo* s = r.FindSchema(c->schema_id);
    ASSERT_NE(s, nullptr) << topic;
    EXPECT_EQ(s->name, schema) << topic;
    EXPECT_EQ(s->encoding, "jsonschema") << topic;
    // the schema text is JSON naming itself, and every message of the topic is JSON
    // with the schema's top-level fields only
    const nlohmann::json text = nlohmann::json::parse(s->data);
    EXPECT_EQ(text.at("title"), schema) << topic;
    EXPECT_GE(c->message_count, 1u) << topic;
    for (const log::McapMessage& m : r.ReadTopic(topic)) {
      const nlohmann::json j = Json(m);
      for (const auto& [key, value] : j.items())
        ASSERT_TRUE(text.at("properties").contains(key)) << topic << " field " << key;
    }
  }
}

TEST(McapObserver, PerCycleChannelsHaveOneMessagePerControlCycle) {
  const Logged& l = FailingRun();
  const log::McapReader r(LogPath());
  const long cycles = l.result.report.at("control_cycles").get<long>();
  // 250 Hz over the run, both ends included
  const double duration = l.result.report.at("sim_time_s").get<double>();
  EXPECT_EQ(cycles, std::lround(duration / 0.004) + 1);
  for (const char* topic : {"/joint_states", "/tf", "/hands", "/command", "/safety"})
    EXPECT_EQ(r.FindChannel(topic)->message_count, static_cast<std::uint64_t>(cycles)) << topic;
  EXPECT_EQ(r.FindChannel("/robot_description")->message_count, 1u);
  // /scene at t = 0 and every 50 ms (20 Hz) of the cycles' clock
  const auto scene = r.ReadTopic("/scene");
  const TimeNs last = SecondsToNs(0.004 * static_cast<double>(cycles - 1));
  EXPECT_EQ(static_cast<long>(scene.size()), last / 50'000'000 + 1);
  // the hands' markers with the scene
  const auto markers = r.ReadTopic("/hands/markers");
  ASSERT_EQ(markers.size(), scene.size());
  for (std::size_t k = 0; k < scene.size(); ++k) EXPECT_EQ(markers[k].log_time_ns, scene[k].log_time_ns);
  // the messages carry the simulated clock: the cycles' instants, in order
  const auto joints = r.ReadTopic("/joint_states");
  ASSERT_EQ(static_cast<long>(joints.size()), cycles);
  for (long k = 0; k < cycles; ++k) {
    ASSERT_EQ(joints[k].log_time_ns, static_cast<std::uint64_t>(k) * 4'000'000u) << k;
    ASSERT_EQ(joints[k].publish_time_ns, joints[k].log_time_ns);
  }
  const nlohmann::json j = Json(joints[10]);
  EXPECT_EQ(j.at("name").size(), 7u);
  EXPECT_EQ(j.at("name")[0], "joint_1");
  EXPECT_EQ(j.at("name")[6], "finger_left");
  EXPECT_EQ(j.at("position").size(), 7u);
  EXPECT_EQ(j.at("effort").size(), 7u);
  // the joints are the twin's: the recorder's sample of the same cycle
  const CycleSample& s = l.result.recording.samples[10];
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(j.at("position")[i].get<double>(), s.q[i], 1e-8) << i;
}

TEST(McapObserver, RobotDescriptionIsTheUrdfOnce) {
  const log::McapReader r(LogPath());
  const auto m = r.ReadTopic("/robot_description");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].log_time_ns, 0u);
  EXPECT_EQ(Json(m[0]).at("data").get<std::string>(),
            handjog::testing::ReadText(kRoot + "/models/irb140.urdf"));
}

TEST(McapObserver, TfPlacesTheTcpWhereTheTwinHadIt) {
  const Logged& l = FailingRun();
  const log::McapReader r(LogPath());
  const auto tf = r.ReadTopic("/tf");
  ASSERT_EQ(tf.size(), l.result.recording.samples.size());
  for (std::size_t k = 0; k < tf.size(); k += 97) {
    const nlohmann::json j = Json(tf[k]);
    EXPECT_EQ(j.at("transforms").size(), 12u);
    const Vector3d tcp = WorldPose(j, "tcp").translation();
    EXPECT_LT((tcp - l.result.recording.samples[k].tcp).norm(), 1e-7) << "cycle " << k;
  }
  // and at the first failure, where report.json says
  const nlohmann::json& rep = l.result.report;
  ASSERT_TRUE(rep.contains("tcp_at_failure_m"));
  const double at = rep.at("tcp_at_failure_cycle_s").get<double>();
  EXPECT_LE(at, rep.at("first_failure_s").get<double>());
  EXPECT_GT(at, rep.at("first_failure_s").get<double>() - 0.004);
  const auto m = r.LatestAtOrBefore("/tf", static_cast<std::uint64_t>(
                                               SecondsToNs(rep.at("first_failure_s").get<double>())));
  ASSERT_TRUE(m.has_value());
  const Vector3d tcp = WorldPose(Json(*m), "tcp").translation();
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(tcp[i], rep.at("tcp_at_failure_m")[i].get<double>(), 1e-7) << i;
  // 9 mm into the table: below the table guard z = 0.22
  EXPECT_LT(tcp.z(), 0.22);
}

TEST(McapObserver, ExpectationsCarryTheFailureAtItsInstant) {
  const Logged& l = FailingRun();
  const log::McapReader r(LogPath());
  const auto msgs = r.ReadTopic("/expectations");
  const ExpectationResult* wall = nullptr;
  for (const ExpectationResult& e : l.result.expectations)
    if (e.name == "wall_stop(table)") wall = &e;
  ASSERT_NE(wall, nullptr);
  ASSERT_TRUE(wall->failed_at_s.has_value());
  const double failed_at = l.result.report.at("expectations")[0].at("failed_at_s").get<double>();
  EXPECT_EQ(failed_at, *wall->failed_at_s);
  // as it happened: the first failing message of wall_stop, at the failure instant
  bool seen = false, final_seen = false;
  int initial = 0;
  for (const log::McapMessage& m : msgs) {
    const nlohmann::json j = Json(m);
    if (m.log_time_ns == 0 && !j.at("final").get<bool>()) ++initial;
    if (j.at("final").get<bool>()) {
      EXPECT_EQ(m.log_time_ns, static_cast<std::uint64_t>(SecondsToNs(l.result.report.at("sim_time_s").get<double>())));
      if (j.at("name") == "wall_stop(table)") {
        final_seen = true;
        EXPECT_FALSE(j.at("passed").get<bool>());
        EXPECT_NEAR(j.at("first_failure_s").get<double>(), failed_at, 1e-9);
      }
      continue;
    }
    if (seen || j.at("name") != "wall_stop" || !j.at("failing").get<bool>()) continue;
    seen = true;
    EXPECT_NEAR(j.at("first_failure_s").get<double>(), failed_at, 1e-9);
    EXPECT_EQ(m.log_time_ns, static_cast<std::uint64_t>(SecondsToNs(failed_at)));
  }
  EXPECT_TRUE(seen) << "no failing wall_stop message before the end";
  EXPECT_TRUE(final_seen);
  // every monitor said its verdict at t = 0 (two expectations and physics_ok)
  EXPECT_EQ(initial, 3);
  // one final verdict per expectation
  int finals = 0;
  for (const log::McapMessage& m : msgs) finals += Json(m).at("final").get<bool>() ? 1 : 0;
  EXPECT_EQ(finals, static_cast<int>(l.result.expectations.size()));
}

TEST(McapObserver, SceneTintsTheWallsAndSafetyGivesTheirClearances) {
  const Logged& l = FailingRun();
  const log::McapReader r(LogPath());
  const auto scene = r.ReadTopic("/scene");
  ASSERT_FALSE(scene.empty());
  const nlohmann::json first = Json(scene.front());
  std::map<std::string, nlohmann::json> entities;
  for (const auto& e : first.at("entities")) entities[e.at("id").get<std::string>()] = e;
  for (const char* id : {"table", "cabinet", "box", "back_wall", "vwall_table", "vwall_front"})
    ASSERT_TRUE(entities.count(id)) << id;
  EXPECT_FALSE(entities.count("floor"));
  // the walls translucent, the furniture opaque
  EXPECT_LT(entities["vwall_front"].at("cubes")[0].at("color").at("a").get<double>(), 0.5);
  EXPECT_EQ(entities["table"].at("cubes")[0].at("color").at("a").get<double>(), 1.0);
  // the table is 0.5 x 0.8 x 0.2 m at (0.65, 0, 0.1)
  const auto& table = entities["table"].at("cubes")[0];
  EXPECT_NEAR(table.at("size").at("x").get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(table.at("size").at("y").get<double>(), 0.8, 1e-9);
  EXPECT_NEAR(table.at("pose").at("position").at("x").get<double>(), 0.65, 1e-9);
  // /safety's ground-truth clearance of the table wall matches the recorder's
  const auto safety = r.ReadTopic("/safety");
  ASSERT_EQ(safety.size(), l.result.recording.samples.size());
  int table_wall = -1;
  for (std::size_t w = 0; w < l.result.recording.walls.size(); ++w)
    if (l.result.recording.walls[w] == "table") table_wall = static_cast<int>(w);
  ASSERT_GE(table_wall, 0);
  double least = 1e9;
  for (std::size_t k = 0; k < safety.size(); ++k) {
    const nlohmann::json j = Json(safety[k]);
    const double d = j.at("walls").at("table").get<double>();
    ASSERT_NEAR(d, l.result.recording.samples[k].wall_distance[table_wall], 1e-8) << k;
    least = std::min(least, d);
  }
  EXPECT_LT(least, 0.0) << "the unguarded run goes through the table wall";
  // and the table wall's tint turns red once the robot is through it
  bool red = false;
  for (const log::McapMessage& m : scene) {
    const nlohmann::json update = Json(m);
    for (const auto& e : update.at("entities"))
      if (e.at("id") == "vwall_table") {
        const auto& c = e.at("cubes")[0].at("color");
        red = red || (c.at("r").get<double>() > 0.9 && c.at("g").get<double>() < 0.1);
      }
  }
  EXPECT_TRUE(red);
}

TEST(McapObserver, OnChangeChannelsStartAtZeroAndChangeRarely) {
  const Logged& l = FailingRun();
  const log::McapReader r(LogPath());
  const std::size_t cycles = l.result.recording.samples.size();
  for (const char* topic : {"/gestures", "/menu", "/mode"}) {
    const auto m = r.ReadTopic(topic);
    ASSERT_FALSE(m.empty()) << topic;
    EXPECT_EQ(m.front().log_time_ns, 0u) << topic;
    EXPECT_LT(m.size(), cycles / 10) << topic;
    // consecutive messages differ in something but the timestamp
    for (std::size_t k = 1; k < m.size(); ++k) {
      nlohmann::json a = Json(m[k - 1]), b = Json(m[k]);
      a.erase("timestamp");
      b.erase("timestamp");
      EXPECT_NE(a, b) << topic << " message " << k;
    }
  }
  // the trace claps to engage: /mode goes engaged at some point
  bool engaged = false;
  for (const log::McapMessage& m : r.ReadTopic("/mode")) engaged = engaged || Json(m).at("engaged").get<bool>();
  EXPECT_TRUE(engaged);
  EXPECT_EQ(l.result.report.at("mcap"), "run.mcap");
}

// `fuzz --mcap`: each failing run and its shrunk replay leave a log beside their
// scenario file, and the log's final verdicts are the failures fuzz.json lists.
TEST(McapObserver, FuzzWritesTheFailingAndShrunkRunsLogs) {
  const fs::path out = handjog::testing::TempDir("");
  FuzzOptions o;
  // zones off: run 12 of seed 3 crosses a wall
  o.traces = 13;
  o.seed = 3;
  o.safety = kRoot + "/tests/fixtures/safety_zones_off.yaml";
  o.shrink_runs = 4;
  o.out_dir = out.string();
  o.mcap = true;
  const FuzzResult res = RunFuzz(o);
  ASSERT_GT(res.json.at("failures").size(), 0u);
  int logs = 0;
  std::vector<fs::path> first_logs;
  for (const auto& f : res.json.at("failures"))
    for (const char* key : {"scenario", "min_scenario"}) {
      if (!f.contains(key)) continue;
      const fs::path log_file = (out / f.at(key).get<std::string>()).replace_extension(".mcap");
      ASSERT_TRUE(fs::exists(log_file)) << log_file;
      first_logs.push_back(log_file);
      const log::McapReader r(log_file.string());
      bool failed = false;
      for (const log::McapMessage& m : r.ReadTopic("/expectations")) {
        const nlohmann::json j = Json(m);
        failed = failed || (j.at("final").get<bool>() && !j.at("passed").get<bool>());
      }
      EXPECT_TRUE(failed) << log_file << ": the re-run with the log fails as the campaign's did";
      ++logs;
    }
  EXPECT_GE(logs, 2);  // the run and its shrunk replay at least
  // a campaign's logs are its own: a second one into the same folder removes them first
  o.traces = 1;
  const FuzzResult again = RunFuzz(o);
  std::vector<fs::path> second_logs;
  for (const auto& f : again.json.at("failures"))
    for (const char* key : {"scenario", "min_scenario"})
      if (f.contains(key))
        second_logs.push_back((out / f.at(key).get<std::string>()).replace_extension(".mcap"));
  for (const fs::path& p : first_logs) {
    if (std::find(second_logs.begin(), second_logs.end(), p) == second_logs.end()) {
      EXPECT_FALSE(fs::exists(p)) << p;
    }
  }
}

// The shipped Foxglove layout (render/foxglove_layout.json) reads only what the log
// has: every topic its panels name is a channel, every message path's first field
// is in that channel's schema.
TEST(McapObserver, TheFoxgloveLayoutNamesOnlyLoggedTopicsAndFields) {
  const log::McapReader r(LogPath());
  const nlohmann::json layout =
      nlohmann::json::parse(handjog::testing::ReadText(kRoot + "/render/foxglove_layout.json"));
  int checked = 0;
  const auto check = [&](const std::string& path) {
    const std::size_t dot = path.find_first_of(".[");
    const std::string topic = path.substr(0, dot);
    const log::McapChannelInfo* c = r.FindChannel(topic);
    ASSERT_NE(c, nullptr) << "the layout reads " << path;
    ++checked;
    if (dot == std::string::npos || path[dot] != '.') return;
    std::string field = path.substr(dot + 1);
    field = field.substr(0, field.find_first_of(".["));
    const nlohmann::json schema = nlohmann::json::parse(r.FindSchema(c->schema_id)->data);
    EXPECT_TRUE(schema.at("properties").contains(field)) << path;
  };
  std::function<void(const nlohmann::json&)> walk = [&](const nlohmann::json& j) {
    if (j.is_object()) {
      for (const auto& [k, v] : j.items()) {
        if (v.is_string() && (k == "value" || k == "topicPath" || (k == "topic" && !v.get<std::string>().empty())))
          check(v.get<std::string>());
        else if (k == "topics" && v.is_object())
          for (const auto& [t, unused] : v.items()) check(t);
        else
          walk(v);
      }
    } else if (j.is_array()) {
      for (const auto& v : j) walk(v);
    }
  };
  walk(layout.at("configById"));
  EXPECT_GE(checked, 10);
  // the 3D panel draws the URDF from its topic
  EXPECT_EQ(layout.at("configById").at("3D!handjog").at("layers").at("irb140").at("topic"),
            "/robot_description");
}

// The log's thread changes nothing in the file: the failing fixture (verdicts that
// change between cycles, the failure instant) logged in line on the loop's thread and
// through a ring of one slot (the loop waits on the log at every cycle) is byte for
// byte the file the default ring of the threaded log writes.
TEST(McapObserver, TheThreadedLogIsByteForByteTheInlineOne) {
  const std::string threaded = handjog::testing::ReadText(LogPath());
  ASSERT_GT(threaded.size(), 100000u);
  const auto run = [](bool threaded_log, int slots) {
    const fs::path dir = handjog::testing::TempDir(threaded_log ? "mcap_ring" : "mcap_inline");
    RunOptions o;
    o.out_dir = dir.string();
    o.render = false;
    o.mcap = true;
    o.mcap_threaded = threaded_log;
    o.mcap_queue_slots = slots;
    const ScenarioResult r = RunScenario(LoadScenario(kRoot + "/tests/fixtures/wall_stop_unguarded.yaml"), o);
    EXPECT_FALSE(r.passed);
    return handjog::testing::ReadText(dir / r.name / "run.mcap");
  };
  const std::string inline_log = run(false, 1);
  EXPECT_TRUE(inline_log == threaded) << "inline " << inline_log.size() << " bytes, threaded "
                                      << threaded.size();
  const std::string one_slot = run(true, 1);
  EXPECT_TRUE(one_slot == threaded) << "one slot " << one_slot.size() << " bytes, threaded "
                                    << threaded.size();
}


// A disk that fills mid-run: the log's thread meets the failed write, and the loop
// gets the writer's error, naming the file, from OnCycle a ring's length of cycles
// later at most (as unthreaded, where it comes at once), not at the end; no half file
// is left under either name. The file size limit (RLIMIT_FSIZE, SIGXFSZ ignored)
// makes the first chunk's write fail: uncompressed, 1 MiB, after about 200 cycles.
TEST(McapObserver, AFailedWriteOnTheLogsThreadStopsTheLoopWithItsError) {
  const ScenarioSpec spec = LoadScenario(kRoot + "/tests/fixtures/wall_stop_unguarded.yaml");
  auto twin = backend::SimBackend::Load(spec.cell);
  twin->Reset(spec.start_q);
  stack::StackConfig config;
  config.robot = kinematics::RobotModel::FromUrdfFile(spec.robot);
  config.safety = safety::LoadSafetyConfig(spec.safety);
  stack::ControlStack stack;
  stack.Configure(config);
  const stack::StepResult step{};
  for (const bool threaded_log : {true, false}) {
    const fs::path dir = handjog::testing::TempDir(threaded_log ? "mcap_full_t" : "mcap_full_i");
    const fs::path file = dir / "run.mcap";
    McapRunInfo info;
    info.robot_urdf = spec.robot;
    info.threaded = threaded_log;
    log::McapOptions options;
    options.compression = log::McapCompression::kNone;
    rlimit old{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = 256 * 1024;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string error;
    int stopped_at = -1;
    {
      McapObserver mcap(file.string(), options, *twin, stack, info);
      for (int c = 0; c < 5000 && stopped_at < 0; ++c) {
        try {
          mcap.OnCycle(SecondsToNs(0.004 * c), step, *twin);
        } catch (const EnvironmentError& e) {
          error = e.what();
          stopped_at = c;
        }
      }
    }
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, old_handler);
    const char* how = threaded_log ? "threaded" : "inline";
    EXPECT_NE(error.find("run.mcap.tmp: write failed"), std::string::npos) << how << ": " << error;
    // about 200 cycles fill the chunk; the ring holds 128 more
    EXPECT_GT(stopped_at, 100) << how;
    EXPECT_LT(stopped_at, 200 + info.queue_slots + 100) << how;
    EXPECT_FALSE(fs::exists(file)) << how;
    EXPECT_FALSE(fs::exists(dir / "run.mcap.tmp")) << how;
  }
}

}  // namespace
}  // namespace handjog::scenario
