// handjog bench [--json FILE] [--cycles N] [--quick] [--only PART]: runs handjog-bench, the
// benchmark binary built beside this one (kept separate so handjog never links
// Google Benchmark or Orocos KDL). The bench is optional: without those two at
// configure time it is not built, and `handjog bench` says so (exit 3).

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/data_paths.h"

namespace handjog::app {
namespace {

struct BenchArgs {
  std::vector<std::string> rest;
};

int RunBench(const BenchArgs& a) {
  const std::filesystem::path dir = ExecutableDir();
  if (dir.empty()) throw std::runtime_error("cannot find the handjog binary's folder");
  const std::string bench = (dir / "handjog-bench").string();
  if (!std::filesystem::exists(bench)) {
    std::fprintf(stderr,
                 "handjog: bench: not built (no %s; it needs Google Benchmark and Orocos KDL "
                 "when CMake configures)\n",
                 bench.c_str());
    return kExitInternal;
  }
  // hand over the process: handjog-bench's output and exit code are the command's
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(bench.c_str()));
  for (const auto& s : a.rest) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  execv(bench.c_str(), argv.data());
  throw std::runtime_error("cannot run " + bench);
}

}  // namespace

void AddBenchCommand(CLI::App& app, Commands* out) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand("bench", "run the benchmark suite (table + --json FILE)");
  sub->allow_extras();
  sub->prefix_command();
  out->push_back({sub, [args, sub] {
                    args->rest = sub->remaining();
                    return RunBench(*args);
                  }});
}

}  // namespace handjog::app
