#pragma once
// The LabComm figures `handjog labcomm bench` prints and `handjog bench` records:
// the codec's time per sample (encode, then decode, separately) and the loopback
// round trip of one command sample answered by one feedback sample over real TCP.
// Measurements only; nothing here is asserted by a test.

#include <cstddef>
#include <string>
#include <vector>

#include "labcomm/codec.h"

namespace handjog::backend {

struct CodecTiming {
  labcomm::Version version = labcomm::Version::k2014;
  std::string sample;         // leap2extctrl, joint_reference
  std::size_t bytes = 0;      // one encoded sample (id, length where the version has one, data)
  double encode_ns = 0.0;     // mean per sample
  double decode_ns = 0.0;     // mean per sample, through the stream decoder
};

// Every version x {leap2extctrl, joint_reference}, `samples` of each.
std::vector<CodecTiming> TimeCodec(int samples);

// `samples` round trips (LabComm 2014: joint_reference out, joint_state back from an
// echoing peer on a thread), in microseconds, in order. Throws std::runtime_error
// when the loopback link cannot be made or breaks.
std::vector<double> TimeLoopbackRoundTrips(int samples);

double Percentile(std::vector<double> v, double p);

}  // namespace handjog::backend
