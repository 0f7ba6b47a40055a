#include "app/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace handjog::app {
namespace {

// seconds as m:ss, or h:mm:ss from an hour on
std::string Clock(double s) {
  const long t = std::lround(std::max(0.0, s));
  char b[32];
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%ld:%02ld", t / 60, t % 60);
  return b;
}

}  // namespace

bool Progress::StderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::string what, long total, bool enabled, std::FILE* out)
    : what_(std::move(what)),
      total_(total),
      enabled_(enabled && total > 0),
      out_(out),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { Clear(); }

std::string Progress::Line(const std::string& what, long done, long total, double elapsed_s) {
  std::string line = what + " " + std::to_string(done) + "/" + std::to_string(total) +
                     "  elapsed " + Clock(elapsed_s);
  if (done > 0 && done < total)
    line += "  left ~" + Clock(elapsed_s / static_cast<double>(done) * static_cast<double>(total - done));
  return line;
}

void Progress::Update(long done) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::lock_guard<std::mutex> lock(mutex_);
  // back to the line's start, the new text, the rest of the old one erased
  std::fprintf(out_, "\r%s\033[K", Line(what_, done, total_, elapsed).c_str());
  std::fflush(out_);
  drawn_ = true;
}

void Progress::Clear() {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!drawn_) return;
  std::fprintf(out_, "\r\033[K");
  std::fflush(out_);
  drawn_ = false;
}

}  // namespace handjog::app
