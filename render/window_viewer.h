#pragma once
// A live window (GLFW) showing a MuJoCo state with the same scene, markers, tints
// and HUD as the off-screen renderer, and MuJoCo's usual mouse camera: left drag
// orbits, right drag pans (shift: in the horizontal plane), scroll zooms.

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "render/image.h"
#include "render/offscreen_renderer.h"

struct GLFWwindow;

namespace handjog::render {

class WindowViewer {
 public:
  // Opens a width x height window titled `title` on the current display ($DISPLAY)
  // and uploads `m`'s meshes and textures. Throws std::runtime_error when there
  // is no display or GLFW/OpenGL cannot make a window ("cannot open a window: ...").
  // The camera starts as `cam` (a fixed camera's view is copied into the free,
  // orbitable camera). Not real-time safe; one viewer per process, on the thread
  // that made it.
  // kFast leaves out shadows, reflections and multisampling: the choice beside a
  // real-time loop on a machine without a GPU (software GL shares its cores).
  WindowViewer(const mjModel* m, const std::string& title, const CameraSpec& cam = {},
               int width = 1024, int height = 768,
               RenderQuality quality = RenderQuality::kQuality);
  ~WindowViewer();
  WindowViewer(const WindowViewer&) = delete;
  WindowViewer& operator=(const WindowViewer&) = delete;

  // Draws state `d` (current positions), `markers`, `tints` and `hud` (laid out for
  // the window's current size), shows it and handles pending mouse and window
  // events. With `capture`, also reads the picture back into it (top row first).
  // Returns false once the user closed the window (nothing is drawn then).
  bool Show(const mjModel* m, mjData* d, const HudText& hud,
            const std::vector<SceneMarker>& markers, Image* capture = nullptr,
            const std::vector<GeomTint>& tints = {});
  // True once the user closed the window.
  bool closed() const;
  long frames_shown() const { return frames_; }

 private:
  static void OnButton(GLFWwindow* w, int button, int action, int mods);
  static void OnMove(GLFWwindow* w, double x, double y);
  static void OnScroll(GLFWwindow* w, double dx, double dy);

  const mjModel* model_;
  GLFWwindow* window_ = nullptr;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera camera_;
  mjvPerturb perturb_;
  bool left_ = false, right_ = false;
  double last_x_ = 0, last_y_ = 0;
  long frames_ = 0;
};

}  // namespace handjog::render
