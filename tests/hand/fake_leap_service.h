#pragma once
// A fake Leap service for tests: a thread with a listening socket on 127.0.0.1 (a
// port the OS chooses) that answers each connection with one fixed byte string,
// either in place of the WebSocket upgrade or raw after a real one (Beast's server
// side does the upgrade). For hostile-wire tests: the bytes are whatever a broken or
// malicious peer could send.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>

#include <utility>  // before Boost.Asio: its awaitable.hpp uses std::exchange

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

namespace handjog::testing {

namespace fake_leap {
namespace asio = boost::asio;
namespace websocket = boost::beast::websocket;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

// What the fake service does with each connection.
enum class Answer {
  kInsteadOfUpgrade,  // reads the upgrade request, answers `bytes`, closes
  kAfterUpgrade,      // completes a real upgrade, then sends `bytes` raw and keeps the
                      // connection open until the client goes
  kAfterUpgradeThenCut,  // same, then closes the TCP connection at once
};

class FakeService {
 public:
  // `answered`: how many connections get `bytes` (later ones are closed at once);
  // 0: every one
  FakeService(std::string bytes, Answer answer, int answered = 0)
      : bytes_(std::move(bytes)), answer_(answer), answered_(answered) {
    acceptor_.open(tcp::v4());
    acceptor_.set_option(asio::socket_base::reuse_address(true));
    acceptor_.bind(tcp::endpoint(asio::ip::make_address_v4("127.0.0.1"), 0));
    acceptor_.listen();
    acceptor_.non_blocking(true);
    thread_ = std::thread([this] { Serve(); });
  }
  ~FakeService() {
    stop_.store(true);
    thread_.join();
  }
  std::uint16_t port() const { return acceptor_.local_endpoint().port(); }

 private:
  void Serve() {
    while (!stop_.load()) {
      boost::system::error_code ec;
      tcp::socket socket(io_);
      acceptor_.accept(socket, ec);
      if (ec) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      socket.non_blocking(false);
      if (answered_ > 0 && count_ >= answered_) continue;  // closed unanswered
      ++count_;
      Answer1(std::move(socket));
    }
  }

  void Answer1(tcp::socket socket) {
    boost::system::error_code ec;
    if (answer_ == Answer::kInsteadOfUpgrade) {
      asio::streambuf request;
      asio::read_until(socket, request, "\r\n\r\n", ec);
      asio::write(socket, asio::buffer(bytes_), ec);
      socket.shutdown(tcp::socket::shutdown_both, ec);
      return;
    }
    websocket::stream<tcp::socket> ws(std::move(socket));
    ws.accept(ec);
    if (ec) return;
    asio::write(ws.next_layer(), asio::buffer(bytes_), ec);
    if (answer_ == Answer::kAfterUpgradeThenCut) {
      ws.next_layer().shutdown(tcp::socket::shutdown_both, ec);
      return;
    }
    // then like any WebSocket server: the client's frames are read and ignored until
    // its close frame (its answer to a violation, or to our close), on which the TCP
    // connection is closed (RFC 6455 7.1.1: the server closes first); at most 3 s
    ws.next_layer().non_blocking(true);
    const auto end = Clock::now() + std::chrono::seconds(3);
    std::string in;
    char sink[4096];
    while (!stop_.load() && Clock::now() < end) {
      const std::size_t n = ws.next_layer().read_some(asio::buffer(sink), ec);
      if (ec && ec != asio::error::would_block) break;
      if (ec) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      in.append(sink, n);
      if (ClientSentClose(&in)) break;
    }
    ws.next_layer().shutdown(tcp::socket::shutdown_both, ec);
  }

  // whether the complete client frames at the front of `in` hold a close frame
  // (consumed as they are read)
  static bool ClientSentClose(std::string* in) {
    for (;;) {
      if (in->size() < 2) return false;
      const auto b0 = static_cast<unsigned char>((*in)[0]);
      const auto b1 = static_cast<unsigned char>((*in)[1]);
      std::size_t header = 2;
      std::uint64_t len = b1 & 0x7f;
      if (len == 126) header += 2;
      if (len == 127) header += 8;
      if (b1 & 0x80) header += 4;
      if (in->size() < header) return false;
      if (len >= 126) {
        len = 0;
        for (std::size_t i = 2; i < (((b1 & 0x7f) == 126) ? 4u : 10u); ++i)
          len = (len << 8) | static_cast<unsigned char>((*in)[i]);
      }
      if (in->size() < header + len) return false;
      if ((b0 & 0x0f) == 0x08) return true;
      in->erase(0, header + len);
    }
  }

  std::string bytes_;
  Answer answer_;
  int answered_ = 0;
  int count_ = 0;
  asio::io_context io_;
  tcp::acceptor acceptor_{io_};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// A port nothing listens on (bound by the OS, then released).
inline std::uint16_t FreePort() {
  asio::io_context io;
  tcp::acceptor a(io, tcp::endpoint(asio::ip::make_address_v4("127.0.0.1"), 0));
  const std::uint16_t port = a.local_endpoint().port();
  a.close();
  return port;
}

// One unmasked server frame: the first byte (FIN, RSV, opcode) as given, then the
// payload's length (7 or 16 bits) and the payload.
inline std::string ServerFrame(unsigned char first, const std::string& payload) {
  std::string f;
  f += static_cast<char>(first);
  if (payload.size() < 126) {
    f += static_cast<char>(payload.size());
  } else {
    f += static_cast<char>(126);
    f += static_cast<char>((payload.size() >> 8) & 0xff);
    f += static_cast<char>(payload.size() & 0xff);
  }
  return f + payload;
}

}  // namespace fake_leap

using fake_leap::Answer;
using fake_leap::FakeService;
using fake_leap::FreePort;
using fake_leap::ServerFrame;

}  // namespace handjog::testing
