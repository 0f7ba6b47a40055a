#include "scenario/live_view.h"

#include <thread>

#include "scenario/frame_writer.h"

namespace handjog::scenario {

LiveView::LiveView(const backend::SimBackend& twin, const HandView* hands, LiveViewOptions options)
    : hands_(hands), options_(std::move(options)), period_(SecondsToNs(1.0 / options_.fps)) {
  viewer_ = std::make_unique<render::WindowViewer>(twin.model(), options_.title,
                                                   render::CameraSpec{}, options_.width,
                                                   options_.height);
}

void LiveView::OnCycle(TimeNs now, const stack::StepResult& step, const backend::SimBackend& twin) {
  if (closed_ || now < next_) return;
  next_ = now + period_;
  // keep sim time at `speed` x wall time
  if (options_.pace) {
    if (!started_) start_ = std::chrono::steady_clock::now(), started_ = true;
    std::this_thread::sleep_until(
        start_ + std::chrono::nanoseconds(static_cast<long>(static_cast<double>(now) / options_.speed)));
  }
  static const std::vector<render::SceneMarker> kNone;
  auto& sim = const_cast<backend::SimBackend&>(twin);  // scene update only reads
  closed_ = !viewer_->Show(sim.model(), sim.mutable_data(), StatusOverlay(options_.title, now, step),
                           hands_ ? hands_->markers() : kNone,
                           options_.capture ? &last_frame_ : nullptr);
}

}  // namespace handjog::scenario
