#include "scenario/suite_run.h"

#include <fnmatch.h>

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <tuple>

#include "scenario/scenario_resources.h"

namespace handjog::scenario {

int SuiteThreads(int jobs, std::size_t runs) {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int want = jobs > 0 ? jobs : cores;
  return static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(want, runs)));
}

bool GlobMatches(const std::string& pattern, const std::string& name) {
  return ::fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

std::vector<ScenarioResult> RunSuite(const std::vector<ScenarioSpec>& specs,
                                     const RunOptions& options, int jobs,
                                     const SuiteCallbacks& callbacks) {
  const std::size_t n = specs.size();
  // one set of resources per distinct cell, robot and safety config, loaded here
  // so that a bad model stops the suite before anything runs; a scenario whose
  // physics_dt_s differs from its cell's timestep loads its own (a shared model is
  // read-only)
  using Key = std::tuple<std::string, std::string, std::string>;
  std::map<Key, std::unique_ptr<ScenarioResources>> loaded;
  std::vector<const ScenarioResources*> resources(n, nullptr);
  for (std::size_t i = 0; i < n; ++i) {
    const ScenarioSpec& s = specs[i];
    std::unique_ptr<ScenarioResources>& r = loaded[Key{s.cell, s.robot, s.safety}];
    if (!r) r = std::make_unique<ScenarioResources>(s.cell, s.robot, s.safety);
    if (s.physics_dt_s > 0.0 && s.physics_dt_s != r->model()->opt.timestep) continue;
    resources[i] = r.get();
  }

  // the runs, each result landing by index; the calling thread waits and reports
  std::mutex render_mutex;
  std::mutex m;
  std::condition_variable changed;
  std::vector<ScenarioResult> results(n);
  std::vector<std::exception_ptr> errors(n);
  std::vector<bool> ended(n, false);
  std::size_t next = 0, done = 0;
  bool stop = false;
  const auto work = [&] {
    for (;;) {
      std::size_t i;
      {
        const std::lock_guard<std::mutex> lock(m);
        if (stop || next >= n) return;
        i = next++;
      }
      RunOptions o = options;
      o.resources = resources[i];
      o.render_mutex = &render_mutex;
      ScenarioResult r;
      std::exception_ptr error;
      try {
        r = RunScenario(specs[i], o);
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(m);
      results[i] = std::move(r);
      errors[i] = error;
      if (error) stop = true;
      ended[i] = true;
      ++done;
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  const int threads = SuiteThreads(jobs, n);
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);

  // report in input order, up to the first run that threw; once one threw, wait
  // for the runs already going, then stop
  std::size_t reported = 0, heard = 0;
  std::exception_ptr first_error;
  {
    std::unique_lock<std::mutex> lock(m);
    for (;;) {
      // a run ended, or every run started has ended and no more will start
      const auto all_ended = [&] { return done == next && (stop || next == n); };
      changed.wait(lock, [&] { return done > heard || all_ended(); });
      const std::size_t now_done = done;
      std::vector<std::size_t> ready;
      while (reported < n && ended[reported] && !first_error) {
        if (errors[reported]) first_error = errors[reported];
        else ready.push_back(reported);
        ++reported;
      }
      const bool finished = all_ended();
      // the callbacks run without the lock: the workers go on meanwhile
      lock.unlock();
      if (now_done > heard && callbacks.progress) callbacks.progress(now_done);
      heard = now_done;
      for (std::size_t i : ready)
        if (callbacks.result) callbacks.result(i, results[i]);
      lock.lock();
      if (finished) break;
    }
  }
  for (std::thread& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
  return results;
}

}  // namespace handjog::scenario
