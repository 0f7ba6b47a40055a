#pragma once
// LabcommPeer: one end of a LabComm link over TCP (Boost.Asio), either the server
// (listening, as the original lab PC did on port 9513) or the client. It sends one
// sample type and receives another; on every new connection it sends the version
// header and its declaration, and expects the peer's in the configured version.
//
// Everything after construction is non-blocking and allocation-free in steady
// state (Poll, Next, Send), so it can run inside a control cycle; WaitSample and
// WaitConnected block (bounded) for lockstep use. Link states: connecting (no peer
// yet, or retrying), connected, lost (the peer closed, went silent past the
// timeout, or sent bytes that are not the agreed LabComm; the connection is closed
// and a new one is awaited).

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "labcomm/codec.h"
#include "labcomm/types.h"

namespace handjog::backend {

enum class LinkState : std::uint8_t { kConnecting, kConnected, kLost };
const char* LinkStateName(LinkState s);

struct LinkEndpoint {
  bool listen = true;
  std::string host = "127.0.0.1";   // listen: the address to bind; connect: the server
  std::uint16_t port = 9513;        // listen: 0 lets the OS choose
};

// Parses "listen:PORT", "listen:HOST:PORT" or "connect:HOST:PORT". Throws
// InputError("<what>: ...") naming the bad part.
LinkEndpoint ParseLinkEndpoint(const std::string& text, const std::string& what);

struct PeerConfig {
  LinkEndpoint endpoint;
  labcomm::Version version = labcomm::Version::k2014;
  bool type_bindings = false;       // 2014: follow declarations with TYPE_BINDING
  labcomm::SampleDecl send;         // the sample this end sends
  labcomm::SampleDecl receive;      // the sample this end expects
  double timeout_s = 0.05;          // connected but no sample this long -> lost; 0: never
  double reconnect_s = 0.05;        // client: wait between connection attempts
};

class LabcommPeer {
 public:
  // Opens the listening socket (bind errors throw InputError) or prepares the
  // client. Configure-time.
  explicit LabcommPeer(const PeerConfig& config);
  ~LabcommPeer();
  LabcommPeer(const LabcommPeer&) = delete;
  LabcommPeer& operator=(const LabcommPeer&) = delete;

  // Non-blocking: accepts or connects, reads whatever arrived, detects loss.
  void Poll() noexcept;
  // The next received sample of the expected type, in order (nullptr: none yet).
  // Decoding errors close the connection (state kLost, reason()). Non-blocking.
  const labcomm::Value* Next() noexcept;
  // Encodes and sends one sample of the send type (shape of outgoing()). False
  // when not connected or the peer stopped reading. Non-blocking.
  bool Send(const labcomm::Value& value) noexcept;

  // Like Next(), but blocks up to timeout_s for the sample (nullptr: none came).
  const labcomm::Value* WaitNext(double timeout_s) noexcept;
  // Blocks until connected (declarations exchanged on our side) or timeout_s.
  bool WaitConnected(double timeout_s) noexcept;

  // Closes the current connection with a reason (state kLost).
  void Drop(const char* reason) noexcept;

  LinkState state() const { return state_; }
  // Why the last connection ended ("" while none ended).
  const char* reason() const { return reason_; }
  // The bound port (listen) or the server's port (connect).
  std::uint16_t port() const { return port_; }
  // Connections made so far and samples received on the current one.
  int connections() const { return connections_; }
  // Connections that were lost (the peer closed, went silent, sent bad bytes, or
  // Drop) after being established: 0 for a session the link never failed in.
  int losses() const { return losses_; }
  std::int64_t samples() const { return samples_; }
  // A zero value of the send type, to fill and pass to Send.
  labcomm::Value& outgoing() { return outgoing_; }
  const PeerConfig& config() const { return config_; }
  // Steady-clock time of the last received sample / of the loss.
  std::chrono::steady_clock::time_point last_sample_time() const { return last_sample_; }
  std::chrono::steady_clock::time_point lost_time() const { return lost_at_; }

 private:
  struct Io;
  void OnConnected() noexcept;
  void Fail(const char* fmt, const char* arg) noexcept;
  bool Flush() noexcept;
  void WaitFd(double timeout_s) noexcept;

  PeerConfig config_;
  std::unique_ptr<Io> io_;
  labcomm::Encoder encoder_;
  labcomm::StreamDecoder decoder_;
  labcomm::Value outgoing_;
  std::vector<std::uint8_t> out_;       // encoded bytes not yet written
  std::uint32_t send_index_ = labcomm::kFirstUserIndex;
  std::int64_t receive_index_ = -1;     // learnt from the peer's declaration
  LinkState state_ = LinkState::kConnecting;
  char reason_[200] = "";
  std::uint16_t port_ = 0;
  int connections_ = 0;
  int losses_ = 0;
  std::int64_t samples_ = 0;
  std::chrono::steady_clock::time_point last_sample_{};
  std::chrono::steady_clock::time_point lost_at_{};
  std::chrono::steady_clock::time_point next_attempt_{};
};

}  // namespace handjog::backend
