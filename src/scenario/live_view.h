#pragma once
// LiveView: a loop observer that shows the twin in a window (render/window_viewer.h)
// with the status overlay and the hands, about 30 times a second of sim time. It
// can pace a simulated loop to the wall clock (handjog view); a live loop that
// keeps its own wall-clock deadlines leaves pacing off.

#include <chrono>
#include <memory>
#include <string>

#include "render/window_viewer.h"
#include "scenario/closed_loop.h"
#include "scenario/hand_view.h"

namespace handjog::scenario {

struct LiveViewOptions {
  std::string title = "handjog";
  bool pace = true;       // sleep so sim time runs at `speed` x wall time
  double speed = 1.0;     // > 0
  double fps = 30.0;      // frames per second of sim time
  int width = 1024;
  int height = 768;
  bool capture = false;   // keep the last frame (last_frame())
};

class LiveView final : public LoopObserver {
 public:
  // Opens the window; throws std::runtime_error when there is no display.
  // `hands` may be null.
  LiveView(const backend::SimBackend& twin, const HandView* hands, LiveViewOptions options);
  void OnCycle(TimeNs now, const stack::StepResult& step, const backend::SimBackend& twin) override;
  long frames_shown() const { return viewer_->frames_shown(); }
  bool closed() const { return closed_; }
  const render::Image& last_frame() const { return last_frame_; }

 private:
  const HandView* hands_;
  LiveViewOptions options_;
  std::unique_ptr<render::WindowViewer> viewer_;
  std::chrono::steady_clock::time_point start_;
  bool started_ = false;
  bool closed_ = false;
  TimeNs next_ = 0;
  TimeNs period_;
  render::Image last_frame_;
};

}  // namespace handjog::scenario
