#include "backend/labcomm/labcomm_peer.h"

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <utility>

#include <boost/asio.hpp>

#include "core/errors.h"

namespace handjog::backend {
namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kMaxPendingOut = 64 * 1024;

std::uint16_t ParsePort(const std::string& s, const std::string& what, bool allow_zero) {
  if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(what + ": '" + s + "' is not a TCP port number");
  const unsigned long v = std::stoul(s);
  if (v > 65535 || (v == 0 && !allow_zero))
    throw InputError(what + ": port " + s + " is out of range (1..65535)");
  return static_cast<std::uint16_t>(v);
}

}  // namespace

const char* LinkStateName(LinkState s) {
  switch (s) {
    case LinkState::kConnecting: return "connecting";
    case LinkState::kConnected: return "connected";
    case LinkState::kLost: return "lost";
  }
  return "?";
}

LinkEndpoint ParseLinkEndpoint(const std::string& text, const std::string& what) {
  LinkEndpoint e;
  const std::size_t c1 = text.find(':');
  const std::string role = text.substr(0, c1);
  const std::string rest = c1 == std::string::npos ? "" : text.substr(c1 + 1);
  if (role != "listen" && role != "connect")
    throw InputError(what + ": '" + text + "' must be listen:PORT, listen:HOST:PORT or connect:HOST:PORT");
  e.listen = role == "listen";
  const std::size_t c2 = rest.rfind(':');
  if (c2 == std::string::npos) {
    if (!e.listen) throw InputError(what + ": '" + text + "' needs HOST:PORT after connect:");
    e.port = ParsePort(rest, what, true);
    e.host = "0.0.0.0";
    return e;
  }
  e.host = rest.substr(0, c2);
  if (e.host.empty()) throw InputError(what + ": '" + text + "' has an empty host");
  e.port = ParsePort(rest.substr(c2 + 1), what, e.listen);
  return e;
}

struct LabcommPeer::Io {
  asio::io_context context;
  std::optional<tcp::acceptor> acceptor;
  tcp::socket socket{context};
  tcp::endpoint target;
  bool connecting = false;   // a non-blocking connect is in flight
};

LabcommPeer::LabcommPeer(const PeerConfig& config)
    : config_(config),
      io_(std::make_unique<Io>()),
      encoder_(config.version, config.type_bindings),
      decoder_(config.version),
      outgoing_(labcomm::MakeValue(config.send.type)) {
  out_.reserve(kMaxPendingOut + 4096);
  const std::string what = std::string(config.endpoint.listen ? "listen " : "connect ") +
                           config.endpoint.host + ":" + std::to_string(config.endpoint.port);
  boost::system::error_code ec;
  tcp::resolver resolver(io_->context);
  const auto results = resolver.resolve(config.endpoint.host, std::to_string(config.endpoint.port),
                                        tcp::resolver::numeric_service, ec);
  if (ec || results.empty()) throw InputError(what + ": cannot resolve host: " + ec.message());
  const tcp::endpoint ep = *results.begin();
  if (config.endpoint.listen) {
    io_->acceptor.emplace(io_->context);
    io_->acceptor->open(ep.protocol(), ec);
    if (!ec) io_->acceptor->set_option(tcp::acceptor::reuse_address(true), ec);
    if (!ec) io_->acceptor->bind(ep, ec);
    if (!ec) io_->acceptor->listen(1, ec);
    if (!ec) io_->acceptor->non_blocking(true, ec);
    if (ec) throw InputError(what + ": cannot listen: " + ec.message());
    port_ = io_->acceptor->local_endpoint().port();
  } else {
    io_->target = ep;
    port_ = ep.port();
  }
  last_sample_ = Clock::now();
}

LabcommPeer::~LabcommPeer() {
  boost::system::error_code ec;
  io_->socket.close(ec);
  if (io_->acceptor) io_->acceptor->close(ec);
}

void LabcommPeer::Fail(const char* fmt, const char* arg) noexcept {
  std::snprintf(reason_, sizeof(reason_), fmt, arg);
  boost::system::error_code ec;
  io_->socket.shutdown(tcp::socket::shutdown_both, ec);
  io_->socket.close(ec);
  io_->connecting = false;
  if (state_ == LinkState::kConnected) ++losses_;
  state_ = LinkState::kLost;
  lost_at_ = Clock::now();
  next_attempt_ = lost_at_ + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(config_.reconnect_s));
}

void LabcommPeer::Drop(const char* reason) noexcept {
  if (state_ == LinkState::kConnected || io_->socket.is_open()) Fail("%s", reason);
}

void LabcommPeer::OnConnected() noexcept {
  boost::system::error_code ec;
  io_->socket.non_blocking(true, ec);
  io_->socket.set_option(tcp::no_delay(true), ec);
  decoder_.Reset();
  out_.clear();
  receive_index_ = -1;
  samples_ = 0;
  ++connections_;
  state_ = LinkState::kConnected;
  last_sample_ = Clock::now();
  // our half of the handshake: version header and the declaration we send under
  encoder_.Header(&out_);
  encoder_.Declare(send_index_, config_.send, &out_);
  Flush();
}

bool LabcommPeer::Flush() noexcept {
  while (!out_.empty() && state_ == LinkState::kConnected) {
    boost::system::error_code ec;
    const std::size_t n = io_->socket.write_some(asio::buffer(out_), ec);
    if (ec == asio::error::would_block || ec == asio::error::try_again) break;
    if (ec) {
      Fail("send failed: %s", std::strerror(ec.value()));
      return false;
    }
    out_.erase(out_.begin(), out_.begin() + static_cast<std::ptrdiff_t>(n));
  }
  if (out_.size() > kMaxPendingOut) {
    Fail("%s", "the peer stopped reading (send buffer full)");
    return false;
  }
  return state_ == LinkState::kConnected;
}

