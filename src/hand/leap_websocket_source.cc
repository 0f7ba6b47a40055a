#include "hand/leap_websocket_source.h"

#include <utility>  // before Boost.Asio: its awaitable.hpp uses std::exchange

#include <algorithm>
#include <charconv>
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

struct LeapWebSocketSource::Impl {
  explicit Impl(LeapWebSocketSource& o) : owner(o) {}

  struct SessionResult {
    bool connected = false;
    bool got_frame = false;
  };

  TimeNs Now() const {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() -
                                                                owner.options_.origin)
        .count();
  }

  asio::awaitable<void> Run();
  asio::awaitable<void> Session(SessionResult* result);
  void OnMessage(std::string_view message, SessionResult* result);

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
  std::atomic<bool> connected{false};
  std::atomic<int> version{0};
  std::array<std::atomic<long>, kNumLeapDrops> drops{};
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

  // connect and upgrade, bounded in time
  tcp::resolver resolver(executor);
  const auto endpoints = co_await resolver.async_resolve(
      o.endpoint.host, std::to_string(o.endpoint.port), asio::use_awaitable);
  websocket::stream<beast::tcp_stream> ws(executor);
  beast::get_lowest_layer(ws).expires_after(Seconds(o.connect_timeout_s));
  co_await beast::get_lowest_layer(ws).async_connect(endpoints, asio::use_awaitable);
  beast::get_lowest_layer(ws).expires_never();
  websocket::stream_base::timeout timeout{};
  timeout.handshake_timeout = Seconds(o.connect_timeout_s);
  timeout.idle_timeout = Seconds(o.idle_timeout_s);
  timeout.keep_alive_pings = false;
  ws.set_option(timeout);
  ws.read_message_max(1u << 20);
  co_await ws.async_handshake(o.endpoint.host + ":" + std::to_string(o.endpoint.port),
                              o.endpoint.path, asio::use_awaitable);
  ws.text(true);
  for (const std::string_view m : kClientMessages)
    co_await ws.async_write(asio::buffer(m.data(), m.size()), asio::use_awaitable);

  // a new session: ids and timestamps start over
  result->connected = true;
  connects.fetch_add(1);
  connected.store(true);
  parser.Reset();
  pinned = false;
  beast::flat_buffer buffer;
  for (;;) {
    buffer.clear();
    co_await ws.async_read(buffer, asio::use_awaitable);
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
    } catch (const std::exception&) {
      // refused, reset, timed out, closed: all mean "try again"
    }
    connected.store(false);
    if (!r.connected) failed.fetch_add(1);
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
  s.version = impl_->version.load();
  for (int i = 0; i < kNumLeapDrops; ++i) s.drops[i] = impl_->drops[i].load();
  return s;
}

}  // namespace handjog::hand
