#include "egm/udp_socket.h"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <charconv>
#include <utility>

#include "core/errors.h"

namespace handjog::egm {
namespace {

in_addr ParseHost(const std::string& host, const std::string& what) {
  in_addr a{};
  const std::string h = host == "localhost" ? "127.0.0.1" : host;
  if (inet_pton(AF_INET, h.c_str(), &a) != 1) {
    throw InputError(what + ": '" + host + "' is not an IPv4 address (a.b.c.d or localhost)");
  }
  return a;
}

sockaddr_in ToSockaddr(const UdpAddress& a, const std::string& what) {
  sockaddr_in s{};
  s.sin_family = AF_INET;
  s.sin_addr = ParseHost(a.host, what);
  s.sin_port = htons(a.port);
  return s;
}

int MakeSocket(const std::string& what) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw EnvironmentError(what + ": cannot make a UDP socket: " + std::strerror(errno));
  return fd;
}

}  // namespace

UdpAddress ParseUdpAddress(const std::string& text, const std::string& what) {
  UdpAddress a;
  if (text.empty()) return a;
  std::string port_text = text;
  const auto colon = text.rfind(':');
  if (colon != std::string::npos) {
    a.host = text.substr(0, colon);
    port_text = text.substr(colon + 1);
    if (a.host.empty()) throw InputError(what + ": '" + text + "' has an empty host before ':'");
    ParseHost(a.host, what);
  }
  unsigned port = 0;
  const char* b = port_text.data();
  const char* e = b + port_text.size();
  const auto r = std::from_chars(b, e, port);
  if (port_text.empty() || r.ec != std::errc() || r.ptr != e || port > 65535) {
    throw InputError(what + ": '" + port_text + "' is not a port (0..65535)");
  }
  a.port = static_cast<std::uint16_t>(port);
  return a;
}

UdpAddress ParseUdpHost(const std::string& text, const std::string& what) {
  // a bare host has no ':' (a bare number is a host here, and not an IPv4 one)
  if (text.find(':') != std::string::npos) return ParseUdpAddress(text, what);
  if (text.empty()) throw InputError(what + ": needs a host (HOST or HOST:PORT)");
  ParseHost(text, what);
  return UdpAddress{text, 0};
}

UdpEndpoint ResolveUdpEndpoint(const UdpAddress& a, const std::string& what) {
  return UdpEndpoint{ntohl(ParseHost(a.host, what).s_addr), a.port};
}

std::string UdpEndpointText(const UdpEndpoint& e) {
  in_addr a{};
  a.s_addr = htonl(e.ip);
  char ip[INET_ADDRSTRLEN] = "";
  inet_ntop(AF_INET, &a, ip, sizeof ip);
  return std::string(ip) + ":" + std::to_string(e.port);
}

UdpSocket UdpSocket::Bind(const UdpAddress& local) {
  const std::string what = "udp " + local.host + ":" + std::to_string(local.port);
  const sockaddr_in s = ToSockaddr(local, what);
  UdpSocket sock(MakeSocket(what));
  if (::bind(sock.fd_, reinterpret_cast<const sockaddr*>(&s), sizeof s) != 0) {
    throw EnvironmentError(what + ": cannot bind: " + std::strerror(errno));
  }
  return sock;
}

UdpSocket UdpSocket::Connect(const UdpAddress& remote) {
  const std::string what = "udp " + remote.host + ":" + std::to_string(remote.port);
  const sockaddr_in s = ToSockaddr(remote, what);
  UdpSocket sock(MakeSocket(what));
  // connect() on UDP only fixes the destination; it also makes the kernel report
  // ICMP port-unreachable as an error on the next call, which Receive() passes on
  if (::connect(sock.fd_, reinterpret_cast<const sockaddr*>(&s), sizeof s) != 0) {
    throw EnvironmentError(what + ": cannot connect: " + std::strerror(errno));
  }
  sock.peer_ = s;
  sock.has_peer_ = true;
  return sock;
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), peer_(other.peer_), has_peer_(other.has_peer_) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    peer_ = other.peer_;
    has_peer_ = other.has_peer_;
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

ReceiveResult UdpSocket::Receive(std::uint8_t* buf, std::size_t capacity, std::size_t* size,
                                 UdpEndpoint* from_out) noexcept {
  *size = 0;
  sockaddr_in from{};
  socklen_t from_len = sizeof from;
  // MSG_TRUNC: the return value is the datagram's real length, so an oversized one
  // is recognised (and dropped whole) instead of being parsed as its first bytes
  const ssize_t n = ::recvfrom(fd_, buf, capacity, MSG_TRUNC,
                               reinterpret_cast<sockaddr*>(&from), &from_len);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return ReceiveResult::kNone;
    return ReceiveResult::kError;
  }
  if (from_out != nullptr) {
    *from_out = from_len == sizeof from && from.sin_family == AF_INET
                    ? UdpEndpoint{ntohl(from.sin_addr.s_addr), ntohs(from.sin_port)}
                    : UdpEndpoint{};
  }
  if (static_cast<std::size_t>(n) > capacity) return ReceiveResult::kTruncated;
  *size = static_cast<std::size_t>(n);
  return ReceiveResult::kDatagram;
}

bool UdpSocket::WaitReadable(double timeout_s) noexcept {
  pollfd p{fd_, POLLIN, 0};
  const int ms = timeout_s <= 0.0 ? 0 : static_cast<int>(timeout_s * 1000.0 + 0.999);
  return ::poll(&p, 1, ms) > 0 && (p.revents & (POLLIN | POLLERR)) != 0;
}

bool UdpSocket::Send(const std::uint8_t* data, std::size_t size) noexcept {
  if (!has_peer_) return false;
  const ssize_t n = ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&peer_),
                             sizeof peer_);
  return n == static_cast<ssize_t>(size);
}

void UdpSocket::SetPeer(const UdpEndpoint& peer) noexcept {
  peer_ = sockaddr_in{};
  peer_.sin_family = AF_INET;
  peer_.sin_addr.s_addr = htonl(peer.ip);
  peer_.sin_port = htons(peer.port);
  has_peer_ = true;
}

UdpEndpoint UdpSocket::peer() const noexcept {
  if (!has_peer_) return UdpEndpoint{};
  return UdpEndpoint{ntohl(peer_.sin_addr.s_addr), ntohs(peer_.sin_port)};
}

bool UdpSocket::SendTo(const UdpAddress& to, const std::uint8_t* data, std::size_t size) noexcept {
  sockaddr_in s{};
  s.sin_family = AF_INET;
  if (inet_pton(AF_INET, to.host == "localhost" ? "127.0.0.1" : to.host.c_str(), &s.sin_addr) != 1) {
    return false;
  }
  s.sin_port = htons(to.port);
  const ssize_t n = ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&s), sizeof s);
  return n == static_cast<ssize_t>(size);
}

std::uint16_t UdpSocket::port() const noexcept {
  sockaddr_in s{};
  socklen_t len = sizeof s;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&s), &len) != 0) return 0;
  return ntohs(s.sin_port);
}

std::string UdpSocket::peer_text() const {
  return has_peer_ ? UdpEndpointText(peer()) : "";
}

}  // namespace handjog::egm
