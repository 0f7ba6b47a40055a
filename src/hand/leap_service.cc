#include "hand/leap_service.h"

#include <utility>  // before Boost.Asio: its awaitable.hpp uses std::exchange

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <sstream>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include "config/yaml_reader.h"
#include "core/errors.h"
#include "hand/leap_json.h"
#include "hand/leap_recording.h"
#include "hand/trace.h"

namespace handjog::hand {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

// a client that has this many messages waiting does not read: it is dropped
constexpr std::size_t kMaxQueued = 4096;

// the integer `key` of a JSON object line, if it has one
bool IntegerField(const Json& j, const char* key, std::int64_t* out) {
  if (!j.is_object()) return false;
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number_integer()) return false;
  *out = it->get<std::int64_t>();
  return true;
}

}  // namespace

std::vector<ServedMessage> LoadServedMessages(const std::string& path) {
  std::string text;
  if (IsRecordingPath(path)) {
    text = config::ReadFile(path, "recording");
    // served only if it loads as a trace: the same refusals (binary bytes, a line
    // over the message cap, a span over the cap, no frame) as everywhere else
    (void)ParseRecording(text, path);
  } else {
    const Trace trace = LoadTraceFile(path);
    std::ostringstream out;
    WriteTraceJsonl(trace, out);
    text = out.str();
  }
  std::vector<ServedMessage> messages;
  std::istringstream in(text);
  std::string line;
  bool have_first = false;
  std::int64_t first_us = 0;
  TimeNs due = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const Json j = Json::parse(line, nullptr, false);
    // the service sends its own version message; device events are not replayed
    if (j.is_object() && !j.contains("hands") && (j.contains("version") || j.contains("event")))
      continue;
    std::int64_t ts = 0;
    if (IntegerField(j, "timestamp", &ts)) {
      if (!have_first) {
        have_first = true;
        first_us = ts;
      }
      due = std::max(due, (ts - first_us) * 1000);
    }
    messages.push_back({due, line});
  }
  if (messages.empty()) throw InputError(path, 0, "nothing to serve: the file holds no frame");
  return messages;
}

struct LeapService::Impl {
  struct Session {
    explicit Session(websocket::stream<beast::tcp_stream> s)
        : ws(std::move(s)), wake(ws.get_executor()) {}
    websocket::stream<beast::tcp_stream> ws;
    std::deque<std::shared_ptr<const std::string>> queue;
    asio::steady_timer wake;  // cancelled to wake the writer
    bool open = true;         // false: stop writing, close
    bool finish = false;      // the trace is over: close after the queue drains
    bool done = false;        // the writer has returned
  };

  asio::awaitable<void> Accept();
  asio::awaitable<void> Client(tcp::socket socket);
  asio::awaitable<void> Writer(std::shared_ptr<Session> s);
  asio::awaitable<void> Reader(std::shared_ptr<Session> s);
  asio::awaitable<void> Broadcast();
  asio::awaitable<void> WatchStop();
  std::string Shifted(const ServedMessage& m, long loop) const;

  std::vector<ServedMessage> messages;
  LeapServiceOptions options;
  asio::io_context io{1};
  tcp::acceptor acceptor{io};
  asio::steady_timer first_client{io};
  std::vector<std::shared_ptr<Session>> sessions;
  bool started = false;
  TimeNs period_ns = 0;         // one pass of the trace, for looping
  std::int64_t id_span = 0;
  std::atomic<bool> stop{false};
  std::atomic<long> clients{0};
  std::atomic<long> sent{0};
};

std::string LeapService::Impl::Shifted(const ServedMessage& m, long loop) const {
  if (loop == 0) return m.text;
  Json j = Json::parse(m.text, nullptr, false);
  std::int64_t id = 0;
  std::int64_t ts = 0;
  if (!IntegerField(j, "id", &id) || !IntegerField(j, "timestamp", &ts)) return m.text;
  j["id"] = id + loop * id_span;
  j["timestamp"] = ts + loop * (period_ns / 1000);
  return j.dump();
}

