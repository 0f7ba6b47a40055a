// handjog fuzz --traces N --seed S --out DIR [--jobs N] [--safety FILE] [--duration S]
//              [--shrink-runs N] [--keep]

#include <cstdio>
#include <string>

#include "app/commands.h"
#include "app/flags.h"
#include "app/progress.h"
#include "scenario/fuzz.h"

namespace handjog::app {

void AddFuzzCommand(CLI::App& app, Commands* out) {
  auto opts = std::make_shared<scenario::FuzzOptions>();
  CLI::App* sub = app.add_subcommand(
      "fuzz", "randomized property test of the safety layer: seeded random hand traces closed loop");
  sub->add_option("--traces", opts->traces, "number of random traces (default 100)")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--seed", opts->seed, "campaign seed (default 1)");
  sub->add_option("--out", opts->out_dir, "output directory: fuzz.json, failing runs (default out/fuzz)")
      ->check(kOutputDir);
  sub->add_option("--safety", opts->safety, "safety config (default models/cell_safety.yaml)");
  sub->add_option("--duration", opts->duration_s, "simulated seconds per trace (default 4)")
      ->check(InRange(1.5, 60.0));
  sub->add_option("--jobs", opts->jobs, "threads running traces, 0 = every core (default 1)")
      ->check(CLI::Range(0, 1024));
  sub->add_option("--shrink-runs", opts->shrink_runs,
                  "re-runs allowed to shrink each failing run, 0 = no shrinking (default 200)")
      ->check(CLI::Range(0, 100000));
  sub->add_flag("--keep", opts->keep_traces, "keep every generated run, not only the failing ones");
  out->push_back({sub, [opts]() {
                    // progress on a terminal only (app/progress.h)
                    Progress progress("runs", opts->traces);
                    if (progress.enabled()) {
                      opts->progress = [&progress](int done, int) { progress.Update(done); };
                      progress.Update(0);
                    }
                    const scenario::FuzzResult r = scenario::RunFuzz(*opts);
                    opts->progress = nullptr;
                    progress.Clear();
                    std::printf("fuzz: %d runs, seed %llu, %.1f s on %d threads\n", r.runs,
                                static_cast<unsigned long long>(opts->seed),
                                r.json.value("wall_time_s", 0.0), r.json.value("jobs", 1));
                    for (std::size_t k = 0; k < scenario::kFuzzViolationKinds.size(); ++k)
                      std::printf("  %-18s %ld\n", scenario::kFuzzViolationKinds[k], r.violations[k]);
                    if (r.errors) std::printf("  %-18s %d\n", "errors", r.errors);
                    // each failure and its shrunk replay, relative to the output directory
                    for (const auto& f : r.json["failures"])
                      std::printf("  run %d %s: %s%s\n", f.value("run", 0),
                                  f.value("kind", "").c_str(), f.value("detail", "").c_str(),
                                  f.contains("min_scenario")
                                      ? (" -> " + f.value("min_scenario", "")).c_str()
                                      : "");
                    std::printf("%s (%s/fuzz.json)\n", r.ok() ? "PASS" : "FAIL", opts->out_dir.c_str());
                    return r.ok() ? kExitOk : kExitFailed;
                  }});
}

}  // namespace handjog::app
