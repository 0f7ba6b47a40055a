#pragma once
// MotionRecorder: captures a demonstration in the control cycle, one sample per
// cycle of the command the safety filter sent (reference position, velocity,
// gripper). The buffer is sized once (Configure, allocates); Append is noexcept and
// allocation-free. When the buffer is full the recording stops by itself (full()
// tells).

#include <vector>

#include "core/motion.h"
#include "teach/action.h"

namespace handjog::teach {

class MotionRecorder {
 public:
  // Room for max_s seconds at period_s. Not real-time.
  void Configure(double period_s, double max_s);
  // Starts a new recording (drops what was there). Real-time safe.
  void Start() noexcept;
  // Appends this cycle's command while recording. Real-time safe.
  void Append(const JointCommand& command) noexcept;
  // Ends the recording (real-time safe); its samples stay until the next Start.
  void Stop() noexcept { recording_ = false; }

  bool recording() const { return recording_; }
  bool full() const { return size_ == samples_.size() && !samples_.empty(); }
  std::size_t size() const { return size_; }
  double period_s() const { return period_s_; }
  // The recorded samples as an action (metadata left for the caller). Not real-time.
  Action TakeAction() const;

 private:
  std::vector<ActionSample> samples_;
  std::size_t size_ = 0;
  double period_s_ = 0.004;
  bool recording_ = false;
};

}  // namespace handjog::teach
