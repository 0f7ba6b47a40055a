#pragma once
// FrameWriter: renders the scenario's requested frames off-screen with the status
// overlay and writes them as PNG files, as a loop observer.

#include <memory>
#include <string>
#include <vector>

#include "render/image.h"
#include "render/offscreen_renderer.h"
#include "scenario/closed_loop.h"
#include "scenario/hand_view.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {

class FrameWriter final : public LoopObserver {
 public:
  // Throws InputError if the camera is not in the model; the GL context is made here.
  FrameWriter(const ScenarioSpec& spec, const backend::SimBackend& twin, std::string dir);
  void OnCycle(TimeNs now, const stack::StepResult& step, const backend::SimBackend& twin) override;
  void OnPhysicsStep(const backend::SimBackend& twin) override;
  // Draws the hands of `hands` (updated before this observer) in every frame.
  void set_hand_view(const HandView* hands) { hands_ = hands; }
  // Paths of the frames written so far, in time order.
  const std::vector<std::string>& frames() const { return frames_; }

 private:
  void RenderDue(TimeNs now, const backend::SimBackend& twin);

  const ScenarioSpec& spec_;
  std::string dir_;
  std::vector<TimeNs> times_;
  std::size_t next_ = 0;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  render::CameraSpec camera_;
  render::Image image_;
  stack::StepResult last_{};
  std::vector<std::string> frames_;
  const HandView* hands_ = nullptr;
};

// The overlay the original screen showed: where the user is and what the safety
// layer does.
render::OverlayText StatusOverlay(const std::string& title, TimeNs now,
                                  const stack::StepResult& step);

}  // namespace handjog::scenario
