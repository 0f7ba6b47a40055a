#include "backend/labcomm/link_bench.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <thread>

#include "backend/labcomm/labcomm_peer.h"
#include "labcomm/samples.h"

namespace handjog::backend {
namespace {

using Clock = std::chrono::steady_clock;

double NsPer(Clock::duration d, int n) {
  return std::chrono::duration<double, std::nano>(d).count() / static_cast<double>(n);
}

}  // namespace

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

std::vector<CodecTiming> TimeCodec(int samples) {
  const labcomm::ProjectSamples& s = labcomm::Samples();
  std::vector<CodecTiming> out;
  for (labcomm::Version v : {labcomm::Version::k2014, labcomm::Version::k2013, labcomm::Version::k2006}) {
    for (const labcomm::SampleDecl* decl : {&s.leap2extctrl, &s.joint_reference}) {
      const labcomm::Encoder e(v);
      std::vector<std::uint8_t> head;
      e.Header(&head);
      e.Declare(0x40, *decl, &head);
      labcomm::StreamDecoder d(v);
      d.Feed(head.data(), head.size());
      labcomm::DecodeEvent ev;
      while (d.Next(&ev) == labcomm::DecodeStatus::kEvent) {
      }
      labcomm::Value value = labcomm::MakeValue(decl->type);
      // one sample per control cycle into a reused buffer, as the link does
      std::vector<std::uint8_t> one;
      one.reserve(1024);
      std::vector<std::uint8_t> stream;  // every sample, for the decode pass
      std::vector<std::size_t> ends;
      stream.reserve(256 * static_cast<std::size_t>(samples));
      ends.reserve(static_cast<std::size_t>(samples));
      std::size_t encoded = 0;
      const Clock::time_point t0 = Clock::now();
      for (int i = 0; i < samples; ++i) {
        value.items[0].items[0].real = i;
        one.clear();
        e.Sample(0x40, decl->type, value, &one);
        encoded += one.size();
      }
      const Clock::duration encode = Clock::now() - t0;
      for (int i = 0; i < samples; ++i) {  // the same samples again, kept (not timed)
        value.items[0].items[0].real = i;
        e.Sample(0x40, decl->type, value, &stream);
        ends.push_back(stream.size());
      }
      if (encoded != stream.size()) throw std::runtime_error("the codec benchmark encoded unevenly");
      // decode: fed one sample's bytes at a time, as they arrive from the socket
      double checksum = 0.0;
      int decoded = 0;
      std::size_t at = 0;
      const Clock::time_point t2 = Clock::now();
      for (const std::size_t end : ends) {
        if (!d.Feed(stream.data() + at, end - at)) break;
        at = end;
        while (d.Next(&ev) == labcomm::DecodeStatus::kEvent)
          if (ev.value) checksum += ev.value->items[0].items[0].real, ++decoded;
      }
      const Clock::time_point t3 = Clock::now();
      const double expected = 0.5 * static_cast<double>(samples) * (samples - 1);
      if (decoded != samples || checksum != expected)
        throw std::runtime_error("the codec benchmark decoded " + std::to_string(decoded) + " of " +
                                 std::to_string(samples) + " samples");
      out.push_back({v, decl->name, one.size(), NsPer(encode, samples), NsPer(t3 - t2, samples)});
    }
  }
  return out;
}

std::vector<double> TimeLoopbackRoundTrips(int samples) {
  const labcomm::ProjectSamples& s = labcomm::Samples();
  PeerConfig a;
  a.endpoint = LinkEndpoint{true, "127.0.0.1", 0};
  a.send = s.joint_reference;
  a.receive = s.joint_state;
  a.timeout_s = 0;
  LabcommPeer controller(a);
  PeerConfig b = a;
  b.endpoint = LinkEndpoint{false, "127.0.0.1", controller.port()};
  std::swap(b.send, b.receive);
  std::atomic<bool> done{false};
  std::thread echo([b, samples, &done] {
    LabcommPeer robot(b);
    if (!robot.WaitConnected(2.0)) return;
    for (int i = 0; i < samples; ++i) {
      if (!robot.WaitNext(2.0)) return;
      robot.Send(robot.outgoing());
    }
    // keep the connection until the last answer has been read
    while (!done.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  std::vector<double> rtt_us;
  rtt_us.reserve(static_cast<std::size_t>(samples));
  if (controller.WaitConnected(2.0)) {
    for (int i = 0; i < samples; ++i) {
      const Clock::time_point t0 = Clock::now();
      if (!controller.Send(controller.outgoing()) || !controller.WaitNext(2.0)) break;
      rtt_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
  }
  done.store(true);
  echo.join();
  if (static_cast<int>(rtt_us.size()) != samples)
    throw std::runtime_error("the loopback link broke after " + std::to_string(rtt_us.size()) +
                             " round trips");
  return rtt_us;
}

}  // namespace handjog::backend
