#include "hand/leap_websocket_source.h"

#include <utility>  // before Boost.Asio: its awaitable.hpp uses std::exchange

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <mutex>
#include <limits>
#include <thread>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include "core/errors.h"
#include "hand/latest_mailbox.h"

namespace handjog::hand {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {

std::chrono::steady_clock::duration Seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s));
}

// what the client asks of the service after the handshake
constexpr std::string_view kClientMessages[] = {
    R"({"background": true})", R"({"focused": true})", R"({"enableGestures": false})"};

}  // namespace

LeapEndpoint ParseLeapEndpoint(const std::string& text) {
  LeapEndpoint e;
  std::string_view rest = text;
  const auto fail = [&text](const std::string& why) -> InputError {
    return InputError("", 0, "bad Leap address '" + text + "': " + why +
                                 " (expected ws://HOST:PORT/v6.json or HOST[:PORT])");
  };
  if (rest.starts_with("ws://")) rest.remove_prefix(5);
  else if (rest.find("://") != std::string_view::npos) throw fail("only ws:// is supported");
  if (const std::size_t slash = rest.find('/'); slash != std::string_view::npos) {
    e.path = std::string(rest.substr(slash));
    rest = rest.substr(0, slash);
  }
  if (const std::size_t colon = rest.rfind(':'); colon != std::string_view::npos) {
    const std::string_view p = rest.substr(colon + 1);
    unsigned value = 0;
    const auto r = std::from_chars(p.data(), p.data() + p.size(), value);
    if (p.empty() || r.ec != std::errc() || r.ptr != p.data() + p.size() || value == 0 ||
        value > 65535)
      throw fail("the port must be 1..65535");
    e.port = static_cast<std::uint16_t>(value);
    rest = rest.substr(0, colon);
  }
  if (rest.empty()) throw fail("no host");
  e.host = std::string(rest);
  return e;
}

const char* LeapFailureName(LeapFailure failure) {
  switch (failure) {
    case LeapFailure::kNone: return "none";
    case LeapFailure::kUnreachable: return "unreachable";
    case LeapFailure::kHandshake: return "handshake";
    case LeapFailure::kProtocol: return "protocol";
    case LeapFailure::kSilent: return "silent";
    case LeapFailure::kClosed: return "closed";
  }
  return "?";
}