void LabcommPeer::Poll() noexcept {
  boost::system::error_code ec;
  const Clock::time_point now = Clock::now();
  if (io_->acceptor) {
    // accept a waiting client; while one is connected, turn others away
    for (;;) {
      pollfd p{io_->acceptor->native_handle(), POLLIN, 0};
      if (::poll(&p, 1, 0) <= 0) break;
      tcp::socket s(io_->context);
      io_->acceptor->accept(s, ec);
      if (ec) break;
      if (state_ == LinkState::kConnected) {
        s.close(ec);
        continue;
      }
      io_->socket = std::move(s);
      OnConnected();
    }
  } else if (state_ != LinkState::kConnected) {
    if (!io_->connecting && now >= next_attempt_) {
      io_->socket.close(ec);
      io_->socket.open(io_->target.protocol(), ec);
      if (!ec) io_->socket.non_blocking(true, ec);
      if (!ec) io_->socket.connect(io_->target, ec);
      if (!ec) {
        OnConnected();
      } else if (ec == asio::error::in_progress || ec == asio::error::would_block) {
        io_->connecting = true;
      } else {
        io_->socket.close(ec);
        next_attempt_ = now + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(config_.reconnect_s));
      }
    }
    if (io_->connecting) {
      pollfd p{io_->socket.native_handle(), POLLOUT, 0};
      if (::poll(&p, 1, 0) > 0) {
        int err = 0;
        socklen_t len = sizeof(err);
        ::getsockopt(io_->socket.native_handle(), SOL_SOCKET, SO_ERROR, &err, &len);
        io_->connecting = false;
        if (err == 0) {
          OnConnected();
        } else {
          io_->socket.close(ec);
          next_attempt_ = now + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(config_.reconnect_s));
        }
      }
    }
  }
  if (state_ != LinkState::kConnected) return;

  // read everything that arrived
  std::uint8_t buf[4096];
  for (;;) {
    const std::size_t n = io_->socket.read_some(asio::buffer(buf), ec);
    if (ec == asio::error::would_block || ec == asio::error::try_again) break;
    if (ec == asio::error::eof) {
      Fail("%s", "the peer closed the connection");
      return;
    }
    if (ec) {
      Fail("receive failed: %s", std::strerror(ec.value()));
      return;
    }
    if (!decoder_.Feed(buf, n)) {
      Fail("LabComm error: %s", decoder_.error().c_str());
      return;
    }
  }
  Flush();
  // silence: the peer is gone even if its socket is not
  if (state_ == LinkState::kConnected && config_.timeout_s > 0.0 &&
      std::chrono::duration<double>(now - last_sample_).count() > config_.timeout_s)
    Fail("%s", "no sample from the peer within the link timeout");
}

const labcomm::Value* LabcommPeer::Next() noexcept {
  if (state_ != LinkState::kConnected) return nullptr;
  labcomm::DecodeEvent ev;
  for (;;) {
    const labcomm::DecodeStatus st = decoder_.Next(&ev);
    if (st == labcomm::DecodeStatus::kNeedMore) return nullptr;
    if (st == labcomm::DecodeStatus::kError) {
      Fail("LabComm error: %s", decoder_.error().c_str());
      return nullptr;
    }
    if (ev.kind == labcomm::DecodeEvent::Kind::kDeclaration && ev.decl->name == config_.receive.name) {
      if (!(ev.decl->type == config_.receive.type)) {
        Fail("the peer declares '%s' with a different signature", config_.receive.name.c_str());
        return nullptr;
      }
      receive_index_ = ev.index;
    } else if (ev.kind == labcomm::DecodeEvent::Kind::kSample && ev.index == receive_index_) {
      ++samples_;
      last_sample_ = Clock::now();
      return ev.value;
    }
  }
}

bool LabcommPeer::Send(const labcomm::Value& value) noexcept {
  if (state_ != LinkState::kConnected) return false;
  if (!encoder_.Sample(send_index_, config_.send.type, value, &out_)) return false;
  return Flush();
}

void LabcommPeer::WaitFd(double timeout_s) noexcept {
  pollfd p{-1, POLLIN, 0};
  if (state_ == LinkState::kConnected) {
    p.fd = io_->socket.native_handle();
  } else if (io_->acceptor) {
    p.fd = io_->acceptor->native_handle();
  } else if (io_->connecting) {
    p.fd = io_->socket.native_handle();
    p.events = POLLOUT;
  }
  const double t = std::max(0.0, timeout_s);
  timespec ts{static_cast<time_t>(t), static_cast<long>((t - static_cast<double>(static_cast<time_t>(t))) * 1e9)};
  if (p.fd < 0) {
    nanosleep(&ts, nullptr);
    return;
  }
  ppoll(&p, 1, &ts, nullptr);
}

const labcomm::Value* LabcommPeer::WaitNext(double timeout_s) noexcept {
  const Clock::time_point end =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  for (;;) {
    Poll();
    if (const labcomm::Value* v = Next()) return v;
    const double left = std::chrono::duration<double>(end - Clock::now()).count();
    if (left <= 0.0) return nullptr;
    WaitFd(std::min(left, 0.01));
  }
}

bool LabcommPeer::WaitConnected(double timeout_s) noexcept {
  const Clock::time_point end =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  for (;;) {
    Poll();
    if (state_ == LinkState::kConnected) return true;
    const double left = std::chrono::duration<double>(end - Clock::now()).count();
    if (left <= 0.0) return false;
    WaitFd(std::min(left, 0.01));
  }
}

}  // namespace handjog::backend
