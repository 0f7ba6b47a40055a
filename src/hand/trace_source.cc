#include "hand/trace_source.h"

namespace handjog::hand {

bool TraceSource::Poll(TimeNs now, HandFrame* out) noexcept {
  // skip every frame that is due; hand out only the newest of them
  const std::size_t n = trace_.frames.size();
  const std::size_t before = next_;
  while (next_ < n && start_ + trace_.frames[next_].timestamp <= now) ++next_;
  if (next_ == before) return false;
  *out = trace_.frames[next_ - 1];
  return true;
}

}  // namespace handjog::hand
