// The suite as a user sees it: every scenario run with frames, plots and (for
// wall_stop) a video; index.html lists them all and renders in headless Chromium;
// the MP4 plays (ffprobe) for the expected duration at 25 fps.

#include "scenario/suite_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "common/child_process.h"
#include "common/files.h"
#include "render/image.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {
namespace fs = std::filesystem;

using handjog::testing::CommandResult;
using handjog::testing::RunCommand;

bool OnPath(const char* tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

class SuiteTest : public ::testing::Test {
 protected:
  // Under CTest (HANDJOG_SUITE_DIR set) the scenario.* tests, one per file, have
  // already run every scenario into that folder (wall_stop with --video): their
  // reports are read back rather than every scenario run a second time. Run
  // directly, the suite runs them all itself into a scratch folder.
  static void SetUpTestSuite() {
    const char* shared = std::getenv("HANDJOG_SUITE_DIR");
    owns_dir_ = shared == nullptr || *shared == '\0';
    dir_ = new std::string(owns_dir_ ? handjog::testing::TempDir("").string() : std::string(shared));
    results_ = new std::vector<ScenarioResult>();
    for (const auto& e : fs::directory_iterator(fs::path(handjog::testing::kRoot) / "scenarios")) {
      if (e.path().extension() != ".yaml") continue;
      const ScenarioSpec spec = LoadScenario(e.path().string());
      names_.insert(spec.name);
      if (!owns_dir_) {
        const fs::path report = fs::path(*dir_) / spec.name / "report.json";
        ScenarioResult r = LoadReportedResult(report.string());
        if (r.name != spec.name) ADD_FAILURE() << "no report of scenario " << spec.name << " at " << report;
        else results_->push_back(std::move(r));
        continue;
      }
      RunOptions o;
      o.out_dir = *dir_;
      o.video = spec.name == "wall_stop";
      results_->push_back(RunScenario(spec, o));
    }
    index_ = new std::string(WriteSuiteReport(*results_, *dir_));
  }
  static void TearDownTestSuite() {
    if (owns_dir_) fs::remove_all(*dir_);
    delete dir_;
    delete results_;
    delete index_;
  }
  static const ScenarioResult* Find(const std::string& name) {
    for (const auto& r : *results_)
      if (r.name == name) return &r;
    return nullptr;
  }

  static std::string* dir_;
  static std::string* index_;
  static std::vector<ScenarioResult>* results_;
  static std::set<std::string> names_;
  static bool owns_dir_;
};
bool SuiteTest::owns_dir_ = true;
std::string* SuiteTest::dir_ = nullptr;
std::string* SuiteTest::index_ = nullptr;
std::vector<ScenarioResult>* SuiteTest::results_ = nullptr;
std::set<std::string> SuiteTest::names_;

TEST_F(SuiteTest, IndexListsEveryScenarioWithVerdictAndLinksThatExist) {
  ASSERT_GE(names_.size(), 2u);
  std::ifstream in(*index_);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string html = ss.str();
  for (const auto& r : *results_) {
    EXPECT_NE(html.find("<tr id=\"" + r.name + "\">"), std::string::npos) << r.name;
    EXPECT_NE(html.find(r.name + "/response.svg"), std::string::npos) << r.name;
    EXPECT_NE(html.find(r.name + "/report.json"), std::string::npos) << r.name;
  }
  // no network: nothing fetched from elsewhere
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  // every relative link and image resolves to a file
  int links = 0;
  for (const std::string attr : {"href=\"", "src=\""}) {
    for (std::size_t p = html.find(attr); p != std::string::npos; p = html.find(attr, p + 1)) {
      const std::size_t b = p + attr.size(), e = html.find('"', b);
      const std::string target = html.substr(b, e - b);
      EXPECT_TRUE(fs::exists(fs::path(*dir_) / target)) << target;
      ++links;
    }
  }
  EXPECT_GT(links, 10);
  // the wall_stop row links its video
  EXPECT_NE(html.find("wall_stop/video.mp4"), std::string::npos);
}

TEST_F(SuiteTest, PlotsAreWrittenAndNotBlank) {
  for (const auto& r : *results_) {
    for (const std::string& p : {r.plots.response, r.plots.walls, r.plots.timeline, r.plots.paths}) {
      const std::string svg = handjog::testing::ReadText(p);
      // a whole SVG 1000 px wide with its series drawn: a run where nothing moves
      // still draws every line (flat), each a path of at least two vertices
      ASSERT_GT(svg.size(), 1000u) << p;
      EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << p;
      EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1000\""), std::string::npos) << p;
      EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n") << p;
      int drawn = 0;
      for (std::size_t at = svg.find("<path clip-path"); at != std::string::npos;
           at = svg.find("<path clip-path", at + 1))
        if (svg.find(" L", at) < svg.find("/>", at)) ++drawn;
      EXPECT_GE(drawn, 2) << p;
    }
  }
}

