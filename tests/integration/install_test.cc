// `make install PREFIX=P` gives a handjog that stands on its own: the build is
// installed into a temporary prefix (cmake --install, which `make install` runs),
// the prefix is then moved, and the moved copy runs from folders outside the
// checkout with an empty environment (PATH=/usr/bin:/bin, no HANDJOG_DATA, no
// build tree on the path). Its data comes from P/share/handjog or $HANDJOG_DATA,
// never from the checkout it was built from: with the installed models taken away
// it fails, naming only the install, although the checkout still has them.

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/files.h"
#include "scenario/scenario_spec.h"

namespace handjog {
namespace {

namespace fs = std::filesystem;
using ::handjog::testing::kRoot;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// `program args` in `dir` with an empty environment but for PATH, HOME and `env`
Result RunIn(const fs::path& dir, const std::vector<std::string>& env, const std::string& program,
             const std::string& args) {
  std::vector<std::string> argv{"-i", "PATH=/usr/bin:/bin", "HOME=" + dir.string()};
  argv.insert(argv.end(), env.begin(), env.end());
  argv.insert(argv.end(), {"/bin/sh", "-c", "cd '" + dir.string() + "' && exec '" + program + "' " + args});
  testing::ChildProcess p("/usr/bin/env", argv);
  p.Wait(testing::ChildProcess::Clock::now() + std::chrono::minutes(3));
  return {p.exit_code(), p.output()};
}

// a second name for the installed binary (a hard link: the binary is large, and
// /proc/self/exe names the link it was started through), a copy across file systems
void LinkBinary(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to);
}

// one install for the whole suite (CMakeLists.txt runs Install.* in one process),
// into a prefix that is then moved
class Install : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = ::handjog::testing::TempDir("");
    const fs::path staged = root_ / "staged";
    const Result r = RunIn(root_, {}, HANDJOG_CMAKE,
                           std::string("--install '") + HANDJOG_BUILD_DIR + "' --prefix '" +
                               staged.string() + "'");
    install_log_ = r.output;
    if (r.exit_code != 0) return;
    // nothing may depend on where it was installed
    fs::rename(staged, root_ / "prefix");
    installed_ = true;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  void SetUp() override { ASSERT_TRUE(installed_) << "cmake --install failed:\n" << install_log_; }

  static fs::path Prefix() { return root_ / "prefix"; }
  static fs::path Data() { return Prefix() / "share/handjog"; }
  static std::string Bin() { return (Prefix() / "bin/handjog").string(); }
  // an empty folder under the test's root, outside the checkout
  static fs::path Folder(const std::string& name) {
    fs::create_directories(root_ / name);
    return root_ / name;
  }

  static inline fs::path root_;
  static inline std::string install_log_;
  static inline bool installed_ = false;
};

TEST_F(Install, TheInstalledHandjogRunsWallStopFromAnotherFolder) {
  const fs::path cwd = Folder("elsewhere");
  const std::string scenario = (Data() / "scenarios/wall_stop.yaml").string();
  const Result r = RunIn(cwd, {}, Bin(), "scenario '" + scenario + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("PASS wall_stop ", 0), 0u) << r.output;
  // the report and frames land under the current folder, as from the build tree
  std::ifstream in(cwd / "out/wall_stop/report.json");
  ASSERT_TRUE(in) << r.output;
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report["passed"], true);
  EXPECT_EQ(report["file"], scenario);
  EXPECT_EQ(report["frames"].size(), 4u);
  EXPECT_FALSE(fs::exists(cwd / "MUJOCO_LOG.TXT"));
}

