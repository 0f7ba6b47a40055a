#include "scenario/video_observer.h"

#include "core/errors.h"
#include "scenario/frame_writer.h"

namespace handjog::scenario {

VideoObserver::VideoObserver(const ScenarioSpec& spec, const backend::SimBackend& twin,
                             std::string path, TimeNs end, const HandView* hands, int fps)
    : spec_(spec), hands_(hands), end_(end), frame_period_(SecondsToNs(1.0 / fps)) {
  if (spec.render.camera != "free") {
    if (mj_name2id(twin.model(), mjOBJ_CAMERA, spec.render.camera.c_str()) < 0)
      throw InputError(spec.file, 0, "render camera '" + spec.render.camera + "' is not in " + spec.cell);
    camera_.fixed_camera = spec.render.camera;
  }
  renderer_ = std::make_unique<render::OffscreenRenderer>(
      twin.model(), spec.render.width, spec.render.height, render::RenderQuality::kFast);
  writer_ = std::make_unique<render::VideoWriter>(std::move(path), spec.render.width,
                                                  spec.render.height, fps);
}

void VideoObserver::OnCycle(TimeNs now, const stack::StepResult& step,
                            const backend::SimBackend& twin) {
  last_ = step;
  RenderDue(now, twin);
}

void VideoObserver::OnPhysicsStep(const backend::SimBackend& twin) { RenderDue(twin.time(), twin); }

void VideoObserver::RenderDue(TimeNs now, const backend::SimBackend& twin) {
  static const std::vector<render::SceneMarker> kNone;
  while (next_ * frame_period_ <= now && next_ * frame_period_ < end_) {
    // the renderer needs mutable data for its scene update; nothing physical changes
    auto& sim = const_cast<backend::SimBackend&>(twin);
    renderer_->Render(sim.model(), sim.mutable_data(), camera_,
                      StatusOverlay(spec_.name, now, last_), hands_ ? hands_->markers() : kNone,
                      &image_);
    writer_->AddFrame(image_);
    ++next_;
  }
}

std::string VideoObserver::Finish() {
  writer_->Close();
  return writer_->path();
}

}  // namespace handjog::scenario
