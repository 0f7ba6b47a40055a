#include "teach/motion_recorder.h"

#include <cmath>
#include <stdexcept>

namespace handjog::teach {

void MotionRecorder::Configure(double period_s, double max_s) {
  if (!(period_s > 0.0) || !(max_s > 0.0))
    throw std::invalid_argument("recorder period and length must be positive");
  period_s_ = period_s;
  samples_.assign(static_cast<std::size_t>(std::ceil(max_s / period_s)) + 1, ActionSample{});
  size_ = 0;
  recording_ = false;
}

void MotionRecorder::Start() noexcept {
  size_ = 0;
  recording_ = !samples_.empty();
}

void MotionRecorder::Append(const JointCommand& c) noexcept {
  if (!recording_) return;
  ActionSample& s = samples_[size_];
  s.t = static_cast<double>(size_) * period_s_;
  s.q = c.position;
  s.qd = c.velocity;
  s.gripper = c.gripper;
  if (++size_ == samples_.size()) recording_ = false;
}

Action MotionRecorder::TakeAction() const {
  Action a;
  a.period_s = period_s_;
  a.samples.assign(samples_.begin(), samples_.begin() + static_cast<long>(size_));
  return a;
}

}  // namespace handjog::teach
