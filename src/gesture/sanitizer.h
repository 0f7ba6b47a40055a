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

// Stateless part of the checks (kOk, kNonFinite or kAbsurd; never kNotMonotonic),
// written plainly: the definition the Sanitizer's quicker check must equal.
// Pure and real-time safe.
FrameVerdict CheckFrameContents(const HandFrame& frame, const SanitizerConfig& config) noexcept;

namespace internal {

// The limits as bounds on squared norms, exact: for every non-negative double s,
//   std::sqrt(s) <= max_distance_m            <=> s <= distance_sq
//   std::sqrt(s) <= max_palm_speed_mps        <=> s <= speed_sq
//   std::abs(std::sqrt(s) - 1) <= unit_tolerance <=> unit_lo_sq <= s <= unit_hi_sq
// (a vector's norm() is the sqrt of its squaredNorm(); sqrt and the subtraction are
// correctly rounded, hence monotone, so each side holds on an interval of s found by
// bisection over the doubles). NaN and +inf satisfy none of the right-hand sides.
struct SquaredLimits {
  double distance_sq = 0.0;
  double speed_sq = 0.0;
  double unit_lo_sq = 0.0;
  double unit_hi_sq = 0.0;
};

// Not real-time (a few hundred square roots); config as ValidateSanitizerConfig accepts.
SquaredLimits SquareLimits(const SanitizerConfig& config) noexcept;

// True only for a present hand that is finite and plausible (CheckFrameContents would
// find nothing wrong with it), by squared norms: one pass, no square root. False says
// only "look closer". Real-time safe.
bool QuickSaneHand(const Hand& hand, const SquaredLimits& limits) noexcept;

}  // namespace internal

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
  // A rejected frame changes nothing. The verdict is CheckFrameContents' (then the
  // timestamp's): hands that pass internal::QuickSaneHand need no other check, and a
  // frame with one that does not is judged by CheckFrameContents. Real-time safe.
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
  internal::SquaredLimits limits_ = internal::SquareLimits(SanitizerConfig{});
  bool has_last_ = false;
  TimeNs last_timestamp_ = 0;
};

}  // namespace handjog::gesture
