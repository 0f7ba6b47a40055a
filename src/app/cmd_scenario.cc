// handjog scenario FILE... [--out DIR] [--no-render] [--video]

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/flags.h"
#include "core/errors.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"
#include "scenario/suite_report.h"

namespace handjog::app {
namespace {

struct ScenarioArgs {
  std::vector<std::string> files;
  std::string out_dir = "out";
  bool no_render = false;
  bool video = false;
};

int RunScenarios(const ScenarioArgs& a) {
  namespace fs = std::filesystem;
  // load every file first: a bad one stops the run before anything is simulated
  std::vector<scenario::ScenarioSpec> specs;
  for (const auto& f : a.files) specs.push_back(scenario::LoadScenario(f));
  scenario::RunOptions options;
  options.out_dir = a.out_dir;
  options.render = !a.no_render;
  options.video = a.video;
  if (a.video && a.no_render) throw InputError("--video cannot be combined with --no-render");
  // the reports go somewhere writable, or nothing is simulated (exit 3)
  if (options.write) PrepareOutputDir(a.out_dir);
  int failed = 0;
  std::vector<scenario::ScenarioResult> results;
  for (const auto& spec : specs) {
    results.push_back(scenario::RunScenario(spec, options));
    const auto& r = results.back();
    std::printf("%s %s (%.1f s simulated in %.2f s)\n", r.passed ? "PASS" : "FAIL",
                spec.name.c_str(), r.report["sim_time_s"].get<double>(),
                r.report["wall_time_s"].get<double>());
    for (const auto& e : r.expectations)
      std::printf("  %s %-36s %s\n", e.passed ? "ok  " : "FAIL", e.name.c_str(), e.detail.c_str());
    std::printf("  report: %s\n", r.report_path.c_str());
    if (!r.video.empty()) std::printf("  video: %s\n", r.video.c_str());
    if (!r.frames.empty())
      std::printf("  frames: %s/ (%zu PNG)\n", fs::path(r.frames.front()).parent_path().c_str(),
                  r.frames.size());
    std::fflush(stdout);
    if (!r.passed) ++failed;
  }
  std::printf("%zu passed, %d failed\n", specs.size() - failed, failed);
  if (options.write)
    std::printf("suite report: %s\n", scenario::WriteSuiteReport(results, a.out_dir).c_str());
  return failed == 0 ? kExitOk : kExitFailed;
}

}  // namespace

void AddScenarioCommand(CLI::App& app, Commands* out) {
  auto args = std::make_shared<ScenarioArgs>();
  CLI::App* sub = app.add_subcommand("scenario", "run headless closed-loop scenarios");
  sub->add_option("files", args->files, "scenario files (scenarios/*.yaml)")->required();
  sub->add_option("--out", args->out_dir, "output directory for reports and frames (default out)")
      ->check(kOutputDir);
  sub->add_flag("--no-render", args->no_render, "skip rendering frames, plots and video");
  sub->add_flag("--video", args->video, "also write <out>/<name>/video.mp4 at 25 fps (ffmpeg)");
  out->push_back({sub, [args] { return RunScenarios(*args); }});
}

}  // namespace handjog::app
