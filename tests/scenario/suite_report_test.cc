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
#include "scenario/suite_run.h"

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
      o.run_id = "suite-test";
      results_->push_back(RunScenario(spec, o));
    }
    // under CTest the scenario processes share one run id (CMakeLists.txt)
    const std::string run_id = results_->empty() ? "" : results_->front().report.value("run_id", "");
    index_ = new std::string(WriteSuiteReport(*results_, *dir_, run_id));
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
    EXPECT_NE(html.find("<tr id=\"" + r.name + "\""), std::string::npos) << r.name;
    ASSERT_TRUE(r.report.contains("plots")) << r.name;
    for (const auto& [what, file] : r.report["plots"].items())
      EXPECT_NE(html.find(r.name + "/" + file.get<std::string>()), std::string::npos) << r.name << " " << what;
    EXPECT_NE(html.find(r.name + "/report.json"), std::string::npos) << r.name;
    EXPECT_NE(html.find("handjog scenario " + r.report["file"].get<std::string>()), std::string::npos)
        << r.name << ": no replay command";
  }
  // this run only: every scenario once, nothing listed as an earlier run's
  EXPECT_NE(html.find(std::to_string(results_->size()) + " scenarios:"), std::string::npos);
  EXPECT_EQ(html.find("Earlier runs"), std::string::npos);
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
  // the wall_stop row links its video and plays it inline
  EXPECT_NE(html.find("wall_stop/video.mp4"), std::string::npos);
  EXPECT_NE(html.find("<video controls preload=\"metadata\" src=\"wall_stop/video.mp4\""), std::string::npos);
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

// A suite with one failing scenario (the unguarded wall fixture) and one passing,
// with --video, run on two threads: the page puts the failure first, links it from
// the summary line and plays both videos inline; headless Chromium's DOM holds the
// same, and its screenshot shows the red FAIL badge.
TEST(FailingSuite, FailureComesFirstLinkedWithVideoInHeadlessChromium) {
  const char* browser = OnPath("chromium") ? "chromium" : OnPath("chromium-browser") ? "chromium-browser" : nullptr;
  if (browser == nullptr)
    GTEST_SKIP() << "chromium not installed here; `make test` installs it (scripts/install-deps.sh --test)";
  const fs::path dir = handjog::testing::TempDir("failing_suite");
  const std::vector<ScenarioSpec> specs = {
      LoadScenario(handjog::testing::kRoot + "/scenarios/wall_stop.yaml"),
      LoadScenario(handjog::testing::kRoot + "/tests/fixtures/wall_stop_unguarded.yaml")};
  RunOptions o;
  o.out_dir = dir.string();
  o.video = true;
  o.run_id = "failing-suite";
  const std::vector<ScenarioResult> results = RunSuite(specs, o, 2);
  ASSERT_EQ(results.size(), 2u);
  ASSERT_TRUE(results[0].passed);
  ASSERT_FALSE(results[1].passed);
  const std::string index = WriteSuiteReport(results, dir.string(), o.run_id);

  const fs::path profile = dir / "chromium-profile";
  fs::create_directories(profile);
  const std::string common = std::string("timeout 120 ") + browser +
                             " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                             " --disable-background-networking --disable-component-update"
                             " --disable-sync --user-data-dir='" + profile.string() + "' ";
  const std::string url = "'file://" + fs::absolute(index).string() + "'";
  const CommandResult dom = RunCommand(common + "--dump-dom " + url + " 2>/dev/null");
  ASSERT_EQ(dom.exit_code, 0) << dom.output;
  const std::string& html = dom.output;
  // the summary links the failure, whose row comes first
  EXPECT_NE(html.find("2 scenarios: 1 passed, 1 failed: <a href=\"#wall_stop_unguarded\">"), std::string::npos)
      << html.substr(0, 3000);
  const std::size_t fail_row = html.find("<tr id=\"wall_stop_unguarded\""),
                    pass_row = html.find("<tr id=\"wall_stop\"");
  ASSERT_NE(fail_row, std::string::npos);
  ASSERT_NE(pass_row, std::string::npos);
  EXPECT_LT(fail_row, pass_row);
  // its failing expectation says what was measured against what limit
  EXPECT_NE(html.find("FAIL wall_stop(table): measured ", fail_row), std::string::npos);
  EXPECT_LT(html.find("limit 0 mm", fail_row), pass_row);
  // the videos play inline
  EXPECT_NE(html.find("<video controls=\"\" preload=\"metadata\" src=\"wall_stop_unguarded/video.mp4\""),
            std::string::npos);
  EXPECT_NE(html.find("<video controls=\"\" preload=\"metadata\" src=\"wall_stop/video.mp4\""),
            std::string::npos);

  const fs::path shot = dir / "index-screenshot.png";
  const CommandResult browse =
      RunCommand(common + "--screenshot='" + shot.string() + "' --window-size=1200,800 " + url + " 2>&1");
  ASSERT_EQ(browse.exit_code, 0) << browse.output;
  const render::Image img = render::ReadPng(shot.string());
  long fail_badge = 0;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3)
    if (std::abs(img.rgb[i] - 0xc6) < 8 && std::abs(img.rgb[i + 1] - 0x28) < 8 && std::abs(img.rgb[i + 2] - 0x28) < 8)
      ++fail_badge;
  EXPECT_GT(fail_badge, 50) << "no FAIL badge in the screenshot";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace handjog::scenario

