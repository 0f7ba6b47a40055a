#pragma once
// Progress of long work on a terminal: one line on stderr, rewritten in place,
// "scenarios 12/60  elapsed 0:41  left ~2:44". Only when stderr is a terminal
// (isatty): piped, redirected, under CTest or CI it writes nothing at all, so
// their output is what it was. Not real-time safe (formats, writes).

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace handjog::app {

class Progress {
 public:
  // `total` steps of work called `what` ("scenarios", "runs"). `enabled`: whether
  // to draw; by default, whether stderr is a terminal.
  Progress(std::string what, long total, bool enabled = StderrIsTerminal(),
           std::FILE* out = stderr);
  ~Progress();  // erases the line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `done` steps are finished; redraws the line. Thread-safe.
  void Update(long done);
  // Erases the line (before writing something else to the terminal); the next
  // Update draws it again. Thread-safe.
  void Clear();
  bool enabled() const { return enabled_; }

  // The line for `done` of `total` after `elapsed_s` seconds (for tests): the time
  // left is estimated from the mean time per step so far.
  static std::string Line(const std::string& what, long done, long total, double elapsed_s);
  static bool StderrIsTerminal();

 private:
  std::string what_;
  long total_;
  bool enabled_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  bool drawn_ = false;
};

}  // namespace handjog::app
