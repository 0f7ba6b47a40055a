// The live window end to end under a virtual X server (xvfb-run, from Debian's
// xvfb, installed by scripts/install-deps.sh): `handjog run --view` shows frames
// while the loop keeps real time, and `handjog view` plays a scenario to its
// verdict and writes a snapshot that is a picture, not a blank buffer, its HUD red
// when an expectation fails.

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/files.h"
#include "render/image.h"

namespace {

namespace fs = std::filesystem;
using handjog::testing::ChildProcess;
using Clock = std::chrono::steady_clock;
using handjog::testing::kRoot;
using handjog::testing::TempDir;

bool HaveXvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// handjog under its own virtual display (-a: a free display number). The X
// authority file lives in the test's own directory (-f): without one, xvfb-run makes
// a temporary directory of its own, and when removing it fails it exits 5 in place of
// handjog's exit code (seen once in a fresh-clone CI run on a loaded host).
ChildProcess UnderXvfb(const fs::path& dir, const std::vector<std::string>& args) {
  std::vector<std::string> a = {"-a", "-f", (dir / "Xauthority").string(), "-s",
                                "-screen 0 1280x1024x24 -nolisten tcp", HANDJOG_BINARY};
  a.insert(a.end(), args.begin(), args.end());
  return ChildProcess("/usr/bin/xvfb-run", a);
}

std::size_t Colours(const handjog::render::Image& img) {
  std::set<int> c;
  for (std::size_t i = 0; i + 2 < img.rgb.size(); i += 3)
    c.insert(img.rgb[i] << 16 | img.rgb[i + 1] << 8 | img.rgb[i + 2]);
  return c.size();
}

TEST(Window, RunViewShowsFramesWhileTheLoopRuns) {
  if (!HaveXvfb()) GTEST_SKIP() << "xvfb-run missing (scripts/install-deps.sh installs xvfb)";
  const fs::path dir = TempDir("run");
  ChildProcess run = UnderXvfb(dir, {"run", "--input", "trace:" + kRoot + "/traces/wall_stop.yaml",
                                "--view", "--duration", "3", "--out", dir.string()});
  run.Wait(Clock::now() + std::chrono::seconds(60));
  ASSERT_EQ(run.exit_code(), 0) << run.output();
  const nlohmann::json j = handjog::testing::ReadJson(dir / "run.json");
  // 3 s at 30 snapshots a second; the window draws what it can of them
  EXPECT_GT(j["view_frames"].get<long>(), 5) << run.output();
  EXPECT_LE(j["view_frames"].get<long>(), 92) << run.output();
  EXPECT_GT(j["control_cycles"].get<long>(), 0);
  EXPECT_NE(run.output().find("frames shown"), std::string::npos) << run.output();
}

// Pixels of the top `rows` rows that are the HUD's alarm red.
long RedPixelsInTopRows(const handjog::render::Image& img, int rows) {
  long n = 0;
  for (int y = 0; y < rows && y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.rgb.data() + (static_cast<std::size_t>(y) * img.width + x) * 3;
      if (p[0] > 170 && p[1] < 60 && p[2] < 60) ++n;
    }
  return n;
}

TEST(Window, ViewPlaysAScenarioToItsVerdictAndSnapshotsAPicture) {
  if (!HaveXvfb()) GTEST_SKIP() << "xvfb-run missing (scripts/install-deps.sh installs xvfb)";
  const fs::path dir = TempDir("view");
  const fs::path png = dir / "last.png";
  ChildProcess view = UnderXvfb(dir, {"view", kRoot + "/scenarios/wall_stop.yaml", "--speed", "50",
                                 "--width", "320", "--height", "240", "--snapshot", png.string()});
  view.Wait(Clock::now() + std::chrono::seconds(240));
  ASSERT_EQ(view.exit_code(), 0) << view.output();
  EXPECT_NE(view.output().find("PASS wall_stop"), std::string::npos) << view.output();
  const handjog::render::Image img = handjog::render::ReadPng(png.string());
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
  EXPECT_GT(Colours(img), 50u) << "a rendered cell, not a cleared buffer";
  EXPECT_EQ(RedPixelsInTopRows(img, 60), 0) << "a passing run's safety field is never red";
}

// The window's HUD is judged by the same monitors as the frames: the unguarded
// fixture ends with the TCP in the table, so its last view has the safety field red.
TEST(Window, ViewOfAFailingScenarioShowsTheFailureInTheHud) {
  if (!HaveXvfb()) GTEST_SKIP() << "xvfb-run missing (scripts/install-deps.sh installs xvfb)";
  const fs::path dir = TempDir("view-fail");
  const fs::path png = dir / "last.png";
  ChildProcess view = UnderXvfb(dir, {"view", kRoot + "/tests/fixtures/wall_stop_unguarded.yaml", "--speed",
                                 "50", "--width", "640", "--height", "360", "--snapshot", png.string()});
  view.Wait(Clock::now() + std::chrono::seconds(240));
  EXPECT_EQ(view.exit_code(), 1) << view.output();
  EXPECT_NE(view.output().find("FAIL wall_stop_unguarded"), std::string::npos) << view.output();
  const handjog::render::Image img = handjog::render::ReadPng(png.string());
  ASSERT_EQ(img.width, 640);
  EXPECT_GT(RedPixelsInTopRows(img, 60), 200) << "the safety field is red";
}

TEST(Window, NoDisplayIsOneLineAndNothingMoves) {
  const fs::path dir = TempDir("nodisplay");
  // no DISPLAY: the window cannot open; run says so and stops
  ChildProcess run("/usr/bin/env", {"-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", HANDJOG_BINARY, "run",
                                    "--input", "trace:" + kRoot + "/traces/wall_stop.yaml", "--view",
                                    "--duration", "3"});
  run.Wait(Clock::now() + std::chrono::seconds(30));
  EXPECT_EQ(run.exit_code(), 3) << run.output();
  EXPECT_NE(run.output().find("--view: cannot open a window"), std::string::npos) << run.output();
}

}  // namespace