asio::awaitable<void> LeapService::Impl::Writer(std::shared_ptr<Session> s) {
  try {
    for (;;) {
      while (s->queue.empty() && s->open && !s->finish) {
        s->wake.expires_at(asio::steady_timer::time_point::max());
        boost::system::error_code ec;
        co_await s->wake.async_wait(asio::redirect_error(asio::use_awaitable, ec));
      }
      if (!s->open) break;
      if (s->queue.empty()) {  // finished and drained
        co_await s->ws.async_close(websocket::close_code::normal, asio::use_awaitable);
        break;
      }
      const std::shared_ptr<const std::string> m = s->queue.front();
      s->queue.pop_front();
      co_await s->ws.async_write(asio::buffer(*m), asio::use_awaitable);
    }
  } catch (const std::exception&) {
    // the client went away
  }
  s->open = false;
  s->done = true;
  beast::error_code ec;
  beast::get_lowest_layer(s->ws).socket().close(ec);
}

asio::awaitable<void> LeapService::Impl::Reader(std::shared_ptr<Session> s) {
  // what clients send ({"background": true}, ...) needs no answer
  try {
    beast::flat_buffer buffer;
    for (;;) {
      buffer.clear();
      co_await s->ws.async_read(buffer, asio::use_awaitable);
    }
  } catch (const std::exception&) {
  }
  s->open = false;
  s->wake.cancel();
}

asio::awaitable<void> LeapService::Impl::Client(tcp::socket socket) {
  try {
    // the upgrade request must be for /v6.json
    beast::tcp_stream stream(std::move(socket));
    stream.expires_after(std::chrono::seconds(5));
    beast::flat_buffer buffer;
    http::request<http::string_body> request;
    co_await http::async_read(stream, buffer, request, asio::use_awaitable);
    if (!websocket::is_upgrade(request) || request.target() != "/v6.json") {
      http::response<http::string_body> res{http::status::not_found, request.version()};
      res.set(http::field::content_type, "text/plain");
      res.body() = "handjog leap-serve serves ws://HOST:PORT/v6.json only\n";
      res.prepare_payload();
      co_await http::async_write(stream, res, asio::use_awaitable);
      co_return;
    }
    stream.expires_never();
    auto s = std::make_shared<Session>(websocket::stream<beast::tcp_stream>(std::move(stream)));
    s->ws.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    co_await s->ws.async_accept(request, asio::use_awaitable);
    s->ws.text(true);

    // the version message first, then the broadcast
    const Json version = {{"serviceVersion", options.service_version}, {"version", 6}};
    s->queue.push_back(std::make_shared<const std::string>(version.dump()));
    sessions.push_back(s);
    clients.fetch_add(1);
    if (!started) first_client.cancel();
    asio::co_spawn(io, Writer(s), asio::detached);
    asio::co_spawn(io, Reader(s), asio::detached);
  } catch (const std::exception&) {
    // a failed handshake concerns that client only
  }
}

asio::awaitable<void> LeapService::Impl::Accept() {
  for (;;) {
    boost::system::error_code ec;
    tcp::socket socket =
        co_await acceptor.async_accept(asio::redirect_error(asio::use_awaitable, ec));
    if (ec) {
      if (ec == asio::error::operation_aborted) co_return;
      continue;
    }
    asio::co_spawn(io, Client(std::move(socket)), asio::detached);
  }
}

