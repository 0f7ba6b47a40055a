#include "app/stop_signal.h"

#include <atomic>
#include <csignal>
#include <cstdlib>

namespace handjog::app {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void OnStopSignal(int) {
  if (g_stop.exchange(true)) std::_Exit(130);  // asked twice: no more waiting
}

}  // namespace

void InstallStopSignal() {
  g_stop.store(false);
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
}

bool StopRequested() { return g_stop.load(); }

}  // namespace handjog::app
