// libFuzzer target: arbitrary bytes, in arbitrary chunks, into the LabComm stream
// decoder. It must never crash, hang or grow without bound, and after an error it
// must stay in error. The first byte picks the expected version (or detection) and
// the chunk size, so the fuzzer explores both the version check and reassembly.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>

#include "labcomm/codec.h"
#include "labcomm/types.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace handjog::labcomm;
  if (size == 0) return 0;
  const uint8_t mode = data[0];
  std::optional<Version> expect;
  switch (mode & 7) {
    case 1: expect = Version::k2006; break;
    case 2: expect = Version::k2013; break;
    case 3: expect = Version::k2014Pre; break;
    case 4: expect = Version::k2014; break;
    default: break;
  }
  const std::size_t chunk = 1 + (mode >> 3);
  DecoderLimits lim;
  lim.max_packet_bytes = 4096;
  lim.max_buffered_bytes = 8192;
  StreamDecoder d(expect, lim);
  DecodeEvent ev;
  bool failed = false;
  for (std::size_t i = 1; i < size && !failed; i += chunk) {
    const std::size_t n = i + chunk <= size ? chunk : size - i;
    if (!d.Feed(data + i, n)) break;
    DecodeStatus st;
    while ((st = d.Next(&ev)) == DecodeStatus::kEvent) {
      // touch what an event points to, so the sanitizers see bad pointers
      if (ev.kind == DecodeEvent::Kind::kSample) {
        if (!ev.decl || !ev.value) std::abort();
        (void)FormatValue(ev.decl->type, *ev.value);
      }
      if (ev.kind == DecodeEvent::Kind::kDeclaration && !ev.decl) std::abort();
    }
    if (st == DecodeStatus::kError) {
      failed = true;
      if (d.error().empty() || d.Next(&ev) != DecodeStatus::kError) std::abort();
    }
  }
  return 0;
}
