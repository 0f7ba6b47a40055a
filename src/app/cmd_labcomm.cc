// handjog labcomm dump FILE | --listen [HOST:]PORT
// handjog labcomm bench [--samples N]
//
// dump decodes any LabComm stream (2006, 2013, 2014, detected from the first
// bytes) into one readable line per packet. bench prints the codec's encode and decode
// time per sample and the loopback round-trip latency of the link (p50/p99).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <boost/asio.hpp>

#include "app/commands.h"
#include "app/flags.h"
#include "backend/labcomm/link_bench.h"
#include "backend/labcomm/labcomm_peer.h"
#include "core/errors.h"
#include "labcomm/codec.h"
#include "labcomm/samples.h"

namespace handjog::app {
namespace {

// prints every event the decoder has; a decoding error is bad input, thrown once as
// InputError("<source>: byte N: ...") for main to print as the one line
void DumpEvents(labcomm::StreamDecoder* d, const std::string& source) {
  labcomm::DecodeEvent ev;
  labcomm::DecodeStatus st;
  while ((st = d->Next(&ev)) == labcomm::DecodeStatus::kEvent) {
    switch (ev.kind) {
      case labcomm::DecodeEvent::Kind::kVersion:
        std::printf("%8zu  version %s%s%s\n", ev.offset, labcomm::VersionName(*d->version()),
                    *labcomm::VersionString(*d->version()) ? " " : "",
                    labcomm::VersionString(*d->version()));
        break;
      case labcomm::DecodeEvent::Kind::kDeclaration:
        std::printf("%8zu  declare 0x%02x %s\n", ev.offset, ev.index, labcomm::DeclToLc(*ev.decl).c_str());
        break;
      case labcomm::DecodeEvent::Kind::kTypeDef: {
        // DeclToLc writes `sample TYPE NAME;`: the same with the typedef keyword
        std::string lc = labcomm::DeclToLc(*ev.decl);
        lc.replace(0, lc.find(' '), "typedef");
        std::printf("%8zu  declare 0x%02x %s\n", ev.offset, ev.index, lc.c_str());
        break;
      }
      case labcomm::DecodeEvent::Kind::kSample:
        std::printf("%8zu  0x%02x %s %s\n", ev.offset, ev.index, ev.decl->name.c_str(),
                    labcomm::FormatValue(ev.decl->type, *ev.value).c_str());
        break;
      case labcomm::DecodeEvent::Kind::kSkipped:
        std::printf("%8zu  skip tag 0x%02x (%zu bytes)\n", ev.offset, ev.tag, ev.size);
        break;
    }
  }
  std::fflush(stdout);
  if (st == labcomm::DecodeStatus::kError) throw InputError(source, 0, d->error());
}

// the end of the stream: between packets, or bad input naming what was cut
void DumpEnd(labcomm::StreamDecoder* d, const std::string& source) {
  if (!d->Finish()) throw InputError(source, 0, d->error());
}

int DumpFile(const std::string& file) {
  std::error_code ec;
  // a folder given as the stream is the user's mistake, not the environment's
  if (std::filesystem::is_directory(file, ec))
    throw InputError(file, 0, "is a directory, not a file holding a LabComm stream");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, "cannot open the file");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file, 0, "cannot read the file");
  labcomm::DecoderLimits lim;
  lim.max_buffered_bytes = std::max<std::size_t>(lim.max_buffered_bytes, bytes.size());
  labcomm::StreamDecoder d(std::nullopt, lim);
  d.Feed(bytes.data(), bytes.size());
  DumpEvents(&d, file);
  DumpEnd(&d, file);
  return kExitOk;
}

int DumpListen(const std::string& where) {
  namespace asio = boost::asio;
  const backend::LinkEndpoint e = backend::ParseLinkEndpoint("listen:" + where, "--listen");
  asio::io_context io;
  boost::system::error_code ec;
  asio::ip::tcp::acceptor acceptor(io);
  const asio::ip::tcp::endpoint ep(asio::ip::make_address(e.host, ec), e.port);
  if (ec) throw InputError("--listen: '" + e.host + "' is not an IP address");
  acceptor.open(ep.protocol(), ec);
  if (!ec) acceptor.set_option(asio::ip::tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor.bind(ep, ec);
  if (!ec) acceptor.listen(1, ec);
  if (ec) throw InputError("--listen " + where + ": cannot listen: " + ec.message());
  std::printf("listening on %s:%u\n", e.host.c_str(), acceptor.local_endpoint().port());
  std::fflush(stdout);
  asio::ip::tcp::socket s(io);
  acceptor.accept(s, ec);
  if (ec) throw std::runtime_error("accept failed: " + ec.message());
  const std::string peer = s.remote_endpoint(ec).address().to_string();
  std::printf("connection from %s\n", peer.c_str());
  labcomm::StreamDecoder d;
  std::uint8_t buf[4096];
  for (;;) {
    const std::size_t n = s.read_some(asio::buffer(buf), ec);
    if (ec == asio::error::eof) break;
    if (ec) throw std::runtime_error("receive failed: " + ec.message());
    if (!d.Feed(buf, n)) throw InputError(peer, 0, d.error());
    DumpEvents(&d, peer);
  }
  // the peer closed: the same verdict on a cut stream as a file's end gets
  DumpEnd(&d, peer);
  std::printf("connection closed after %zu bytes\n", d.bytes_consumed());
  return kExitOk;
}

int Bench(int samples) {
  if (samples < 10) throw InputError("--samples: at least 10");
  std::printf("codec: time per sample (mean over %d)\n", samples);
  for (const backend::CodecTiming& t : backend::TimeCodec(samples))
    std::printf("  %-8s %-16s %3zu bytes  encode %6.0f ns  decode %6.0f ns\n",
                labcomm::VersionName(t.version), t.sample.c_str(), t.bytes, t.encode_ns, t.decode_ns);
  const std::vector<double> rtt_us = backend::TimeLoopbackRoundTrips(samples);
  std::printf("loopback round trip (LabComm 2014, joint_reference -> joint_state, %zu samples): "
              "p50 %.1f us, p99 %.1f us, max %.1f us\n",
              rtt_us.size(), backend::Percentile(rtt_us, 0.5), backend::Percentile(rtt_us, 0.99),
              *std::max_element(rtt_us.begin(), rtt_us.end()));
  return kExitOk;
}

struct LabcommArgs {
  std::string file;
  std::string listen;
  int samples = 20000;
};

}  // namespace

void AddLabcommCommand(CLI::App& app, Commands* out) {
  CLI::App* lc = app.add_subcommand("labcomm", "LabComm debugging aids");
  lc->require_subcommand(1);
  auto args = std::make_shared<LabcommArgs>();
  CLI::App* dump = lc->add_subcommand("dump", "decode a LabComm stream into readable lines");
  CLI::Option* file = dump->add_option("file", args->file, "a file holding a LabComm stream");
  CLI::Option* listen =
      dump->add_option("--listen", args->listen, "[HOST:]PORT: accept one TCP connection and decode it");
  file->excludes(listen);
  out->push_back({dump, [args] {
                    if (args->file.empty() == args->listen.empty())
                      throw InputError("labcomm dump: give either FILE or --listen PORT");
                    return args->file.empty() ? DumpListen(args->listen) : DumpFile(args->file);
                  }});
  CLI::App* bench = lc->add_subcommand("bench", "codec time per sample and loopback round-trip latency");
  bench->add_option("--samples", args->samples, "samples per measurement (default 20000)")
      ->check(CLI::Range(1, 10000000));
  out->push_back({bench, [args] { return Bench(args->samples); }});
}

}  // namespace handjog::app
