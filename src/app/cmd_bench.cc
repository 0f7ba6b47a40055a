// handjog bench [--json FILE] [--cycles N] [--quick] [--only PART]: runs handjog-bench, the
// benchmark binary built beside this one (kept separate so handjog never links
// Google Benchmark or Orocos KDL).

#include <unistd.h>

#include <climits>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/errors.h"

namespace handjog::app {
namespace {

struct BenchArgs {
  std::vector<std::string> rest;
};

int RunBench(const BenchArgs& a) {
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n <= 0) throw std::runtime_error("cannot find the handjog binary's folder");
  self[n] = '\0';
  const std::string bench = (std::filesystem::path(self).parent_path() / "handjog-bench").string();
  if (!std::filesystem::exists(bench))
    throw std::runtime_error(bench + " is missing: build the handjog-bench target");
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
