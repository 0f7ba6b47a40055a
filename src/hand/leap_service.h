#pragma once
// LeapService: a virtual Leap Motion WebSocket service. It serves a trace (scripted
// or recorded) as the v6 protocol on ws://127.0.0.1:PORT/v6.json to any number of
// clients: each client gets the version message first, then the frames as they fall
// due. The trace's clock starts when the first client connects (so a client started
// right after the service sees the trace from its first frame); later clients join
// the broadcast where it is. Every message is sent at its own timestamp, so the
// trace's rate is kept on the wall clock. Sockets live here in hand/; nothing of the
// control stack includes this header.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/types.h"

namespace handjog::hand {

// One message to serve: its text and when it falls due (ns after the first).
struct ServedMessage {
  TimeNs due = 0;
  std::string text;
};

// The messages of a trace file: a recording (.jsonl: its lines as they are, version
// and device-event lines left out) or a scripted trace expanded to Leap v6 JSON (the
// wire-only artefacts included). A message falls due at its timestamp minus the
// first one's; a line without a usable timestamp (a cut-off line) or one whose
// timestamp goes back falls due with the line before it. Throws InputError for an
// unreadable or invalid file or one with no message; a recording must load as a
// trace (ParseRecording: no binary bytes, no line over the message cap, a span of at
// most kMaxTraceDurationS, a frame).
std::vector<ServedMessage> LoadServedMessages(const std::string& path);

struct LeapServiceOptions {
  std::uint16_t port = 6437;  // 0: the OS chooses (see LeapService::port())
  bool loop = false;          // start over after the last message, ids and
                              // timestamps continuing to increase
  std::string service_version = "handjog-leap-serve";
};

class LeapService {
 public:
  // Binds 127.0.0.1:port now (throws InputError naming the port when it cannot).
  LeapService(std::vector<ServedMessage> messages, LeapServiceOptions options);
  ~LeapService();
  LeapService(const LeapService&) = delete;
  LeapService& operator=(const LeapService&) = delete;

  // The bound port.
  std::uint16_t port() const;

  // Serves until the last message was sent to every client (without loop) or
  // Stop(). Blocks; call it once, from any thread.
  void Run();
  // Makes Run return soon; callable from any thread (and signal-safe through a
  // std::atomic flag polled by Run every 20 ms).
  void Stop();

  long clients() const;        // clients accepted so far
  long messages_sent() const;  // frames broadcast (each counted once)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace handjog::hand
