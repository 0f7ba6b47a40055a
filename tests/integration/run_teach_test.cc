// Teaching mode live: `handjog run --input trace:traces/teach_record_play.yaml
// --library DIR` records a demonstration by gestures in real time (the same trace
// as scenarios/teach_record_play.yaml: Teaching > Record, Linear, clap, jog, clap),
// saves it to DIR between cycles, then picks it from the menu's list and plays it.
// The recording must land in DIR, and it must be the one the lockstep scenario
// records from the same trace.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/files.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"
#include "teach/action_library.h"

namespace handjog {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using testing::ChildProcess;

using ::handjog::testing::kRoot;
const std::string kBinary = HANDJOG_BINARY;

using ::handjog::testing::TempDir;

// The one action the lockstep scenario records from the same trace.
teach::Action ScenarioRecording(const fs::path& out) {
  scenario::RunOptions o;
  o.out_dir = out.string();
  o.render = false;
  const scenario::ScenarioSpec spec =
      scenario::LoadScenario(kRoot + "/scenarios/teach_record_play.yaml");
  const scenario::ScenarioResult r = scenario::RunScenario(spec, o);
  EXPECT_TRUE(r.passed) << r.report.dump(2);
  teach::ActionLibrary lib((out / spec.name / "actions").string());
  lib.Refresh();
  EXPECT_EQ(lib.size(), 1);
  return lib.Load(lib.name(0));
}

TEST(RunTeach, ARecordingByGesturesLandsInTheLibraryAndPlaysFromTheMenu) {
  const fs::path dir = TempDir("live");
  const fs::path lib_dir = dir / "library";
  // real time: the trace lasts 15 s
  ChildProcess run(kBinary, {"run", "--input", "trace:" + kRoot + "/traces/teach_record_play.yaml",
                             "--mode", "menu", "--library", lib_dir.string(), "--out",
                             (dir / "out").string()});
  run.Wait(Clock::now() + std::chrono::seconds(90));
  const std::string output = run.output();
  ASSERT_EQ(run.exit_code(), 0) << output;
  std::ifstream in(dir / "out" / "run.json");
  ASSERT_TRUE(in) << output;
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["library"].get<std::string>(), lib_dir.string());

  // one recording, named by the wall clock's date and time, in DIR
  ASSERT_EQ(j["recorded"].size(), 1u) << j.dump(2);
  const std::string name = j["recorded"][0].get<std::string>();
  EXPECT_TRUE(std::regex_match(name, std::regex(R"(\d{4}-\d\d-\d\d_\d\d-\d\d-\d\d(_\d+)?)"))) << name;
  ASSERT_TRUE(fs::exists(lib_dir / (name + ".json"))) << output;
  const teach::ActionLibrary lib(lib_dir.string());
  const teach::Action live = lib.Load(name);
  const kinematics::RobotModel robot =
      kinematics::RobotModel::FromUrdfFile(kRoot + "/models/irb140.urdf");
  EXPECT_EQ(live.source, "gesture");
  EXPECT_EQ(live.cell, "lab_cell");
  EXPECT_EQ(live.robot_hash, robot.hash());
  // the host said so as it happened, and then played it from the menu's list to
  // its end
  EXPECT_NE(output.find("teach: t="), std::string::npos) << output;
  std::vector<std::string> log;
  for (const auto& line : j["teach"]) log.push_back(line.get<std::string>());
  auto logged = [&log](const std::string& what) {
    for (const std::string& l : log)
      if (l.find(what) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(logged("recorded " + name + " (" + std::to_string(live.samples.size()) + " samples)"))
      << j["teach"].dump(2);
  EXPECT_TRUE(logged("playing " + name)) << j["teach"].dump(2);
  EXPECT_TRUE(logged("playback ended")) << j["teach"].dump(2);

  // the same demonstration the lockstep scenario records from the same trace. The
  // live loop's first deadline falls a little after the trace's t = 0, so each clap
  // may land one cycle later or earlier; a deadline the wall clock skipped on a
  // loaded machine drops a cycle (counted as an overrun)
  const teach::Action lockstep = ScenarioRecording(dir / "scenario");
  const long overruns = j["overruns"].get<long>();
  const long dn = static_cast<long>(live.samples.size()) - static_cast<long>(lockstep.samples.size());
  EXPECT_LE(std::abs(dn), 2 + overruns) << live.samples.size() << " vs " << lockstep.samples.size();
  // where it goes: the TCP at the start and at the end of the demonstration
  // (the jog at 40 mm/s moves 0.16 mm in a cycle)
  for (const bool end : {false, true}) {
    const Vector6d q_live = end ? live.samples.back().q : live.samples.front().q;
    const Vector6d q_lock = end ? lockstep.samples.back().q : lockstep.samples.front().q;
    const double d = (kinematics::TcpPose(robot, q_live).translation() -
                      kinematics::TcpPose(robot, q_lock).translation()).norm();
    EXPECT_LT(d * 1e3, 0.5 + 0.2 * static_cast<double>(overruns)) << (end ? "end" : "start");
    std::printf("[ figures ] live vs lockstep recording %s: %.4f mm apart\n",
                end ? "end" : "start", d * 1e3);
  }
  std::printf("[ figures ] live %s: %zu samples (lockstep %zu), %ld overruns, worst lateness "
              "%.2f ms, longest between-cycles hook %.2f ms\n",
              name.c_str(), live.samples.size(), lockstep.samples.size(), overruns,
              j["max_lateness_ms"].get<double>(), j["max_between_ms"].get<double>());
  fs::remove_all(dir);
}

TEST(RunTeach, TheLibraryDefaultsToActionsOfTheCell) {
  // a one-second run from a scratch directory: the library is actions/lab_cell/
  // there, as `handjog actions` uses it
  const fs::path dir = TempDir("default");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  ChildProcess run(kBinary, {"run", "--input", "trace:" + kRoot + "/traces/teach_record_play.yaml",
                             "--mode", "menu", "--duration", "0.5"});
  fs::current_path(cwd);
  run.Wait(Clock::now() + std::chrono::seconds(60));
  const std::string output = run.output();
  ASSERT_EQ(run.exit_code(), 0) << output;
  EXPECT_NE(output.find("library: actions/lab_cell (0 action(s))"), std::string::npos) << output;
  EXPECT_TRUE(fs::is_directory(dir / "actions" / "lab_cell"));
  fs::remove_all(dir);
}

TEST(RunTeach, ALibraryThatIsAFileIsBadInput) {
  const fs::path dir = TempDir("file");
  const fs::path file = dir / "not_a_dir";
  std::ofstream(file) << "x\n";
  ChildProcess run(kBinary, {"run", "--input", "trace:" + kRoot + "/traces/teach_record_play.yaml",
                             "--library", file.string()});
  run.Wait(Clock::now() + std::chrono::seconds(60));
  EXPECT_EQ(run.exit_code(), 2);
  EXPECT_NE(run.output().find("--library " + file.string() + ": not a directory"),
            std::string::npos)
      << run.output();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace handjog
