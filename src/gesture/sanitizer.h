#pragma once
// Frame sanity checks: the first stage after a HandSource. The sensor can report a
// chin as a finger, so every frame is judged before any recogniser sees it.

#include <cstdint>

#include "core/hand_frame.h"
#include "core/types.h"

namespace handjog::gesture {

// Why a frame was accepted or dropped. Checks run in this order; the first failing
// one names the verdict.
enum class FrameVerdict : std::uint8_t {
  kOk = 0,        // sane, accepted
  kNonFinite,     // NaN or Inf in any number of a present hand
  kAbsurd,        // physically implausible: too far, too fast, non-unit vector,
                  // grab/pinch strength outside [0, 1]
  kNotMonotonic,  // timestamp <= the previous accepted frame's timestamp
};

// Limits of a sane frame. Only present hands are judged; a frame with no hands is sane.
struct SanitizerConfig {
  // palm and fingertip positions farther than this from the device origin are absurd (m)
  double max_distance_m = 2.0;
  // palm speed |palm_velocity| above this is absurd (m/s)
  double max_palm_speed_mps = 20.0;
  // palm normal, hand direction and finger directions must have | |v| - 1 | <= this
  double unit_tolerance = 0.05;
};

// Throws std::invalid_argument naming the field if a limit is not a positive finite number.
void ValidateSanitizerConfig(const SanitizerConfig& config);

// Stateless part of the checks (kOk, kNonFinite or kAbsurd; never kNotMonotonic).
// Pure and real-time safe.
FrameVerdict CheckFrameContents(const HandFrame& frame, const SanitizerConfig& config) noexcept;

// Stateful sanitizer: the content checks plus strictly increasing timestamps against
// the last accepted frame. One instance per frame stream.
class Sanitizer {
 public:
  // Default limits (SanitizerConfig{}).
  Sanitizer() = default;

  // Sets the limits and forgets the last accepted timestamp. Throws
  // std::invalid_argument on bad limits (see ValidateSanitizerConfig). Not real-time.
  void Configure(const SanitizerConfig& config);

  // Judges one frame; on kOk remembers its timestamp as the last accepted one.
  // A rejected frame changes nothing. Real-time safe.
  FrameVerdict Check(const HandFrame& frame) noexcept;

  // Forgets the last accepted timestamp (e.g. when the source restarts). Real-time safe.
  void Reset() noexcept { has_last_ = false; }

  // Whether a frame has been accepted since Configure/Reset.
  bool has_last_accepted() const { return has_last_; }
  // Timestamp (ns, sensor clock) of the last accepted frame; meaningful if has_last_accepted().
  TimeNs last_accepted_timestamp() const { return last_timestamp_; }
  const SanitizerConfig& config() const { return config_; }

 private:
  SanitizerConfig config_{};
  bool has_last_ = false;
  TimeNs last_timestamp_ = 0;
};

}  // namespace handjog::gesture
