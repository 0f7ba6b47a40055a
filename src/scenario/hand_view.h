#pragma once
// HandView: the user's hands drawn in the 3D scene where they map to. While
// engaged, the sphere held between the palms is drawn around the TCP position at
// the engaging clap (the anchor), displaced by the hands' offset from the origin
// teleop captured, mapped into the robot base frame (robot X <- sensor Z,
// Y <- sensor X, Z <- sensor Y): the arrow from the anchor to the sphere is what
// the user commands. Tracked but not engaged: grey palms around the TCP.

#include <vector>

#include "render/offscreen_renderer.h"
#include "scenario/closed_loop.h"

namespace handjog::scenario {

class HandView final : public LoopObserver {
 public:
  explicit HandView(const stack::ControlStack& stack) : stack_(stack) { markers_.reserve(8); }
  void OnCycle(TimeNs now, const stack::StepResult& step, const backend::SimBackend& twin) override;
  // The markers for the latest cycle (world frame; the robot base is the world
  // origin in the lab cell).
  const std::vector<render::SceneMarker>& markers() const { return markers_; }

 private:
  const stack::ControlStack& stack_;
  std::vector<render::SceneMarker> markers_;
  Vector3d anchor_ = Vector3d::Zero();
  bool was_engaged_ = false;
};

// Sensor-frame displacement (m) -> robot base frame (m), the control guide's mapping.
Vector3d SensorToRobot(const Vector3d& d);

}  // namespace handjog::scenario
