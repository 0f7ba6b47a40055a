// The handjog command line: one executable, subcommands. Exit codes: 0 success,
// 1 a failed expectation, 2 bad input (one line naming file, line and problem),
// 3 the environment failed (a disk write, the OpenGL context).

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/errors.h"
#include "hand/leap_json.h"
#include "hand/trace.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace {

namespace fs = std::filesystem;
using handjog::InputError;

constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 3;

int RunScenarios(const std::vector<std::string>& files, const std::string& out_dir,
                 bool render) {
  // load every file first: a bad one stops the run before anything is simulated
  std::vector<handjog::scenario::ScenarioSpec> specs;
  for (const auto& f : files) specs.push_back(handjog::scenario::LoadScenario(f));
  handjog::scenario::RunOptions options;
  options.out_dir = out_dir;
  options.render = render;
  int failed = 0;
  for (const auto& spec : specs) {
    const auto r = handjog::scenario::RunScenario(spec, options);
    std::printf("%s %s (%.1f s simulated in %.2f s)\n", r.passed ? "PASS" : "FAIL",
                spec.name.c_str(), r.report["sim_time_s"].get<double>(),
                r.report["wall_time_s"].get<double>());
    for (const auto& e : r.expectations)
      std::printf("  %s %-32s %s\n", e.passed ? "ok  " : "FAIL", e.name.c_str(), e.detail.c_str());
    std::printf("  report: %s\n", r.report_path.c_str());
    if (!r.frames.empty())
      std::printf("  frames: %s (%zu)\n", fs::path(r.frames.front()).parent_path().c_str(),
                  r.frames.size());
    if (!r.passed) ++failed;
  }
  std::printf("%zu passed, %d failed\n", specs.size() - failed, failed);
  return failed == 0 ? 0 : kExitFailed;
}

int TraceExpand(const std::string& file, const std::string& out, double rate) {
  const handjog::hand::Trace trace = handjog::hand::LoadTraceFile(file, rate);
  const std::string tmp = out + ".tmp";
  {
    std::ofstream o(tmp);
    if (!o) throw InputError(out, 0, "cannot write the output file");
    handjog::hand::WriteTraceJsonl(trace, o);
    if (!o) throw InputError(out, 0, "cannot write the output file");
  }
  fs::rename(tmp, out);
  std::printf("%zu frames at %.1f Hz (%.3f s) -> %s\n", trace.frames.size(), trace.rate_hz,
              trace.duration_s, out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"handjog: touch-free teleoperation of an ABB IRB 140, digital twin and test bench"};
  app.require_subcommand(1);

  std::vector<std::string> scenario_files;
  std::string out_dir = "out";
  bool no_render = false;
  auto* scenario = app.add_subcommand("scenario", "run headless closed-loop scenarios");
  scenario->add_option("files", scenario_files, "scenario files (scenarios/*.yaml)")->required();
  scenario->add_option("--out", out_dir, "output directory for reports and frames");
  scenario->add_flag("--no-render", no_render, "skip rendering frames");

  auto* trace = app.add_subcommand("trace", "work with hand traces");
  trace->require_subcommand(1);
  std::string trace_file, trace_out;
  double rate = 0.0;
  auto* expand = trace->add_subcommand("expand", "expand a scripted trace to Leap v6 JSON Lines");
  expand->add_option("file", trace_file, "trace file (traces/*.yaml)")->required();
  expand->add_option("-o,--output", trace_out, "output .jsonl file")->required();
  expand->add_option("--rate", rate, "frame rate in Hz (default: the trace's own)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "handjog: %s (see handjog --help)\n", e.what());
    return kExitBadInput;
  }

  try {
    if (*scenario) return RunScenarios(scenario_files, out_dir, !no_render);
    if (*expand) return TraceExpand(trace_file, trace_out, rate);
  } catch (const InputError& e) {
    std::fprintf(stderr, "handjog: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    // not the user's input: the environment (disk, OpenGL) failed us
    std::fprintf(stderr, "handjog: error: %s\n", e.what());
    return kExitInternal;
  }
  return 0;
}