asio::awaitable<void> LeapService::Impl::Broadcast() {
  // the trace's clock starts with the first client
  boost::system::error_code ec;
  first_client.expires_at(asio::steady_timer::time_point::max());
  if (sessions.empty()) co_await first_client.async_wait(asio::redirect_error(asio::use_awaitable, ec));
  started = true;
  const Clock::time_point start = Clock::now();
  asio::steady_timer timer(io);
  for (long loop = 0;; ++loop) {
    for (const ServedMessage& m : messages) {
      timer.expires_at(start + std::chrono::nanoseconds(loop * period_ns + m.due));
      co_await timer.async_wait(asio::redirect_error(asio::use_awaitable, ec));
      const auto text = std::make_shared<const std::string>(Shifted(m, loop));
      for (const auto& s : sessions) {
        if (!s->open) continue;
        if (s->queue.size() >= kMaxQueued) {
          s->open = false;  // it does not read: let it go
          beast::error_code ignored;
          beast::get_lowest_layer(s->ws).socket().close(ignored);
        } else {
          s->queue.push_back(text);
        }
        s->wake.cancel();
      }
      std::erase_if(sessions, [](const auto& s) { return s->done; });
      sent.fetch_add(1);
    }
    if (!options.loop) break;
  }

  // over: every client gets the rest and a normal close, for at most 2 s
  for (const auto& s : sessions) {
    s->finish = true;
    s->wake.cancel();
  }
  const Clock::time_point give_up = Clock::now() + std::chrono::seconds(2);
  while (Clock::now() < give_up &&
         std::any_of(sessions.begin(), sessions.end(), [](const auto& s) { return !s->done; })) {
    timer.expires_after(std::chrono::milliseconds(10));
    co_await timer.async_wait(asio::redirect_error(asio::use_awaitable, ec));
  }
  io.stop();
}

asio::awaitable<void> LeapService::Impl::WatchStop() {
  asio::steady_timer timer(io);
  while (!stop.load()) {
    timer.expires_after(std::chrono::milliseconds(20));
    boost::system::error_code ec;
    co_await timer.async_wait(asio::redirect_error(asio::use_awaitable, ec));
  }
  io.stop();
}

LeapService::LeapService(std::vector<ServedMessage> messages, LeapServiceOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.messages = std::move(messages);
  m.options = std::move(options);
  if (m.messages.empty()) throw InputError("", 0, "leap-serve: nothing to serve");

  // a pass lasts to the last message plus one frame interval (the median spacing)
  std::vector<TimeNs> gaps;
  std::int64_t lo = 0, hi = 0;
  bool any = false;
  for (std::size_t i = 0; i < m.messages.size(); ++i) {
    if (i > 0 && m.messages[i].due > m.messages[i - 1].due)
      gaps.push_back(m.messages[i].due - m.messages[i - 1].due);
    const Json j = Json::parse(m.messages[i].text, nullptr, false);
    std::int64_t id = 0;
    if (IntegerField(j, "id", &id)) {
      lo = any ? std::min(lo, id) : id;
      hi = any ? std::max(hi, id) : id;
      any = true;
    }
  }
  std::sort(gaps.begin(), gaps.end());
  const TimeNs interval = gaps.empty() ? 5'000'000 : gaps[gaps.size() / 2];
  m.period_ns = m.messages.back().due + interval;
  m.id_span = any ? hi - lo + 1 : 0;

  // 127.0.0.1 only: a test bench, not a network service
  boost::system::error_code ec;
  const tcp::endpoint at(asio::ip::make_address_v4("127.0.0.1"), m.options.port);
  m.acceptor.open(at.protocol(), ec);
  if (!ec) m.acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) m.acceptor.bind(at, ec);
  if (!ec) m.acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw InputError("", 0, "cannot listen on 127.0.0.1:" + std::to_string(m.options.port) +
                                ": " + ec.message());
}

LeapService::~LeapService() {
  impl_->io.stop();
}

std::uint16_t LeapService::port() const { return impl_->acceptor.local_endpoint().port(); }

void LeapService::Run() {
  asio::co_spawn(impl_->io, impl_->Accept(), asio::detached);
  asio::co_spawn(impl_->io, impl_->Broadcast(), asio::detached);
  asio::co_spawn(impl_->io, impl_->WatchStop(), asio::detached);
  impl_->io.run();
}

void LeapService::Stop() { impl_->stop.store(true); }

long LeapService::clients() const { return impl_->clients.load(); }
long LeapService::messages_sent() const { return impl_->sent.load(); }

}  // namespace handjog::hand