namespace {

std::string FormatSeconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

// an OS error in the words of the rest of handjog: lower case, no errno prose
std::string Lowered(const boost::system::error_code& ec) {
  if (ec == asio::error::connection_refused) return "connection refused";
  if (ec == asio::error::host_not_found || ec == asio::error::host_not_found_try_again)
    return "unknown host";
  if (ec == asio::error::network_unreachable) return "network unreachable";
  if (ec == asio::error::host_unreachable) return "host unreachable";
  if (ec == asio::error::connection_reset) return "connection reset";
  std::string m = ec.message();
  if (!m.empty() && m[0] >= 'A' && m[0] <= 'Z' && !(m.size() > 1 && m[1] >= 'A' && m[1] <= 'Z'))
    m[0] = static_cast<char>(m[0] - 'A' + 'a');
  return m;
}

bool IsEndOfConnection(const boost::system::error_code& ec) {
  return ec == asio::error::eof || ec == beast::http::error::end_of_stream ||
         ec == asio::error::connection_reset || ec == asio::error::connection_aborted ||
         ec == asio::error::broken_pipe;
}

// a failed upgrade: what the server answered instead of "101 Switching Protocols"
LeapError HandshakeError(const boost::system::error_code& ec, const std::string& peer,
                         const websocket::response_type& response, double timeout_s) {
  const std::string at = "the server at " + peer;
  if (ec == beast::error::timeout)
    return {LeapFailure::kSilent,
            at + " did not answer the WebSocket upgrade within " + FormatSeconds(timeout_s) + " s"};
  if (IsEndOfConnection(ec))
    return {LeapFailure::kClosed, at + " closed the connection before answering the WebSocket upgrade"};
  if (ec == websocket::error::upgrade_declined)
    return {LeapFailure::kHandshake, at + " answered HTTP " + std::to_string(response.result_int()) +
                                         ", not a WebSocket upgrade (101)"};
  if (ec == websocket::error::bad_sec_accept || ec == websocket::error::no_sec_accept)
    return {LeapFailure::kHandshake,
            at + " answered the upgrade with " +
                (ec == websocket::error::no_sec_accept ? "no" : "a wrong") + " Sec-WebSocket-Accept"};
  if (ec.category() == beast::http::make_error_code(beast::http::error::bad_version).category() ||
      ec == websocket::error::bad_http_version)
    return {LeapFailure::kHandshake, at + " answered something that is not HTTP (" + ec.message() + ")"};
  if (ec.category() == websocket::make_error_code(websocket::error::closed).category())
    return {LeapFailure::kHandshake, at + " answered with a broken WebSocket upgrade (" + ec.message() + ")"};
  return {LeapFailure::kClosed, "the WebSocket upgrade with " + peer + " failed: " + Lowered(ec)};
}

// a session that ended: a close, a violation of RFC 6455, silence, a cut
LeapError ReadError(const boost::system::error_code& ec, const std::string& peer,
                    const websocket::close_reason& reason, double idle_s) {
  const std::string at = "the service at " + peer;
  if (ec == websocket::error::closed) {
    std::string text = at + " closed the connection (close code " + std::to_string(reason.code);
    if (!reason.reason.empty()) text += ": " + std::string(reason.reason.c_str());
    return {LeapFailure::kClosed, text + ")"};
  }
  if (ec == beast::error::timeout)
    return {LeapFailure::kSilent, "no message from " + peer + " for " + FormatSeconds(idle_s) + " s"};
  if (IsEndOfConnection(ec))
    return {LeapFailure::kClosed, at + " ended the connection without a WebSocket close"};
  const auto protocol = [&at](const std::string& what) { return LeapError{LeapFailure::kProtocol, at + " " + what}; };
  if (ec == websocket::error::bad_masked_frame)
    return protocol("sent a masked frame (a server must not mask its frames, RFC 6455 5.1)");
  if (ec == websocket::error::bad_reserved_bits)
    return protocol("sent a frame with RSV bits set (no extension was agreed)");
  if (ec == websocket::error::bad_opcode)
    return protocol("sent a frame with a reserved opcode");
  if (ec == websocket::error::message_too_big || ec == websocket::error::buffer_overflow)
    return protocol("sent a message longer than " + std::to_string(kMaxLeapMessageBytes) +
                    " bytes (Leap frames are a few kB)");
  if (ec == websocket::error::bad_frame_payload)
    return protocol("sent a text message that is not UTF-8");
  if (ec.category() == websocket::make_error_code(websocket::error::closed).category())
    return protocol("broke the WebSocket protocol (" + ec.message() + ")");
  return {LeapFailure::kClosed, "the connection to " + peer + " failed: " + Lowered(ec)};
}

}  // namespace

struct LeapWebSocketSource::Impl {
  explicit Impl(LeapWebSocketSource& o) : owner(o) {}

  struct SessionResult {
    bool connected = false;
    bool got_frame = false;
    LeapError error;
  };

  TimeNs Now() const {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() -
                                                                owner.options_.origin)
        .count();
  }

  asio::awaitable<void> Run();
  asio::awaitable<void> Session(SessionResult* result);
  void OnMessage(std::string_view message, SessionResult* result);
  void SetError(LeapError e) {
    const LeapFailure f = e.failure;
    {
      const std::lock_guard<std::mutex> lock(error_mutex);
      error = std::move(e);
    }
    failure.store(f, std::memory_order_release);
    ended.fetch_add(1, std::memory_order_acq_rel);
  }

  LeapWebSocketSource& owner;
  asio::io_context io{1};
  std::thread thread;
  LatestMailbox<HandFrame> mailbox;

  // reader thread only
  LeapFrameParser parser;
  LeapFrame frame;
  bool pinned = false;
  TimeNs offset = 0;
  TimeNs last_out = std::numeric_limits<TimeNs>::min();

  // read by anyone
  std::atomic<long> frames{0};
  std::atomic<long> messages{0};
  std::atomic<long> connects{0};
  std::atomic<long> failed{0};
  std::atomic<long> ended{0};
  std::atomic<bool> connected{false};
  std::atomic<bool> reached{false};
  std::atomic<LeapFailure> failure{LeapFailure::kNone};
  std::atomic<int> version{0};
  std::array<std::atomic<long>, kNumLeapDrops> drops{};
  mutable std::mutex error_mutex;
  LeapError error;  // under error_mutex
};

