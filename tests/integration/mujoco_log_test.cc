// MuJoCo's default handlers append every warning to MUJOCO_LOG.TXT in the current
// directory; handjog routes them through its own (backend/sim/mujoco_messages.h) into
// the scenario's report. The binary runs in an empty folder: a scenario that passes
// and one that makes MuJoCo warn on every step both leave that folder without a
// MUJOCO_LOG.TXT, and the warning's text is in physics_ok's detail.

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/files.h"

namespace handjog {
namespace {

namespace fs = std::filesystem;
using ::handjog::testing::kRoot;

// an empty folder of its own for each test, removed afterwards
class MujocoLog : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::handjog::testing::TempDir("");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // handjog ARGS with dir_ as its current directory; returns the exit code
  int Handjog(const std::string& args) {
    testing::ChildProcess p("/bin/sh", {"-c", "cd '" + dir_.string() + "' && exec '" +
                                                  std::string(HANDJOG_BINARY) + "' " + args});
    p.Wait(testing::ChildProcess::Clock::now() + std::chrono::minutes(3));
    output_ = p.output();
    return p.exit_code();
  }

  nlohmann::json Report(const std::string& scenario) {
    std::ifstream in(dir_ / "out" / scenario / "report.json");
    return nlohmann::json::parse(in);
  }

  fs::path dir_;
  std::string output_;
};

TEST_F(MujocoLog, APassingScenarioLeavesNoLog) {
  ASSERT_EQ(Handjog("scenario " + kRoot + "/scenarios/wall_stop.yaml --out out --no-render"), 0)
      << output_;
  EXPECT_FALSE(fs::exists(dir_ / "MUJOCO_LOG.TXT"));
  const nlohmann::json r = Report("wall_stop");
  const nlohmann::json& last = r["expectations"].back();
  EXPECT_EQ(last["name"], "physics_ok");
  EXPECT_EQ(last["detail"], "no MuJoCo warning");
}

TEST_F(MujocoLog, AWarningGoesIntoTheReportNotIntoTheDirectory) {
  ASSERT_EQ(Handjog("scenario " + kRoot +
                    "/tests/fixtures/physics_warning.yaml --out out --no-render"),
            1)
      << output_;
  EXPECT_FALSE(fs::exists(dir_ / "MUJOCO_LOG.TXT"));
  // MuJoCo's default handler prints "WARNING: ..."; ours puts it in the report only
  EXPECT_EQ(output_.find("WARNING"), std::string::npos) << output_;
  const nlohmann::json r = Report("physics_warning");
  const nlohmann::json& last = r["expectations"].back();
  EXPECT_EQ(last["name"], "physics_ok");
  EXPECT_EQ(last["passed"], false);
  // MuJoCo counts every collision pass that overflows (at most one per pass: the
  // reset's forward pass and 1000 steps of 1 ms) and words the first one
  const int count = last["measured"].get<int>();
  EXPECT_GE(count, 1);
  EXPECT_LE(count, 1001);
  EXPECT_EQ(last["detail"], std::to_string(count) +
                                " MuJoCo warnings: Pre-allocated contact buffer is full. Increase "
                                "nconmax above 2. Time = 0.0000.");
  // the command line's verdict line says the same
  EXPECT_NE(output_.find("Pre-allocated contact buffer is full. Increase nconmax above 2."),
            std::string::npos)
      << output_;
}

}  // namespace
}  // namespace handjog
