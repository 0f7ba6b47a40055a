#pragma once
// HandSource: where the control cycle's hand frames come from (a trace, a
// recording, a live tracker). Poll is real-time safe: it never blocks or allocates.

#include "core/hand_frame.h"

namespace handjog::hand {

class HandSource {
 public:
  virtual ~HandSource() = default;
  // The newest frame with timestamp <= now, if it is newer than the last one
  // returned: writes it to *out and returns true; otherwise returns false.
  virtual bool Poll(TimeNs now, HandFrame* out) noexcept = 0;
};

}  // namespace handjog::hand
