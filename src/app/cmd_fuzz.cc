// handjog fuzz --traces N --seed S --out DIR [--safety FILE] [--duration S] [--keep]

#include <cstdio>
#include <string>

#include "app/commands.h"
#include "scenario/fuzz.h"

namespace handjog::app {

void AddFuzzCommand(CLI::App& app, Commands* out) {
  auto opts = std::make_shared<scenario::FuzzOptions>();
  CLI::App* sub = app.add_subcommand(
      "fuzz", "randomized property test of the safety layer: seeded random hand traces closed loop");
  sub->add_option("--traces", opts->traces, "number of random traces (default 100)")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--seed", opts->seed, "campaign seed (default 1)");
  sub->add_option("--out", opts->out_dir, "output directory: fuzz.json, failing runs (default out/fuzz)");
  sub->add_option("--safety", opts->safety, "safety config (default models/cell_safety.yaml)");
  sub->add_option("--duration", opts->duration_s, "simulated seconds per trace (default 4)")
      ->check(CLI::Range(0.6, 60.0));
  sub->add_flag("--keep", opts->keep_traces, "keep every generated run, not only the failing ones");
  out->push_back({sub, [opts]() {
                    const scenario::FuzzResult r = scenario::RunFuzz(*opts);
                    std::printf("fuzz: %d runs, seed %llu, %.1f s\n", r.runs,
                                static_cast<unsigned long long>(opts->seed),
                                r.json.value("wall_time_s", 0.0));
                    for (std::size_t k = 0; k < scenario::kFuzzViolationKinds.size(); ++k)
                      std::printf("  %-18s %ld\n", scenario::kFuzzViolationKinds[k], r.violations[k]);
                    if (r.errors) std::printf("  %-18s %d\n", "errors", r.errors);
                    std::printf("%s (%s/fuzz.json)\n", r.ok() ? "PASS" : "FAIL", opts->out_dir.c_str());
                    return r.ok() ? kExitOk : kExitFailed;
                  }});
}

}  // namespace handjog::app
