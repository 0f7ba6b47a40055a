#include "scenario/frame_writer.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/errors.h"

namespace handjog::scenario {

render::OverlayText StatusOverlay(const std::string& title, TimeNs now,
                                  const stack::StepResult& step) {
  char t[64];
  std::snprintf(t, sizeof(t), "%.3f s", NsToSeconds(now));
  char scale[64];
  std::snprintf(scale, sizeof(scale), "%.2f", step.speed_scale);
  render::OverlayText o;
  o.top_left = {"scenario\ntime\nmode\nstate\nspeed factor",
                title + "\n" + t + "\n" + stack::ModeName(step.mode) + "\n" +
                    (step.engaged ? "ENGAGED" : "disengaged (clap to start)") + "\n" + scale};
  o.top_right = {"safety", std::string(SafetyCodeName(step.status.worst))};
  o.bottom_left = {"hands", step.gestures.tracking ? "tracked" : "not tracked"};
  return o;
}

FrameWriter::FrameWriter(const ScenarioSpec& spec, const backend::SimBackend& twin,
                         std::string dir)
    : spec_(spec), dir_(std::move(dir)) {
  for (double t : spec.render.times_s) times_.push_back(SecondsToNs(t));
  std::sort(times_.begin(), times_.end());
  if (spec.render.camera != "free") {
    if (mj_name2id(twin.model(), mjOBJ_CAMERA, spec.render.camera.c_str()) < 0)
      throw InputError(spec.file, 0, "render camera '" + spec.render.camera + "' is not in " + spec.cell);
    camera_.fixed_camera = spec.render.camera;
  }
  renderer_ = std::make_unique<render::OffscreenRenderer>(twin.model(), spec.render.width,
                                                          spec.render.height);
}

void FrameWriter::OnCycle(TimeNs now, const stack::StepResult& step,
                          const backend::SimBackend& twin) {
  last_ = step;
  RenderDue(now, twin);
}

void FrameWriter::OnPhysicsStep(const backend::SimBackend& twin) { RenderDue(twin.time(), twin); }

void FrameWriter::RenderDue(TimeNs now, const backend::SimBackend& twin) {
  while (next_ < times_.size() && times_[next_] <= now) {
    // the renderer needs mutable data for its scene update; nothing physical changes
    auto& sim = const_cast<backend::SimBackend&>(twin);
    static const std::vector<render::SceneMarker> kNoMarkers;
    renderer_->Render(sim.model(), sim.mutable_data(), camera_,
                      StatusOverlay(spec_.name, now, last_),
                      hands_ != nullptr ? hands_->markers() : kNoMarkers, &image_);
    char name[64];
    std::snprintf(name, sizeof(name), "frame_%08.3fs.png", NsToSeconds(times_[next_]));
    const std::string path = (std::filesystem::path(dir_) / name).string();
    render::WritePng(path, image_);
    frames_.push_back(path);
    ++next_;
  }
}

}  // namespace handjog::scenario
