// The frames people look at: the status HUD leaves most of the scene visible, its
// safety field turns red when an expectation fails, a failing run gets a frame of
// its failure and a passing one does not, and every rendered run has a frame.

#include "scenario/frame_writer.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "backend/sim/sim_backend.h"
#include "core/errors.h"
#include "common/files.h"
#include "render/image.h"
#include "render/offscreen_renderer.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"
#include "teleop/menu_view.h"

namespace handjog::scenario {
namespace {

namespace fs = std::filesystem;
using handjog::testing::kRoot;

// the longest HUD a run shows: the menu with all eight fingers bound, a notice,
// a clutched joint-mode state and a failing expectation
stack::StepResult BusyStep() {
  stack::StepResult step{};
  step.mode = teleop::TeleopMode::kJoint;
  step.engaged = true;
  step.clutched = true;
  step.joint = 4;
  step.speed_scale = 0.35;
  step.softener = 0.8;
  step.gestures.tracking = true;
  return step;
}

TEST(StatusHud, SafetyFieldIsRedNamingTheFailureAndOtherwiseTheStacksStatus) {
  stack::StepResult step = BusyStep();
  step.status.worst = SafetyCode::kOk;
  const render::HudText ok = StatusHud("demo", SecondsToNs(1.5), step);
  ASSERT_FALSE(ok.strip.empty());
  EXPECT_EQ(ok.strip.back().text, "safety ok");
  EXPECT_EQ(ok.strip.back().tone, render::HudTone::kGood);
  EXPECT_EQ(ok.strip.front().text, "demo  1.500 s");

  step.status.worst = SafetyCode::kScaledForWall;
  const render::HudText scaled = StatusHud("demo", SecondsToNs(1.5), step);
  EXPECT_EQ(scaled.strip.back().text, "safety scaled_for_wall");
  EXPECT_EQ(scaled.strip.back().tone, render::HudTone::kCaution);

  const render::HudText failing = StatusHud("demo", SecondsToNs(1.5), step, "wall_stop");
  EXPECT_EQ(failing.strip.back().text, "FAIL wall_stop");
  EXPECT_EQ(failing.strip.back().tone, render::HudTone::kAlarm);
}

TEST(ClearanceView, TintRunsGreenAmberRedAcrossTheMargin) {
  const auto far = ClearanceView::TintFor(0.05, 0.03);
  const auto half = ClearanceView::TintFor(0.015, 0.03);
  const auto at = ClearanceView::TintFor(0.0, 0.03);
  const auto through = ClearanceView::TintFor(-0.009, 0.03);
  EXPECT_FLOAT_EQ(far[0], 0.15f);   // green
  EXPECT_FLOAT_EQ(far[1], 0.75f);
  EXPECT_FLOAT_EQ(half[0], 1.0f);   // amber
  EXPECT_FLOAT_EQ(half[1], 0.65f);
  EXPECT_FLOAT_EQ(at[0], 0.95f);    // red
  EXPECT_FLOAT_EQ(at[1], 0.08f);
  EXPECT_EQ(through, at);
  EXPECT_FLOAT_EQ(far[3], 1.0f);
}

// Pixels where two images of one size differ.
long DifferingPixels(const render::Image& a, const render::Image& b) {
  long n = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3)
    if (a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2]) ++n;
  return n;
}

TEST(StatusHud, CoversAtMostFortyPercentOfAStill) {
  // the lab cell at the demo's start pose, seen from the default camera at the
  // default still size, with the busiest HUD and without any
  const ScenarioSpec spec = LoadScenario(kRoot + "/scenarios/demo.yaml");
  auto sim = backend::SimBackend::Load(spec.cell);
  sim->Reset(spec.start_q, spec.start_gripper);
  render::OffscreenRenderer renderer(sim->model(), spec.render.width, spec.render.height);
  const render::CameraSpec cam = ScenarioCamera(spec, sim->model());
  stack::StepResult step = BusyStep();
  step.status.worst = SafetyCode::kHaltWall;
  render::HudText hud = StatusHud(spec.name, SecondsToNs(12.345), step, "wall_stop");
  for (int f = static_cast<int>(hud.menu.size()); f < teleop::kMenuFingers + 2; ++f)
    hud.menu.push_back("R pinky: Save the action as it is [on]");
  hud.notice = "action saved as pick_2026-01-01T00:00:00";
  render::Image plain, with_hud;
  renderer.Render(sim->model(), sim->mutable_data(), cam, render::HudText{}, &plain);
  renderer.Render(sim->model(), sim->mutable_data(), cam, hud, &with_hud);
  const double covered =
      static_cast<double>(DifferingPixels(plain, with_hud)) / (plain.width * plain.height);
  std::printf("HUD covers %.1f %% of a %dx%d still\n", 100.0 * covered, plain.width, plain.height);
  EXPECT_GT(covered, 0.01);  // it is drawn at all
  EXPECT_LE(covered, 0.40);
}

