#pragma once
// A HandSource replaying an expanded Trace on the caller's clock: Poll(now) hands out
// the newest frame with start + timestamp <= now, once. Real-time safe: it copies one
// frame and never allocates; O(1) amortised (each frame is stepped over once). A
// clock that goes back returns nothing until it passes the last frame returned.

#include <cstddef>

#include "hand/hand_source.h"
#include "hand/trace.h"

namespace handjog::hand {

class TraceSource final : public HandSource {
 public:
  // The trace must outlive the source. `start` is the clock time of the trace's t = 0.
  explicit TraceSource(const Trace& trace, TimeNs start = 0) : trace_(trace), start_(start) {}
  bool Poll(TimeNs now, HandFrame* out) noexcept override;

 private:
  const Trace& trace_;
  TimeNs start_;
  std::size_t next_ = 0;
};

}  // namespace handjog::hand