void LeapWebSocketSource::Impl::OnMessage(std::string_view message, SessionResult* result) {
  const TimeNs rx = Now();
  messages.fetch_add(1, std::memory_order_relaxed);
  if (owner.options_.on_message) owner.options_.on_message(message);
  const LeapParseResult r = parser.Parse(message, &frame);
  switch (r.kind) {
    case LeapMessageKind::kVersion: version.store(r.version); break;
    case LeapMessageKind::kEvent: break;
    case LeapMessageKind::kDropped:
      drops[static_cast<int>(r.drop)].fetch_add(1, std::memory_order_relaxed);
      break;
    case LeapMessageKind::kFrame: {
      // the sensor clock pinned to our clock at a connection's first frame, and
      // never behind the last frame handed out
      const TimeNs sensor = frame.frame.timestamp;
      if (!pinned) {
        offset = rx - sensor;
        if (last_out != std::numeric_limits<TimeNs>::min() && sensor + offset <= last_out)
          offset = last_out + 1 - sensor;
        pinned = true;
      }
      frame.frame.timestamp = sensor + offset;
      last_out = frame.frame.timestamp;
      mailbox.Publish(frame.frame);
      owner.last_frame_ns_.store(rx, std::memory_order_release);
      frames.fetch_add(1, std::memory_order_relaxed);
      result->got_frame = true;
      break;
    }
  }
}

asio::awaitable<void> LeapWebSocketSource::Impl::Session(SessionResult* result) {
  const LeapSourceOptions& o = owner.options_;
  const auto executor = co_await asio::this_coro::executor;
  const std::string peer = o.endpoint.host + ":" + std::to_string(o.endpoint.port);
  const auto on = [](boost::system::error_code& ec) { return asio::redirect_error(asio::use_awaitable, ec); };
  boost::system::error_code ec;

  // connect, bounded in time
  tcp::resolver resolver(executor);
  const auto endpoints =
      co_await resolver.async_resolve(o.endpoint.host, std::to_string(o.endpoint.port), on(ec));
  if (ec) {
    result->error = {LeapFailure::kUnreachable, "cannot resolve " + o.endpoint.host + ": " + Lowered(ec)};
    co_return;
  }
  websocket::stream<beast::tcp_stream> ws(executor);
  beast::get_lowest_layer(ws).expires_after(Seconds(o.connect_timeout_s));
  co_await beast::get_lowest_layer(ws).async_connect(endpoints, on(ec));
  if (ec) {
    result->error = {LeapFailure::kUnreachable,
                     "cannot connect to " + peer + ": " +
                         (ec == beast::error::timeout
                              ? "no answer within " + FormatSeconds(o.connect_timeout_s) + " s"
                              : Lowered(ec))};
    co_return;
  }
  reached.store(true, std::memory_order_release);

  // the upgrade, bounded in time
  beast::get_lowest_layer(ws).expires_never();
  websocket::stream_base::timeout timeout{};
  timeout.handshake_timeout = Seconds(o.connect_timeout_s);
  timeout.idle_timeout = Seconds(o.idle_timeout_s);
  timeout.keep_alive_pings = false;
  ws.set_option(timeout);
  ws.read_message_max(kMaxLeapMessageBytes);
  websocket::response_type response;
  co_await ws.async_handshake(response, peer, o.endpoint.path, on(ec));
  if (ec) {
    result->error = HandshakeError(ec, peer, response, o.connect_timeout_s);
    co_return;
  }
  ws.text(true);
  for (const std::string_view m : kClientMessages) {
    co_await ws.async_write(asio::buffer(m.data(), m.size()), on(ec));
    if (ec) {
      result->error = ReadError(ec, peer, ws.reason(), o.idle_timeout_s);
      co_return;
    }
  }

  // a new session: ids and timestamps start over
  result->connected = true;
  connects.fetch_add(1);
  connected.store(true);
  parser.Reset();
  pinned = false;
  beast::flat_buffer buffer;
  for (;;) {
    buffer.clear();
    co_await ws.async_read(buffer, on(ec));
    if (ec) {
      result->error = ReadError(ec, peer, ws.reason(), o.idle_timeout_s);
      co_return;
    }
    if (ws.got_binary()) {
      // the Leap service speaks JSON text; a binary message is not one of its
      // messages, and must not reach a recorder as if it were a line of text
      result->error = {LeapFailure::kProtocol,
                       "the service at " + peer + " sent a binary message of " +
                           std::to_string(buffer.size()) +
                           " bytes (the Leap JSON service sends text messages only)"};
      beast::get_lowest_layer(ws).socket().close(ec);
      co_return;
    }
    const auto data = buffer.data();
    OnMessage(std::string_view(static_cast<const char*>(data.data()), data.size()), result);
  }
}

