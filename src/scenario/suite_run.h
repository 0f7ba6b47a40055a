#pragma once
// A suite of scenarios on several threads: `handjog scenario --jobs N`. The runs
// share one ScenarioResources per distinct cell, robot and safety config (read-only;
// each run makes its own mjData), render one at a time under one mutex
// (RunOptions::render_mutex), and give the same reports as one after the other:
// every run is the same deterministic function of its files, whatever thread runs it.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {

// What the caller hears while a suite runs, always on the calling thread.
struct SuiteCallbacks {
  // each result, in input order, as soon as it and every one before it are in
  std::function<void(std::size_t index, const ScenarioResult& result)> result;
  // after every run that ends (in any order): how many have ended so far
  std::function<void(std::size_t done)> progress;
};

// Runs `specs` with `options` (its resources and render_mutex are the suite's own)
// on min(jobs, specs.size()) threads; jobs 0 means every core. Returns the results
// in input order. A run that throws (bad input found late, a failed write) stops the
// suite: no new run starts, the ones running finish, the results before it are
// reported through `callbacks`, and its exception is rethrown. Throws InputError
// when a cell, URDF or safety file cannot be loaded, before anything runs.
std::vector<ScenarioResult> RunSuite(const std::vector<ScenarioSpec>& specs,
                                     const RunOptions& options, int jobs,
                                     const SuiteCallbacks& callbacks = {});

// The threads RunSuite uses for `jobs` (0: every core) and `runs` scenarios.
int SuiteThreads(int jobs, std::size_t runs);

// True when `name` matches the shell glob `pattern` (*, ?, [...]; fnmatch(3)).
bool GlobMatches(const std::string& pattern, const std::string& name);

}  // namespace handjog::scenario
