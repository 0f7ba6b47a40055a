#pragma once
// The gesture stage of a control cycle: sanitizer plus every recogniser, turning the
// latest hand frame (if any) into one cycle's Gestures.

#include <array>
#include <cstdint>

#include "core/gestures.h"
#include "core/hand_frame.h"
#include "gesture/clap_recognizer.h"
#include "gesture/fist_detector.h"
#include "gesture/sanitizer.h"
#include "gesture/tap_detector.h"
#include "gesture/thumb_shift_detector.h"

namespace handjog::gesture {

// Every threshold of the gesture stage.
struct GestureConfig {
  SanitizerConfig sanitizer;
  ClapConfig clap;
  FistConfig fist;
  TapConfig tap;
  ThumbShiftConfig thumb_shift;
};

// Throws std::invalid_argument naming the first bad field of any part.
void ValidateGestureConfig(const GestureConfig& config);

// One instance per frame stream. Configure, then Update once per control cycle.
class GestureRecognizer {
 public:
  // Default thresholds (GestureConfig{}), nothing seen yet.
  GestureRecognizer() = default;

  // Sets every threshold and resets all state, counters and the output. Throws
  // std::invalid_argument on a bad value (ValidateGestureConfig). Not real-time.
  void Configure(const GestureConfig& config);

  // One control cycle. `fresh_frame` is the frame that arrived since the last cycle,
  // or nullptr if none did. A frame the sanitizer rejects is counted in
  // dropped_frames(), sets last_verdict() and otherwise acts like nullptr: events
  // (clap, tap) are cleared, frame_fresh is false, states (fists, thumbs, tracking,
  // sphere) keep their last value. An accepted frame sets frame_fresh, tracking (both
  // hands present), the sphere and every recogniser's output. The reference stays
  // valid until the next Update or Configure. noexcept, allocation-free: real-time safe.
  const Gestures& Update(const HandFrame* fresh_frame) noexcept;

  // The output of the last Update (Gestures{} before the first).
  const Gestures& gestures() const { return out_; }
  // Verdict on the last non-null frame given to Update (kOk before any).
  FrameVerdict last_verdict() const { return last_verdict_; }
  // Frames rejected by the sanitizer since Configure.
  std::uint64_t dropped_frames() const { return dropped_; }
  const GestureConfig& config() const { return config_; }

 private:
  GestureConfig config_{};
  Sanitizer sanitizer_;
  ClapRecognizer clap_;
  std::array<FistDetector, 2> fist_{};
  TapDetector tap_;
  std::array<ThumbShiftDetector, 2> thumb_{};
  Gestures out_{};
  FrameVerdict last_verdict_ = FrameVerdict::kOk;
  std::uint64_t dropped_ = 0;
};

}  // namespace handjog::gesture
