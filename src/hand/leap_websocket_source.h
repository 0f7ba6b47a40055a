#pragma once
// LeapWebSocketSource: the live hand input. A thread of its own connects to a Leap
// Motion / Ultraleap WebSocket service (ws://HOST:PORT/v6.json), reads the version
// message, asks for frames in the background ({"background": true}, {"focused":
// true}, {"enableGestures": false}), parses every frame (LeapFrameParser: bad frames
// are dropped and counted by reason) and publishes the newest through a lock-free
// latest-value mailbox. When the connection fails or ends it reconnects with an
// exponential backoff. The control cycle only calls Poll, which never waits, locks
// or allocates. Sockets live here in hand/; nothing of the control stack includes
// this header.
//
// Clock: frames are stamped on the caller's clock, nanoseconds since `origin` (a
// steady_clock instant): at the first frame of each connection the sensor clock is
// pinned to the receive time, later frames keep the sensor's own spacing, and
// timestamps stay strictly increasing across reconnections.

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "core/stale_input.h"
#include "hand/hand_source.h"
#include "hand/leap_frame_parser.h"

namespace handjog::hand {

struct LeapEndpoint {
  std::string host = "127.0.0.1";
  std::uint16_t port = 6437;
  std::string path = "/v6.json";
};

// Parses "ws://HOST:PORT/PATH" (PORT and PATH optional, defaults above) or
// "HOST[:PORT]". Throws InputError naming the text when it is not one.
LeapEndpoint ParseLeapEndpoint(const std::string& text);

struct LeapSourceOptions {
  LeapEndpoint endpoint;
  std::chrono::steady_clock::time_point origin = std::chrono::steady_clock::now();
  // no frame for longer than this: stale. A run passes the stack's one
  // stale-input limit (StackConfig::watchdog.stale_input_s)
  TimeNs stale_after_ns = SecondsToNs(kDefaultStaleInputS);
  double backoff_initial_s = 0.05;            // first retry delay, doubling ...
  double backoff_max_s = 1.0;                 // ... up to this
  double connect_timeout_s = 2.0;             // connect + handshake
  double idle_timeout_s = 1.0;                // a silent connection is dropped
  // Called on the reader thread with every message as received (recorders). May
  // allocate; must not block for long.
  std::function<void(std::string_view message)> on_message;
};

// Why the last connection attempt or session ended. Two kinds are the peer's bytes
// (bad input), the rest are the environment (nothing listens, it went quiet, it
// closed).
enum class LeapFailure : std::uint8_t {
  kNone = 0,     // nothing went wrong yet
  kUnreachable,  // no TCP connection: the name does not resolve, refused, timed out
  kHandshake,    // connected, but the answer is not a WebSocket upgrade: an HTTP
                 // status other than 101, not HTTP, a wrong Sec-WebSocket-Accept
  kProtocol,     // a frame that breaks RFC 6455 or the Leap JSON service: masked,
                 // RSV bits, a reserved opcode, over kMaxLeapMessageBytes, binary,
                 // text that is not UTF-8
  kSilent,       // no answer to the upgrade, or no message, within the timeout
  kClosed,       // the service sent a close frame or the connection ended
};

// "none", "unreachable", "handshake", "protocol", "silent", "closed" (stable).
const char* LeapFailureName(LeapFailure failure);

// Whether a failure is the peer's bytes (exit 2) rather than the environment (3).
inline bool IsBadInput(LeapFailure failure) {
  return failure == LeapFailure::kHandshake || failure == LeapFailure::kProtocol;
}

// The reason the last attempt or session stopped, in one line naming the peer
// ("cannot connect to 127.0.0.1:1: connection refused", "the service at
// 127.0.0.1:6437 sent a masked frame ..."). Empty text with kNone.
struct LeapError {
  LeapFailure failure = LeapFailure::kNone;
  std::string text;
};

// Counters, read from any thread.
struct LeapSourceStats {
  long frames = 0;            // accepted frames
  long messages = 0;          // every message received
  long connects = 0;          // successful connections (the first one included)
  long failed_attempts = 0;   // connection attempts that failed
  bool connected = false;
  bool reached = false;       // a TCP connection was ever made (see ever_reached())
  LeapFailure failure = LeapFailure::kNone;  // the last one (see last_error())
  int version = 0;            // the service's protocol version (0: not seen)
  std::array<long, kNumLeapDrops> drops{};  // by reason
};

class LeapWebSocketSource final : public HandSource {
 public:
  // Starts the reader thread; never throws for an unreachable service (it keeps
  // retrying). Not real-time.
  explicit LeapWebSocketSource(LeapSourceOptions options);
  // Stops the thread and closes the connection. Not real-time.
  ~LeapWebSocketSource() override;
  LeapWebSocketSource(const LeapWebSocketSource&) = delete;
  LeapWebSocketSource& operator=(const LeapWebSocketSource&) = delete;

  // The newest frame received since the last Poll that returned one. `now` is not
  // needed (frames are stamped at or before their arrival). Real-time safe.
  bool Poll(TimeNs now, HandFrame* out) noexcept override;

  // Whether no frame arrived for stale_after_ns, as of `now` (ns since origin), or
  // none arrived yet. Real-time safe.
  bool StaleAt(TimeNs now) const noexcept;
  // Same, as of the steady clock's present.
  bool stale() const noexcept;
  // Receive time (ns since origin) of the newest frame, -1 before the first.
  TimeNs last_frame_at() const noexcept { return last_frame_ns_.load(std::memory_order_acquire); }

  LeapSourceStats stats() const;

  // Why the last connection attempt or session stopped (kNone while the first
  // attempt runs and as long as none failed). Set on the reader thread; a copy,
  // taken under a lock: not real-time.
  LeapError last_error() const;
  // Whether a TCP connection to the service was ever made. False after attempts
  // have failed means the Leap was never reachable (nothing listens there, the
  // name does not resolve): the environment, not the input. Real-time safe.
  bool ever_reached() const noexcept;
  // How many attempts have ended (failed or a session that stopped): a caller
  // waits for the first to read last_error() of a completed attempt. Real-time safe.
  long attempts_ended() const noexcept;
  const LeapSourceOptions& options() const { return options_; }

 private:
  struct Impl;
  LeapSourceOptions options_;
  std::atomic<TimeNs> last_frame_ns_{-1};
  std::unique_ptr<Impl> impl_;
};

}  // namespace handjog::hand
