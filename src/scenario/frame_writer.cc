#include "scenario/frame_writer.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/errors.h"
#include "teleop/menu_view.h"

namespace handjog::scenario {

namespace {

const char* const kFingerNames[teleop::kMenuFingers] = {
    "L index", "L middle", "L ring", "L pinky", "R index", "R middle", "R ring", "R pinky"};

const char* SpeedName(teleop::SpeedOption s) {
  switch (s) {
    case teleop::SpeedOption::kSlow: return "slow";
    case teleop::SpeedOption::kMedium: return "medium";
    case teleop::SpeedOption::kFast: return "fast";
  }
  return "?";
}

const char* ScalingName(teleop::ImitationScaling s) {
  switch (s) {
    case teleop::ImitationScaling::kPrecise: return "precise";
    case teleop::ImitationScaling::kNormal: return "normal";
    case teleop::ImitationScaling::kBig: return "big";
  }
  return "?";
}

}  // namespace

render::OverlayText StatusOverlay(const std::string& title, TimeNs now,
                                  const stack::StepResult& step) {
  char t[64];
  std::snprintf(t, sizeof(t), "%.3f s", NsToSeconds(now));
  char scale[64];
  std::snprintf(scale, sizeof(scale), "%.2f (softener %.2f)", step.speed_scale, step.softener);
  std::string state = step.engaged ? "ENGAGED" : "disengaged (clap to start)";
  if (step.mode == teleop::TeleopMode::kIdle) state = "menu (no motion)";
  if (step.clutched) state += ", clutch";
  if (step.mode == teleop::TeleopMode::kJoint)
    state += ", joint " + std::to_string(step.joint + 1);
  render::OverlayText o;
  o.top_left = {"scenario\ntime\nmode\nstate\nspeed factor",
                title + "\n" + t + "\n" + stack::ModeName(step.mode) + "\n" + state + "\n" +
                    scale};
  // where the user is and which finger triggers which item, like the original screen
  const teleop::MenuView menu = teleop::ViewOf(step.menu, step.options, step.joint);
  std::string keys = teleop::MenuTitle(menu.id);
  std::string items;
  if (menu.id == teleop::MenuId::kActionList)
    items = "page " + std::to_string(menu.page + 1) + "/" + std::to_string(menu.page_count);
  for (int f = 0; f < teleop::kMenuFingers; ++f) {
    const teleop::MenuItem& it = menu.items[f];
    if (it.action == teleop::ItemAction::kNone) continue;
    keys += std::string("\n") + kFingerNames[f];
    items += std::string(items.empty() ? "" : "\n") + it.label + (menu.active[f] ? " [on]" : "");
  }
  if (menu.id != teleop::MenuId::kActionList) items = "\n" + items;
  o.bottom_left = {keys, items};
  // options and what the safety layer does
  const teleop::TeleopConfig& c = step.options;
  static const char* const kDims[] = {"X", "Y", "Z", "rX", "rY", "rZ"};
  std::string dims;
  for (int i = 0; i < 6; ++i)
    if (c.dimension_enabled[i]) dims += std::string(dims.empty() ? "" : " ") + kDims[i];
  const auto on = [](bool b) { return b ? "on" : "off"; };
  o.top_right = {"safety\nhands\nspeed\nscaling\nmodulation\ndimensions\nlock / plane\nthumbs",
                 std::string(SafetyCodeName(step.status.worst)) + "\n" +
                     (step.gestures.tracking ? "tracked" : "not tracked") + "\n" +
                     SpeedName(c.speed) + "\n" + ScalingName(c.scaling) + "\n" +
                     on(c.sphere_modulation) + "\n" + (dims.empty() ? "none" : dims) + "\n" +
                     on(c.single_dimension_lock) + " / " + on(c.plane_control) + "\n" +
                     on(c.thumb_gestures)};
  const char* notice = teleop::NoticeText(step.notice);
  if (notice[0] != '\0') o.bottom_right = {"notice", notice};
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