TEST_F(SuiteTest, WallStopVideoPlaysAt25FpsForTheScenarioDuration) {
  if (!OnPath("ffprobe")) GTEST_SKIP() << "ffprobe (Debian's ffmpeg) not installed: run scripts/install-deps.sh";
  const ScenarioResult* r = Find("wall_stop");
  ASSERT_NE(r, nullptr);
  ASSERT_FALSE(r->video.empty());
  const CommandResult probe = RunCommand(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,r_frame_rate,nb_read_frames:format=duration "
      "-of default=noprint_wrappers=1 '" + r->video + "'");
  ASSERT_EQ(probe.exit_code, 0) << probe.output;
  const std::string& out = probe.output;
  const double sim_s = r->report["sim_time_s"].get<double>();
  const long frames = static_cast<long>(std::ceil(sim_s * 25.0 - 1e-9));
  EXPECT_NE(out.find("codec_name=h264"), std::string::npos) << out;
  EXPECT_NE(out.find("r_frame_rate=25/1"), std::string::npos) << out;
  EXPECT_NE(out.find("width=640"), std::string::npos) << out;
  EXPECT_NE(out.find("nb_read_frames=" + std::to_string(frames) + "\n"), std::string::npos) << out;
  const std::size_t d = out.find("duration=");
  ASSERT_NE(d, std::string::npos) << out;
  EXPECT_NEAR(std::stod(out.substr(d + 9)), frames / 25.0, 0.05) << out;
}

TEST_F(SuiteTest, IndexRendersInHeadlessChromium) {
  const char* browser = OnPath("chromium") ? "chromium" : OnPath("chromium-browser") ? "chromium-browser" : nullptr;
  if (browser == nullptr)
    GTEST_SKIP() << "chromium not installed here; `make test` installs it (scripts/install-deps.sh --test)";
  // the browser's profile and the screenshot go to a scratch folder, not the report's
  const fs::path scratch = handjog::testing::TempDir("chromium");
  const fs::path profile = scratch / "profile";
  const fs::path shot = scratch / "index-screenshot.png";
  fs::create_directories(profile);
  const std::string cmd = std::string("timeout 120 ") + browser +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                          " --disable-background-networking --disable-component-update"
                          " --disable-sync --user-data-dir='" + profile.string() +
                          "' --screenshot='" + shot.string() +
                          "' --window-size=1200,800 'file://" + fs::absolute(*index_).string() +
                          "' 2>&1";
  const CommandResult browse = RunCommand(cmd);
  ASSERT_EQ(browse.exit_code, 0) << browse.output;
  const render::Image img = render::ReadPng(shot.string());
  ASSERT_EQ(img.width, 1200);
  ASSERT_EQ(img.height, 800);
  // not blank: the table header's dark blue, the PASS badge's green and the
  // thumbnails' many colours are on screen
  long header = 0, pass = 0;
  std::set<int> colours;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
    const int r = img.rgb[i], g = img.rgb[i + 1], b = img.rgb[i + 2];
    colours.insert(r << 16 | g << 8 | b);
    if (std::abs(r - 0x2d) < 8 && std::abs(g - 0x3e) < 8 && std::abs(b - 0x50) < 8) ++header;
    if (std::abs(r - 0x2e) < 8 && std::abs(g - 0x7d) < 8 && std::abs(b - 0x32) < 8) ++pass;
  }
  EXPECT_GT(header, 1000) << "no table header in the screenshot";
  EXPECT_GT(pass, 50) << "no PASS badge in the screenshot";
  EXPECT_GT(colours.size(), 500u) << "too few colours: thumbnails missing?";
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace handjog::scenario

namespace handjog::scenario {
namespace {

// One CTest per scenario writes into one folder: each run's index must list every
// scenario reported there so far, and skip a report.json that is not one.
TEST(SuiteIndex, SeparateRunsIntoOneFolderAddUpToOneSuite) {
  const fs::path dir = handjog::testing::TempDir("");
  const auto write_report = [&](const std::string& name, bool passed) {
    fs::create_directories(dir / name);
    nlohmann::json j;
    j["scenario"] = name;
    j["passed"] = passed;
    j["description"] = "desc of " + name;
    j["expectations"] = {{{"name", "moved(tcp)"}, {"passed", passed}, {"detail", "d"}}};
    j["frames"] = nlohmann::json::array({"frame_0001.000s.png"});
    j["plots"] = {{"response", "response.png"}, {"walls", "walls.png"}, {"timeline", "timeline.png"}};
    std::ofstream(dir / name / "report.json") << j.dump();
  };
  write_report("alpha", true);
  write_report("beta", false);
  fs::create_directories(dir / "half");
  std::ofstream(dir / "half" / "report.json") << "{\"scenario\": \"half\", \"pass";  // being written

  // this run: gamma only (its own result wins over a stale report of the same name)
  write_report("gamma", false);
  ScenarioResult gamma = LoadReportedResult((dir / "gamma" / "report.json").string());
  ASSERT_EQ(gamma.name, "gamma");
  ASSERT_EQ(gamma.frames.size(), 1u);
  EXPECT_EQ(gamma.plots.walls, (dir / "gamma" / "walls.png").string());
  gamma.passed = true;
  const std::string path = WriteSuiteReport({gamma}, dir.string());

  std::ifstream in(path);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("3 scenarios: 2 passed, 1 failed"), std::string::npos) << html.substr(0, 2000);
  const std::size_t a = html.find("<tr id=\"alpha\""), b = html.find("<tr id=\"beta\""),
                    g = html.find("<tr id=\"gamma\"");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(g, std::string::npos);
  EXPECT_LT(a, b);
  EXPECT_LT(b, g);  // by name
  EXPECT_EQ(html.find("<tr id=\"half\""), std::string::npos);
  EXPECT_NE(html.find("beta/walls.png"), std::string::npos);
  EXPECT_TRUE(LoadReportedResult((dir / "half" / "report.json").string()).name.empty());
  EXPECT_TRUE(LoadReportedResult((dir / "missing.json").string()).name.empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace handjog::scenario
