#pragma once
// UdpSocket: one non-blocking IPv4 UDP socket for EGM, where a datagram is one
// protobuf message. The PC side binds (EGM's UdpUc device sends to the PC's port)
// and answers the peer it was told to (SetPeer: the robot it pinned; Receive reports
// every datagram's sender and never changes the peer). The robot side connects to
// the PC's address, and the kernel then delivers only datagrams from that address.
//
// Configure-time calls (construction) may throw; everything else is non-blocking,
// allocation-free and noexcept, so it can run in a control cycle. A datagram larger
// than the caller's buffer is reported as truncated, never silently cut.

#include <cstddef>
#include <cstdint>
#include <string>

#include <netinet/in.h>

namespace handjog::egm {

// The port EGM examples and abb_libegm use for the first robot.
inline constexpr std::uint16_t kDefaultEgmPort = 6510;
// Large enough for any EgmRobot/EgmSensor the protocol defines (a few hundred
// bytes) and for a hostile 64 KiB datagram, which must be seen whole to be refused.
inline constexpr std::size_t kMaxDatagram = 65536;

struct UdpAddress {
  std::string host = "127.0.0.1";
  std::uint16_t port = kDefaultEgmPort;
};

// "PORT", "HOST:PORT" (HOST a dotted IPv4 address or "localhost"). Throws
// InputError("<what>: ...") naming the bad part. An empty text gives the default.
UdpAddress ParseUdpAddress(const std::string& text, const std::string& what);
// "HOST" or "HOST:PORT": a peer's host, its port 0 when not given (any port).
// Throws InputError("<what>: ...") as ParseUdpAddress.
UdpAddress ParseUdpHost(const std::string& text, const std::string& what);

// An IPv4 address and port as the kernel reports a sender, in host byte order:
// cheap to copy and compare in a control cycle (no string).
struct UdpEndpoint {
  std::uint32_t ip = 0;
  std::uint16_t port = 0;
  friend bool operator==(const UdpEndpoint& a, const UdpEndpoint& b) noexcept {
    return a.ip == b.ip && a.port == b.port;
  }
  friend bool operator!=(const UdpEndpoint& a, const UdpEndpoint& b) noexcept { return !(a == b); }
};
// `a` resolved (InputError("<what>: ...") for a host that is not an IPv4 address).
UdpEndpoint ResolveUdpEndpoint(const UdpAddress& a, const std::string& what);
// "a.b.c.d:port" (for logs). Allocates.
std::string UdpEndpointText(const UdpEndpoint& e);

enum class ReceiveResult : std::uint8_t {
  kNone,       // nothing waiting
  kDatagram,   // one datagram in the buffer, `size` bytes
  kTruncated,  // a datagram larger than the buffer arrived (dropped whole)
  kError,      // the socket reported an error (e.g. ICMP port unreachable)
};

class UdpSocket {
 public:
  // Binds to `local` (port 0: the OS chooses; see port()). Throws
  // EnvironmentError("udp <host>:<port>: <why>") when it cannot.
  static UdpSocket Bind(const UdpAddress& local);
  // An unbound socket whose datagrams go to `remote` (resolved now; InputError for a
  // host that is not an IPv4 address, EnvironmentError when no socket can be made).
  static UdpSocket Connect(const UdpAddress& remote);

  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  // Receives one datagram into buf (capacity bytes) if one is waiting; *from (when
  // not null) is its sender, for kDatagram and kTruncated. The peer stays as it was.
  ReceiveResult Receive(std::uint8_t* buf, std::size_t capacity, std::size_t* size,
                        UdpEndpoint* from = nullptr) noexcept;
  // Blocks up to timeout_s for a datagram to be waiting. True when one is.
  bool WaitReadable(double timeout_s) noexcept;
  // Sends one datagram to the peer (SetPeer's, or the remote when connected).
  // False when there is nobody to send to yet or the kernel refused it.
  bool Send(const std::uint8_t* data, std::size_t size) noexcept;
  // Where Send() goes from now on (a bound socket: the peer it answers).
  void SetPeer(const UdpEndpoint& peer) noexcept;
  // Sends to an explicit address (tests: hostile datagrams from a third socket).
  bool SendTo(const UdpAddress& to, const std::uint8_t* data, std::size_t size) noexcept;

  // The local port (after Bind, the one the OS chose for port 0).
  std::uint16_t port() const noexcept;
  // True once there is somewhere to Send() to.
  bool has_peer() const noexcept { return has_peer_; }
  // The peer (zero before any).
  UdpEndpoint peer() const noexcept;
  // The peer as "a.b.c.d:port" (for logs), "" before any.
  std::string peer_text() const;

 private:
  explicit UdpSocket(int fd) noexcept : fd_(fd) {}
  int fd_ = -1;
  sockaddr_in peer_{};
  bool has_peer_ = false;
};

}  // namespace handjog::egm
