// handjog view SCENARIO [--speed X] [--width W --height H] [--snapshot PNG]
// Runs a scenario closed loop in real time (or X times faster) in a window with
// the overlay, the hands and a mouse-orbit camera; prints the verdict as
// `handjog scenario` does. Writes nothing unless --snapshot is given.

#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/flags.h"
#include "core/errors.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::app {
namespace {

struct ViewArgs {
  std::string file;
  double speed = 1.0;
  int width = 1024;
  int height = 768;
  std::string snapshot;
};

int RunView(const ViewArgs& a) {
  const scenario::ScenarioSpec spec = scenario::LoadScenario(a.file);
  scenario::RunOptions options;
  options.render = false;
  options.write = false;
  options.view = true;
  options.view_options.title = "handjog: " + spec.name;
  options.view_options.speed = a.speed;
  options.view_options.width = a.width;
  options.view_options.height = a.height;
  options.view_snapshot = a.snapshot;
  const scenario::ScenarioResult r = scenario::RunScenario(spec, options);
  std::printf("%s %s (%ld frames shown)\n", r.passed ? "PASS" : "FAIL", spec.name.c_str(),
              r.view_frames);
  for (const auto& e : r.expectations)
    std::printf("  %s %-36s %s\n", e.passed ? "ok  " : "FAIL", e.name.c_str(), e.detail.c_str());
  if (!a.snapshot.empty()) std::printf("  snapshot: %s\n", a.snapshot.c_str());
  // pacing only slows a run down: say so when the machine could not keep up
  const double sim_s = r.report["sim_time_s"].get<double>();
  const double wall_s = r.report["wall_time_s"].get<double>();
  if (wall_s > 0.0 && sim_s / wall_s < 0.8 * a.speed)
    std::printf("  note: ran at %.2fx, not the --speed %gx asked for: drawing the window is the "
                "limit here (a smaller --width/--height draws faster)\n",
                sim_s / wall_s, a.speed);
  return r.passed ? kExitOk : kExitFailed;
}

}  // namespace

void AddViewCommand(CLI::App& app, Commands* out) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* sub = app.add_subcommand("view", "run a scenario in real time in a window (GLFW)");
  sub->add_option("file", args->file, "scenario file (scenarios/*.yaml)")->required();
  sub->add_option("--speed", args->speed, "sim seconds per wall second (default 1)")
      ->check(InRange(0.01, 100.0));
  sub->add_option("--width", args->width, "window width in pixels")->check(CLI::Range(64, 8192));
  sub->add_option("--height", args->height, "window height in pixels")->check(CLI::Range(64, 8192));
  sub->add_option("--snapshot", args->snapshot, "write the last frame shown as PNG")->check(kOutputFile);
  out->push_back({sub, [args] { return RunView(*args); }});
}

}  // namespace handjog::app
