#include "gesture/gesture_recognizer.h"

#include "gesture/sphere.h"

namespace handjog::gesture {

void ValidateGestureConfig(const GestureConfig& config) {
  ValidateSanitizerConfig(config.sanitizer);
  ValidateClapConfig(config.clap);
  ValidateFistConfig(config.fist);
  ValidateTapConfig(config.tap);
  ValidateThumbShiftConfig(config.thumb_shift);
}

void GestureRecognizer::Configure(const GestureConfig& config) {
  ValidateGestureConfig(config);
  config_ = config;
  sanitizer_.Configure(config.sanitizer);
  clap_.Configure(config.clap);
  for (FistDetector& f : fist_) f.Configure(config.fist);
  tap_.Configure(config.tap);
  for (ThumbShiftDetector& t : thumb_) t.Configure(config.thumb_shift);
  out_ = Gestures{};
  last_verdict_ = FrameVerdict::kOk;
  dropped_ = 0;
}

const Gestures& GestureRecognizer::Update(const HandFrame* fresh_frame) noexcept {
  // events last one cycle; states carry over
  out_.frame_fresh = false;
  out_.clap = false;
  out_.tap = -1;
  if (fresh_frame == nullptr) return out_;

  // an insane frame is dropped and counted
  const HandFrame& f = *fresh_frame;
  last_verdict_ = sanitizer_.Check(f);
  if (last_verdict_ != FrameVerdict::kOk) {
    ++dropped_;
    return out_;
  }

  // every recogniser sees the accepted frame; taps need this frame's fist states
  out_.frame_fresh = true;
  out_.frame_timestamp = f.timestamp;
  out_.tracking = f.both_present();
  // each hand's angles once: the sphere's rotation is their mean
  for (int side = 0; side < 2; ++side)
    out_.hand_rotation[side] =
        f.hands[side].present ? HandAngles(f.hands[side]) : Vector3d::Zero();
  out_.sphere = SphereFromAngles(f, out_.hand_rotation[0], out_.hand_rotation[1]);
  out_.clap = clap_.Update(f);
  out_.left_fist = fist_[0].Update(f.left());
  out_.right_fist = fist_[1].Update(f.right());
  out_.tap = tap_.Update(f, out_.left_fist, out_.right_fist);
  out_.left_thumb_shift = thumb_[0].Update(f.left());
  out_.right_thumb_shift = thumb_[1].Update(f.right());
  return out_;
}

}  // namespace handjog::gesture