// Pixels of the top `rows` rows that are the alarm's red.
long RedPixelsInTopRows(const render::Image& img, int rows) {
  long n = 0;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.rgb.data() + (static_cast<std::size_t>(y) * img.width + x) * 3;
      if (p[0] > 170 && p[1] < 60 && p[2] < 60) ++n;
    }
  return n;
}

ScenarioResult RunRendered(const std::string& file, const fs::path& out) {
  RunOptions o;
  o.out_dir = out.string();
  return RunScenario(LoadScenario(kRoot + "/" + file), o);
}

TEST(FrameWriter, AFailingRunHasAFailureFrameWithTheSafetyFieldRed) {
  const fs::path out = handjog::testing::TempDir("");
  const ScenarioResult r = RunRendered("tests/fixtures/wall_stop_unguarded.yaml", out);
  ASSERT_FALSE(r.passed);
  ASSERT_FALSE(r.failure_frame.empty());
  EXPECT_TRUE(fs::exists(r.failure_frame));
  ASSERT_TRUE(r.first_failure_s.has_value());
  char name[64];
  std::snprintf(name, sizeof name, "failure_%08.3fs.png", *r.first_failure_s);
  EXPECT_EQ(fs::path(r.failure_frame).filename().string(), name);
  EXPECT_EQ(r.report["failure_frame"], name);
  // the fixture asks for no stills: it still has one, at the end
  ASSERT_EQ(r.frames.size(), 1u);
  std::snprintf(name, sizeof name, "frame_%08.3fs.png", r.report["sim_time_s"].get<double>());
  EXPECT_EQ(r.report["frames"][0], name);
  // the safety field is a red box in the strip along the top (at most 3 rows of
  // about 33 px)
  const render::Image img = render::ReadPng(r.failure_frame);
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 720);
  EXPECT_GT(RedPixelsInTopRows(img, 100), 1000);
}

TEST(FrameWriter, APassingRunHasNoFailureFrameAndNoRedInItsStrip) {
  const fs::path out = handjog::testing::TempDir("");
  const ScenarioResult r = RunRendered("scenarios/safety_wall_table.yaml", out);
  ASSERT_TRUE(r.passed);
  EXPECT_TRUE(r.failure_frame.empty());
  EXPECT_FALSE(r.report.contains("failure_frame"));
  ASSERT_EQ(r.frames.size(), 1u);
  for (const auto& e : fs::directory_iterator(out / r.name))
    EXPECT_NE(e.path().filename().string().rfind("failure_", 0), 0u) << e.path();
  EXPECT_EQ(RedPixelsInTopRows(render::ReadPng(r.frames[0]), 100), 0);
}

TEST(ScenarioCamera, UnknownCameraNamesFileLineAndTheCameras) {
  ScenarioSpec spec = LoadScenario(kRoot + "/scenarios/demo.yaml");
  spec.render.camera = "nowhere";
  spec.render.camera_line = 17;
  auto sim = backend::SimBackend::Load(spec.cell);
  try {
    ScenarioCamera(spec, sim->model());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("demo.yaml:17: render camera 'nowhere' is not in "), std::string::npos) << what;
    EXPECT_NE(what.find("(cameras: free, overview, top, side)"), std::string::npos) << what;
  }
  spec.render.camera = "top";
  EXPECT_EQ(ScenarioCamera(spec, sim->model()).fixed_camera, "top");
}

}  // namespace
}  // namespace handjog::scenario
