#include "render/window_viewer.h"

#include <GLFW/glfw3.h>

#include <cstring>
#include <stdexcept>

#include "render/scene_decor.h"

namespace handjog::render {
namespace {

void OnGlfwError(int code, const char* what) { (void)code, (void)what; }

}  // namespace

WindowViewer::WindowViewer(const mjModel* m, const std::string& title, const CameraSpec& cam,
                           int width, int height, RenderQuality quality)
    : model_(m) {
  if (m == nullptr) throw std::invalid_argument("WindowViewer: model is null");
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  mjv_defaultPerturb(&perturb_);

  glfwSetErrorCallback(OnGlfwError);
  if (!glfwInit())
    throw std::runtime_error("cannot open a window: GLFW found no display (is DISPLAY set?)");
  const bool fast = quality == RenderQuality::kFast;
  glfwWindowHint(GLFW_SAMPLES, fast ? 0 : 4);
  glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    glfwTerminate();
    throw std::runtime_error("cannot open a window: GLFW could not create an OpenGL window");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);

  // the same scene as the off-screen renderer: groups 0-2 (2 = virtual walls)
  mjv_makeScene(m, &scene_, 5000);
  if (fast) {
    scene_.flags[mjRND_SHADOW] = 0;
    scene_.flags[mjRND_REFLECTION] = 0;
  }
  mjr_makeContext(m, &context_, FontScaleFor(height));
  SetViewOptions(&option_);

  // a free camera the mouse can orbit, starting where `cam` looks from
  camera_.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = cam.lookat[i];
  camera_.distance = cam.distance;
  camera_.azimuth = cam.azimuth_deg;
  camera_.elevation = cam.elevation_deg;

  glfwSetWindowUserPointer(window_, this);
  glfwSetMouseButtonCallback(window_, OnButton);
  glfwSetCursorPosCallback(window_, OnMove);
  glfwSetScrollCallback(window_, OnScroll);
}

WindowViewer::~WindowViewer() {
  if (window_ != nullptr) {
    glfwMakeContextCurrent(window_);
    mjr_freeContext(&context_);
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  mjv_freeScene(&scene_);
}

bool WindowViewer::closed() const { return glfwWindowShouldClose(window_) != 0; }

bool WindowViewer::Show(const mjModel* m, mjData* d, const HudText& hud,
                        const std::vector<SceneMarker>& markers, Image* capture,
                        const std::vector<GeomTint>& tints) {
  glfwPollEvents();
  if (closed()) return false;
  glfwMakeContextCurrent(window_);
  mjrRect viewport = {0, 0, 0, 0};
  glfwGetFramebufferSize(window_, &viewport.width, &viewport.height);
  mjv_updateScene(m, d, &option_, &perturb_, &camera_, mjCAT_ALL, &scene_);
  TintGeoms(tints, &scene_);
  AddMarkers(markers, &scene_);
  mjr_render(viewport, &scene_, &context_);
  DrawHud(hud, LayoutHud(hud, viewport.width, viewport.height, FontOf(context_)), viewport,
          context_);
  if (capture != nullptr) {
    // read the back buffer before the swap, through MuJoCo (it loaded the window's GL)
    std::vector<unsigned char> rows(static_cast<std::size_t>(viewport.width) * viewport.height * 3);
    mjr_readPixels(rows.data(), nullptr, viewport, &context_);
    capture->width = viewport.width;
    capture->height = viewport.height;
    capture->rgb.resize(rows.size());
    const std::size_t row = static_cast<std::size_t>(viewport.width) * 3;
    for (int y = 0; y < viewport.height; ++y)
      std::memcpy(capture->rgb.data() + row * y, rows.data() + row * (viewport.height - 1 - y), row);
  }
  glfwSwapBuffers(window_);
  ++frames_;
  return true;
}

void WindowViewer::OnButton(GLFWwindow* w, int, int, int) {
  auto* v = static_cast<WindowViewer*>(glfwGetWindowUserPointer(w));
  v->left_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  v->right_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  glfwGetCursorPos(w, &v->last_x_, &v->last_y_);
}

void WindowViewer::OnMove(GLFWwindow* w, double x, double y) {
  auto* v = static_cast<WindowViewer*>(glfwGetWindowUserPointer(w));
  const double dx = x - v->last_x_, dy = y - v->last_y_;
  v->last_x_ = x;
  v->last_y_ = y;
  if (!v->left_ && !v->right_) return;
  int width = 1, height = 1;
  glfwGetWindowSize(w, &width, &height);
  const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                     glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  // MuJoCo's simulate conventions: left rotates, right pans, shift = horizontal
  const int action = v->right_ ? (shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V)
                               : (shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V);
  mjv_moveCamera(v->model_, action, dx / height, dy / height, &v->scene_, &v->camera_);
}

void WindowViewer::OnScroll(GLFWwindow* w, double, double dy) {
  auto* v = static_cast<WindowViewer*>(glfwGetWindowUserPointer(w));
  mjv_moveCamera(v->model_, mjMOUSE_ZOOM, 0, -0.05 * dy, &v->scene_, &v->camera_);
}

}  // namespace handjog::render