asio::awaitable<void> LeapWebSocketSource::Impl::Run() {
  const LeapSourceOptions& o = owner.options_;
  asio::steady_timer timer(co_await asio::this_coro::executor);
  double backoff = o.backoff_initial_s;
  for (;;) {
    SessionResult r;
    try {
      co_await Session(&r);
    } catch (const std::exception& e) {
      // not expected (every step reports its error code); still a reason to retry
      r.error = {LeapFailure::kClosed, std::string("the Leap client failed: ") + e.what()};
    }
    connected.store(false);
    if (!r.connected) failed.fetch_add(1);
    SetError(std::move(r.error));
    if (r.got_frame) backoff = o.backoff_initial_s;
    timer.expires_after(Seconds(backoff));
    boost::system::error_code ec;
    co_await timer.async_wait(asio::redirect_error(asio::use_awaitable, ec));
    if (!r.got_frame) backoff = std::min(backoff * 2.0, o.backoff_max_s);
  }
}

LeapWebSocketSource::LeapWebSocketSource(LeapSourceOptions options)
    : options_(std::move(options)), impl_(std::make_unique<Impl>(*this)) {
  asio::co_spawn(impl_->io, impl_->Run(), asio::detached);
  impl_->thread = std::thread([this] { impl_->io.run(); });
}

LeapWebSocketSource::~LeapWebSocketSource() {
  impl_->io.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

bool LeapWebSocketSource::Poll(TimeNs now, HandFrame* out) noexcept {
  (void)now;
  return impl_->mailbox.Take(out);
}

bool LeapWebSocketSource::StaleAt(TimeNs now) const noexcept {
  const TimeNs last = last_frame_ns_.load(std::memory_order_acquire);
  return last < 0 || now - last > options_.stale_after_ns;
}

bool LeapWebSocketSource::stale() const noexcept { return StaleAt(impl_->Now()); }

LeapSourceStats LeapWebSocketSource::stats() const {
  LeapSourceStats s;
  s.frames = impl_->frames.load();
  s.messages = impl_->messages.load();
  s.connects = impl_->connects.load();
  s.failed_attempts = impl_->failed.load();
  s.connected = impl_->connected.load();
  s.reached = impl_->reached.load();
  s.failure = impl_->failure.load();
  s.version = impl_->version.load();
  for (int i = 0; i < kNumLeapDrops; ++i) s.drops[i] = impl_->drops[i].load();
  return s;
}

LeapError LeapWebSocketSource::last_error() const {
  const std::lock_guard<std::mutex> lock(impl_->error_mutex);
  return impl_->error;
}

bool LeapWebSocketSource::ever_reached() const noexcept {
  return impl_->reached.load(std::memory_order_acquire);
}

long LeapWebSocketSource::attempts_ended() const noexcept {
  return impl_->ended.load(std::memory_order_acquire);
}

}  // namespace handjog::hand