TEST_F(Install, EveryScenarioIsInstalledAndReadsOnlyTheInstall) {
  // the same scenario files as the checkout's scenarios/
  std::set<std::string> checkout, installed;
  for (const auto& e : fs::directory_iterator(kRoot + "/scenarios"))
    if (e.path().extension() == ".yaml") checkout.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(Data() / "scenarios"))
    installed.insert(e.path().filename().string());
  EXPECT_EQ(installed, checkout);
  // the build tree's marker is not installed: only the build tree uses the checkout
  EXPECT_FALSE(fs::exists(Prefix() / "bin/handjog-data-dir.txt"));
  EXPECT_TRUE(fs::exists(Data() / "models/README.md"));

  // each one's cell, robot, safety config, trace (and actions) resolve into the
  // install, as the installed binary resolves them from another folder
  const fs::path cwd = Folder("resolve");
  const fs::path old_cwd = fs::current_path();
  fs::current_path(cwd);
  ::setenv("HANDJOG_DATA", Data().c_str(), 1);
  const std::string data = Data().string() + "/";
  for (const std::string& name : installed) {
    const scenario::ScenarioSpec s = scenario::LoadScenario((Data() / "scenarios" / name).string());
    for (const std::string* p : {&s.cell, &s.robot, &s.safety, &s.trace, &s.actions}) {
      if (p->empty()) continue;
      EXPECT_EQ(p->rfind(data, 0), 0u) << name << ": " << *p;
      EXPECT_TRUE(fs::exists(*p)) << name << ": " << *p;
    }
  }
  ::unsetenv("HANDJOG_DATA");
  fs::current_path(old_cwd);
}

TEST_F(Install, TheInstalledBinaryNeverFallsBackToTheCheckout) {
  // the installed binary beside an empty share/handjog: the scenario's cell is in
  // the checkout (and in the intact install), never looked for there
  const fs::path bare = Folder("bare");
  fs::create_directories(bare / "bin");
  fs::create_directories(bare / "share/handjog");
  LinkBinary(Bin(), bare / "bin/handjog");
  const std::string scenario = (Data() / "scenarios/wall_stop.yaml").string();
  const fs::path cwd = Folder("bare_cwd");
  const std::string args = "scenario '" + scenario + "' --no-render";
  Result r = RunIn(cwd, {}, (bare / "bin/handjog").string(), args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "handjog: " + scenario +
                          ": file 'models/lab_cell.xml' not found (looked in the current directory, "
                          "beside " + scenario + " and in " + (bare / "share/handjog").string() +
                          ")\n");

  // HANDJOG_DATA names another data folder, and wins
  r = RunIn(cwd, {"HANDJOG_DATA=" + Data().string()}, (bare / "bin/handjog").string(), args);
  EXPECT_EQ(r.exit_code, 0) << r.output;

  // a lone binary with no data folder says how to give it one
  const fs::path lone = Folder("lone");
  LinkBinary(Bin(), lone / "handjog");
  r = RunIn(cwd, {}, (lone / "handjog").string(), args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "handjog: " + scenario +
                          ": file 'models/lab_cell.xml' not found (looked in the current directory, "
                          "beside " + scenario + "; no data folder: set HANDJOG_DATA)\n");
}

TEST_F(Install, RunHelpShowsTheInstalledModelsNotTheBuildMachinesCheckout) {
  const Result r = RunIn(Folder("help"), {}, Bin(), "run --help");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find(kRoot), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((Data() / "models/lab_cell.xml").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((Data() / "models/irb140.urdf").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((Data() / "models/cell_safety.yaml").string()), std::string::npos)
      << r.output;
}

TEST_F(Install, BenchSaysInOneLineWhenItWasNotBuilt) {
  // the bench is optional: an install without handjog-bench (as from a machine
  // without Google Benchmark or Orocos KDL) still has `handjog bench`, which says so
  const fs::path bench = Prefix() / "bin/handjog-bench";
  EXPECT_EQ(fs::exists(bench), fs::exists(fs::path(HANDJOG_BUILD_DIR) / "bin/handjog-bench"));
  fs::remove(bench);
  const Result r = RunIn(Folder("bench"), {}, Bin(), "bench --quick");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.output, "handjog: bench: not built (no " + bench.string() +
                          "; it needs Google Benchmark and Orocos KDL when CMake configures)\n");
}

}  // namespace
}  // namespace handjog