namespace handjog::scenario {
namespace {

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void WriteReport(const fs::path& dir, const std::string& name, bool passed, const std::string& run_id,
                 const std::string& finished_at) {
  fs::create_directories(dir / name);
  nlohmann::json j;
  j["scenario"] = name;
  j["file"] = "scenarios/" + name + ".yaml";
  j["passed"] = passed;
  j["description"] = "desc of " + name;
  j["run_id"] = run_id;
  j["finished_at"] = finished_at;
  j["expectations"] = {{{"name", "wall_stop(table)"}, {"passed", passed}, {"detail", "d"},
                        {"measured", passed ? -1.0 : 9.5}, {"limit", 0.0}, {"unit", "mm"}}};
  if (!passed) j["expectations"][0]["failed_at_s"] = 1.25;
  j["frames"] = nlohmann::json::array({"frame_0001.000s.png"});
  j["plots"] = {{"response", "response.svg"}, {"walls", "walls.svg"}};
  std::ofstream(dir / name / "report.json") << j.dump();
}

// One CTest per scenario writes into one folder: each process's index lists the
// reports of its run (the same run id) as one suite, failures first, and the
// reports of other runs apart with their dates; a report.json that is not one is
// skipped.
TEST(SuiteIndex, OneRunIsOneSuiteAndEarlierRunsAreListedApart) {
  const fs::path dir = handjog::testing::TempDir("");
  WriteReport(dir, "alpha", true, "run-1", "2026-12-16T09:00:00Z");    // an earlier run
  WriteReport(dir, "delta", false, "run-1", "2026-12-16T09:00:05Z");   // an earlier run
  WriteReport(dir, "beta", true, "run-2", "2026-12-17T10:00:00Z");     // this run, another process
  WriteReport(dir, "zeta", false, "run-2", "2026-12-17T10:00:01Z");    // this run, another process
  fs::create_directories(dir / "half");
  std::ofstream(dir / "half" / "report.json") << "{\"scenario\": \"half\", \"pass";  // being written

  // this process's own result: gamma (it wins over the report of the same name)
  WriteReport(dir, "gamma", false, "run-2", "2026-12-17T10:00:02Z");
  ScenarioResult gamma = LoadReportedResult((dir / "gamma" / "report.json").string());
  ASSERT_EQ(gamma.name, "gamma");
  ASSERT_EQ(gamma.frames.size(), 1u);
  ASSERT_EQ(gamma.expectations.size(), 1u);
  EXPECT_EQ(gamma.expectations[0].unit, "mm");
  EXPECT_EQ(gamma.expectations[0].measured, 9.5);
  EXPECT_EQ(gamma.expectations[0].failed_at_s, std::optional<double>(1.25));
  gamma.passed = true;
  const std::string html = ReadAll(WriteSuiteReport({gamma}, dir.string(), "run-2"));

  EXPECT_NE(html.find("3 scenarios: 2 passed, 1 failed: <a href=\"#zeta\">zeta</a>."), std::string::npos)
      << html.substr(0, 3000);
  const std::size_t z = html.find("<tr id=\"zeta\""), b = html.find("<tr id=\"beta\""),
                    g = html.find("<tr id=\"gamma\""), earlier = html.find("Earlier runs in this folder");
  ASSERT_NE(z, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(g, std::string::npos);
  ASSERT_NE(earlier, std::string::npos);
  EXPECT_LT(z, b);  // the failure first
  EXPECT_LT(b, g);  // then by name
  EXPECT_LT(g, earlier);
  // the failing expectation with measured vs limit, unit and instant
  EXPECT_NE(html.find("FAIL wall_stop(table): measured 9.5 mm, limit 0 mm, at 1.250 s"), std::string::npos);
  // plots as the report names them, whatever their extension; a frame as thumbnail
  EXPECT_NE(html.find("href=\"zeta/walls.svg\""), std::string::npos);
  EXPECT_NE(html.find("<img class=\"thumb\" src=\"zeta/frame_0001.000s.png\""), std::string::npos);
  EXPECT_EQ(html.find("<img class=\"thumb\" src=\"zeta/response"), std::string::npos);
  EXPECT_NE(html.find("handjog scenario scenarios/zeta.yaml --out " + dir.string() + "</code>"),
            std::string::npos);
  // the earlier run apart, newest first, with dates; not counted in this run
  const std::size_t a = html.find("<tr id=\"earlier-alpha\""), d = html.find("<tr id=\"earlier-delta\"");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(d, std::string::npos);
  EXPECT_LT(earlier, d);
  EXPECT_LT(d, a);
  EXPECT_NE(html.find("2026-12-16T09:00:00Z", a), std::string::npos);
  EXPECT_EQ(html.find("<tr id=\"alpha\""), std::string::npos);
  EXPECT_EQ(html.find("half"), std::string::npos);
  EXPECT_TRUE(LoadReportedResult((dir / "half" / "report.json").string()).name.empty());
  EXPECT_TRUE(LoadReportedResult((dir / "missing.json").string()).name.empty());
  fs::remove_all(dir);
}

// A frame the report names as the failure frame is the thumbnail; without frames
// there is no thumbnail at all (never a plot).
TEST(SuiteIndex, ThumbnailIsTheFailureFrameElseTheFirstFrameNeverAPlot) {
  const fs::path dir = handjog::testing::TempDir("");
  WriteReport(dir, "failing", false, "r", "2026-12-17T10:00:00Z");
  ScenarioResult failing = LoadReportedResult((dir / "failing" / "report.json").string());
  failing.report["failure_frame"] = "frame_failure_1.250s.png";
  WriteReport(dir, "bare", true, "r", "2026-12-17T10:00:00Z");
  ScenarioResult bare = LoadReportedResult((dir / "bare" / "report.json").string());
  bare.report["frames"] = nlohmann::json::array();
  const std::string html = SuiteReportHtml({failing, bare}, {}, dir.string(), "r");
  EXPECT_NE(html.find("<img class=\"thumb\" src=\"failing/frame_failure_1.250s.png\""), std::string::npos);
  const std::size_t row = html.find("<tr id=\"bare\"");
  ASSERT_NE(row, std::string::npos);
  EXPECT_EQ(html.find("<img", row), std::string::npos);
  EXPECT_NE(html.find("no frame rendered", row), std::string::npos);
  fs::remove_all(dir);
}

// --clean removes the folders that hold a handjog report.json, and nothing else.
TEST(SuiteIndex, CleanRemovesOnlyHandjogReportFolders) {
  const fs::path dir = handjog::testing::TempDir("");
  WriteReport(dir, "old", true, "run-1", "2026-12-16T09:00:00Z");
  std::ofstream(dir / "old" / "series.csv") << "t\n";
  fs::create_directories(dir / "notes");
  std::ofstream(dir / "notes" / "todo.txt") << "keep me";
  fs::create_directories(dir / "other");
  std::ofstream(dir / "other" / "report.json") << "{\"tool\": \"someone else's\"}";
  std::ofstream(dir / "report.json") << "{\"scenario\": \"x\", \"passed\": true}";  // a file, not a folder
  EXPECT_EQ(CleanReports(dir.string()), 1);
  EXPECT_FALSE(fs::exists(dir / "old"));
  EXPECT_TRUE(fs::exists(dir / "notes" / "todo.txt"));
  EXPECT_TRUE(fs::exists(dir / "other" / "report.json"));
  EXPECT_TRUE(fs::exists(dir / "report.json"));
  EXPECT_EQ(CleanReports(dir.string()), 0);
  fs::remove_all(dir);
}

TEST(SuiteIndex, ShellQuoteLeavesPlainPathsAndQuotesTheRest) {
  EXPECT_EQ(ShellQuote("scenarios/wall_stop.yaml"), "scenarios/wall_stop.yaml");
  EXPECT_EQ(ShellQuote("my runs/out"), "'my runs/out'");
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(ShellQuote(""), "''");
}

}  // namespace
}  // namespace handjog::scenario
