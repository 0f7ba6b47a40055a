// handjog leap-serve FILE [--port 6437] [--loop]: a virtual Leap Motion service
// serving a trace (yaml or jsonl) as the v6 WebSocket protocol on 127.0.0.1.

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "app/commands.h"
#include "app/flags.h"
#include "app/stop_signal.h"
#include "hand/leap_service.h"

namespace handjog::app {
namespace {

struct ServeArgs {
  std::string file;
  int port = 6437;
  bool loop = false;
};

int Serve(const ServeArgs& a) {
  std::vector<hand::ServedMessage> messages = hand::LoadServedMessages(a.file);
  const std::size_t n = messages.size();
  const double span_s = NsToSeconds(messages.back().due);
  hand::LeapServiceOptions options;
  options.port = static_cast<std::uint16_t>(a.port);
  options.loop = a.loop;
  hand::LeapService service(std::move(messages), options);

  // the port first, on a line of its own: scripts and tests read it (--port 0)
  std::printf("serving %s (%zu messages, %.3f s%s) on ws://127.0.0.1:%u/v6.json\n",
              a.file.c_str(), n, span_s, a.loop ? ", looping" : "", service.port());
  std::fflush(stdout);
  InstallStopSignal();
  std::atomic<bool> done{false};
  std::thread watch([&service, &done] {
    // Ctrl-C reaches the service through its own flag
    while (!StopRequested() && !done.load())
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    service.Stop();
  });
  service.Run();
  done.store(true);
  watch.join();
  const bool interrupted = StopRequested();
  const long frames = service.messages_sent();
  const long clients = service.clients();
  std::printf("served %ld %s to %ld %s%s\n", frames, frames == 1 ? "frame" : "frames", clients,
              clients == 1 ? "client" : "clients", interrupted ? " (stopped)" : "");
  return kExitOk;
}

}  // namespace

void AddLeapServeCommand(CLI::App& app, Commands* out) {
  CLI::App* cmd = app.add_subcommand(
      "leap-serve", "serve a trace as a virtual Leap Motion service (v6 WebSocket protocol)");
  auto args = std::make_shared<ServeArgs>();
  cmd->add_option("file", args->file, "trace to serve: traces/*.yaml or a .jsonl recording")
      ->required();
  cmd->add_option("--port", args->port, "TCP port on 127.0.0.1 (0: the OS chooses)")
      ->check(CLI::Range(0, 65535));
  cmd->add_flag("--loop", args->loop, "start over after the last frame");
  out->push_back({cmd, [args] { return Serve(*args); }});
}

}  // namespace handjog::app
