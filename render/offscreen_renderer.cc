#include "render/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "render/scene_decor.h"

namespace handjog::render {
OffscreenRenderer::OffscreenRenderer(const mjModel* m, int width, int height,
                                     RenderQuality quality)
    : width_(width), height_(height) {
  // check the arguments
  if (m == nullptr) {
    throw std::invalid_argument("OffscreenRenderer: model is null");
  }
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("OffscreenRenderer: image size " + std::to_string(width) +
                                "x" + std::to_string(height) + " is not positive");
  }
  ngeom_ = m->ngeom;
  nmesh_ = m->nmesh;
  ntex_ = m->ntex;
  ncam_ = m->ncam;

  // the visualiser structs are plain C: give them MuJoCo's defaults first, so the
  // destructor is safe whatever happens below
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  mjv_defaultPerturb(&perturb_);

  // create the software GL context: RGBA window buffer, 24-bit depth, 8-bit stencil
  gl_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (gl_ == nullptr) {
    throw std::runtime_error(
        "OffscreenRenderer: OSMesaCreateContextExt failed (is libOSMesa from Mesa "
        "installed and working?)");
  }
  osmesa_buffer_.resize(static_cast<std::size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(gl_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(gl_);
    gl_ = nullptr;
    throw std::runtime_error("OffscreenRenderer: OSMesaMakeCurrent failed for a " +
                             std::to_string(width) + "x" + std::to_string(height) +
                             " buffer");
  }

  // upload meshes, textures and fonts; mjr_makeContext sizes the offscreen
  // framebuffer (and its multisampling) from the model, so enlarge it, or turn
  // multisampling off for the fast quality, on a copy
  const bool fast = quality == RenderQuality::kFast;
  if (m->vis.global.offwidth >= width && m->vis.global.offheight >= height &&
      (!fast || m->vis.quality.offsamples == 0)) {
    mjr_makeContext(m, &context_, FontScaleFor(height));
  } else {
    mjModel* copy = mj_copyModel(nullptr, m);
    if (copy == nullptr) {
      OSMesaDestroyContext(gl_);
      gl_ = nullptr;
      throw std::runtime_error("OffscreenRenderer: could not copy the model to enlarge "
                               "its offscreen buffer");
    }
    copy->vis.global.offwidth = std::max(copy->vis.global.offwidth, width);
    copy->vis.global.offheight = std::max(copy->vis.global.offheight, height);
    if (fast) copy->vis.quality.offsamples = 0;
    mjr_makeContext(copy, &context_, FontScaleFor(height));
    mj_deleteModel(copy);
  }

  // render into the offscreen framebuffer, and check it is there and big enough
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < width ||
      context_.offHeight < height) {
    const std::string got =
        std::to_string(context_.offWidth) + "x" + std::to_string(context_.offHeight);
    mjr_freeContext(&context_);
    OSMesaDestroyContext(gl_);
    gl_ = nullptr;
    throw std::runtime_error("OffscreenRenderer: could not get a " + std::to_string(width) +
                             "x" + std::to_string(height) +
                             " offscreen framebuffer from OpenGL (got " + got + ")");
  }

  // abstract scene, big enough for the lab cell plus decorations
  mjv_makeScene(m, &scene_, 5000);
  if (fast) {
    scene_.flags[mjRND_SHADOW] = 0;
    scene_.flags[mjRND_REFLECTION] = 0;
  }

  // visible groups, contacts
  SetViewOptions(&option_);

  // scratch for the read-back, so Render does not allocate
  readback_.resize(static_cast<std::size_t>(width) * height * 3);
}

OffscreenRenderer::~OffscreenRenderer() {
  // GL objects are freed in their own context
  if (gl_ != nullptr) {
    MakeCurrent();
    mjr_freeContext(&context_);
    OSMesaDestroyContext(gl_);
  }
  mjv_freeScene(&scene_);
}

void OffscreenRenderer::MakeCurrent() {
  OSMesaMakeCurrent(gl_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_);
}

HudLayout OffscreenRenderer::Layout(const HudText& hud) const {
  return LayoutHud(hud, width_, height_, FontOf(context_));
}

void OffscreenRenderer::Render(const mjModel* m, mjData* d, const CameraSpec& cam,
                               const HudText& hud, Image* out) {
  static const std::vector<SceneMarker> kNoMarkers;
  static const std::vector<GeomTint> kNoTints;
  Render(m, d, cam, hud, kNoMarkers, kNoTints, out);
}

void OffscreenRenderer::Render(const mjModel* m, mjData* d, const CameraSpec& cam,
                               const HudText& hud, const std::vector<SceneMarker>& markers,
                               Image* out) {
  static const std::vector<GeomTint> kNoTints;
  Render(m, d, cam, hud, markers, kNoTints, out);
}

void OffscreenRenderer::Render(const mjModel* m, mjData* d, const CameraSpec& cam,
                               const HudText& hud, const std::vector<SceneMarker>& markers,
                               const std::vector<GeomTint>& tints, Image* out) {
  // check the arguments
  if (m == nullptr || d == nullptr || out == nullptr) {
    throw std::invalid_argument("OffscreenRenderer::Render: null model, data or image");
  }
  if (m->ngeom != ngeom_ || m->nmesh != nmesh_ || m->ntex != ntex_ || m->ncam != ncam_) {
    throw std::invalid_argument(
        "OffscreenRenderer::Render: model differs from the one the renderer was built for");
  }

  // set up the camera
  if (cam.fixed_camera.empty()) {
    camera_.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = cam.lookat[i];
    camera_.distance = cam.distance;
    camera_.azimuth = cam.azimuth_deg;
    camera_.elevation = cam.elevation_deg;
  } else {
    const int id = mj_name2id(m, mjOBJ_CAMERA, cam.fixed_camera.c_str());
    if (id < 0) {
      throw std::invalid_argument("OffscreenRenderer::Render: model has no camera named '" +
                                  cam.fixed_camera + "'");
    }
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = id;
  }

  // draw the scene and the HUD into the offscreen framebuffer
  MakeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  const mjrRect viewport = {0, 0, width_, height_};
  mjv_updateScene(m, d, &option_, &perturb_, &camera_, mjCAT_ALL, &scene_);
  TintGeoms(tints, &scene_);
  AddMarkers(markers, &scene_);
  mjr_render(viewport, &scene_, &context_);
  DrawHud(hud, Layout(hud), viewport, context_);

  // read back (bottom row first) and flip into the image (top row first)
  mjr_readPixels(readback_.data(), nullptr, viewport, &context_);
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  out->width = width_;
  out->height = height_;
  out->rgb.resize(row * height_);
  for (int y = 0; y < height_; ++y) {
    std::memcpy(out->rgb.data() + row * y, readback_.data() + row * (height_ - 1 - y), row);
  }
}

}  // namespace handjog::render
