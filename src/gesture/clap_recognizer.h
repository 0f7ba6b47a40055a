#pragma once
// Clap recogniser (control guide, "Clap recogniser"): a state machine over frame
// timestamps. Watching -> armed when the combined palm speed exceeds a threshold with
// both hands present -> clap if the palms come closer than a distance threshold within
// a window; otherwise back to watching. After a clap, frames are ignored for a
// refractory period, so one clap gives one event.

#include <cstdint>

#include "core/hand_frame.h"
#include "core/types.h"

namespace handjog::gesture {

// Thresholds of the clap recogniser, SI units.
struct ClapConfig {
  // Arming threshold on |v_left| + |v_right| (m/s). The thesis used 35 in its SDK's
  // per-frame units, which has no meaning here; 1.0 m/s (0.5 m/s per hand) separates
  // a deliberate clap from calm hand motion.
  double speed_threshold_mps = 1.0;
  // palm-to-palm distance below which an armed recogniser reports a clap (m)
  double distance_threshold_m = 0.050;
  // how long an armed recogniser waits for contact (s)
  double window_s = 0.4;
  // after a clap, frames are ignored this long (s)
  double refractory_s = 0.5;
};

// Throws std::invalid_argument naming the field: thresholds and window must be
// positive and finite, refractory_s non-negative and finite.
void ValidateClapConfig(const ClapConfig& config);

// One instance per frame stream; feed it accepted frames in timestamp order.
class ClapRecognizer {
 public:
  enum class State : std::uint8_t { kWatching, kArmed };

  // Default thresholds (ClapConfig{}).
  ClapRecognizer() = default;

  // Sets thresholds and resets the state machine. Throws std::invalid_argument on
  // bad values (ValidateClapConfig). Not real-time.
  void Configure(const ClapConfig& config);

  // Advances with one frame; true exactly once per clap (on the frame of contact).
  // A frame without both hands disarms. Real-time safe.
  bool Update(const HandFrame& frame) noexcept;

  // Back to watching, refractory forgotten. Real-time safe.
  void Reset() noexcept;

  State state() const { return state_; }
  const ClapConfig& config() const { return config_; }

 private:
  ClapConfig config_{};
  TimeNs window_ns_ = SecondsToNs(ClapConfig{}.window_s);
  TimeNs refractory_ns_ = SecondsToNs(ClapConfig{}.refractory_s);
  State state_ = State::kWatching;
  TimeNs armed_at_ = 0;
  bool has_clapped_ = false;
  TimeNs last_clap_ = 0;
};

}  // namespace handjog::gesture
