#include "scenario/hand_view.h"

namespace handjog::scenario {
namespace {

render::SceneMarker Ball(const Vector3d& p, double radius, std::array<float, 4> rgba) {
  render::SceneMarker m;
  for (int i = 0; i < 3; ++i) m.from[i] = p[i];
  m.radius = radius;
  for (int i = 0; i < 4; ++i) m.rgba[i] = rgba[i];
  return m;
}

render::SceneMarker Capsule(const Vector3d& a, const Vector3d& b, double radius,
                            std::array<float, 4> rgba) {
  render::SceneMarker m = Ball(a, radius, rgba);
  m.shape = render::SceneMarker::Shape::kCapsule;
  for (int i = 0; i < 3; ++i) m.to[i] = b[i];
  return m;
}

// translucent, and the palms small: at a failing moment the gripper, its tint and
// the contacts must show through the hands drawn around it
constexpr std::array<float, 4> kLeft = {0.2f, 0.45f, 1.0f, 0.55f};
constexpr std::array<float, 4> kRight = {1.0f, 0.55f, 0.1f, 0.55f};
constexpr std::array<float, 4> kSphere = {0.3f, 0.9f, 0.4f, 0.1f};
constexpr std::array<float, 4> kArrow = {0.1f, 0.8f, 0.2f, 0.8f};
constexpr std::array<float, 4> kIdle = {0.6f, 0.6f, 0.6f, 0.4f};
constexpr double kPalmRadius = 0.018;  // m

}  // namespace

Vector3d SensorToRobot(const Vector3d& d) { return {d.z(), d.x(), d.y()}; }

void HandView::OnCycle(TimeNs, const stack::StepResult& step, const backend::SimBackend& twin) {
  markers_.clear();
  const mjtNum* tcp = twin.data()->site_xpos + 3 * twin.tcp_site();
  const Vector3d tcp_pos(tcp[0], tcp[1], tcp[2]);
  if (step.engaged && !was_engaged_) anchor_ = tcp_pos;
  was_engaged_ = step.engaged;
  const handjog::Sphere& s = step.gestures.sphere;
  if (!step.gestures.tracking || !s.valid) return;

  // the palms lie across the sensor's x axis, i.e. along the robot's y axis
  const Vector3d half = SensorToRobot(Vector3d(0.5 * s.size, 0, 0));
  if (step.engaged) {
    const Vector3d c = anchor_ + SensorToRobot(s.center - stack_.teleop().origin_center());
    markers_.push_back(Ball(anchor_, 0.012, kArrow));
    markers_.push_back(Capsule(anchor_, c, 0.005, kArrow));
    markers_.push_back(Ball(c, 0.5 * s.size, kSphere));
    markers_.push_back(Ball(c - half, kPalmRadius, kLeft));
    markers_.push_back(Ball(c + half, kPalmRadius, kRight));
  } else {
    markers_.push_back(Ball(tcp_pos - half, kPalmRadius, kIdle));
    markers_.push_back(Ball(tcp_pos + half, kPalmRadius, kIdle));
    markers_.push_back(Capsule(tcp_pos - half, tcp_pos + half, 0.004, kIdle));
  }
}

}  // namespace handjog::scenario
