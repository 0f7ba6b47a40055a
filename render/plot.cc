#include "render/plot.h"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "render/scene_decor.h"

namespace handjog::render {
namespace {

// An empty model whose offscreen buffer holds the whole image: mjr_makeContext
// needs a model for its buffer size, and fonts are all a figure uses.
mjModel* EmptyModel(int width, int height) {
  char xml[256];
  const int n = std::snprintf(xml, sizeof(xml),
                              "<mujoco><visual><global offwidth=\"%d\" offheight=\"%d\"/>"
                              "</visual></mujoco>",
                              width, height);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "plot.xml", n) != 0)
    throw std::runtime_error("PlotRenderer: cannot make the empty model in a VFS");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "plot.xml")], xml, n);
  char error[500] = "";
  mjModel* m = mj_loadXML("plot.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(std::string("PlotRenderer: empty model: ") + error);
  return m;
}

void CopyText(char* dst, std::size_t size, const std::string& src) {
  std::snprintf(dst, size, "%s", src.c_str());
}

// Fills a MuJoCo figure from a panel: a light theme that prints well.
void FillFigure(const PlotPanel& p, mjvFigure* f) {
  mjv_defaultFigure(f);
  f->flg_legend = p.legend ? 1 : 0;
  f->flg_ticklabel[0] = 1;
  f->flg_ticklabel[1] = p.yticks ? 1 : 0;
  f->flg_extend = 0;
  f->linewidth = 2.0f;
  f->gridwidth = 1.0f;
  f->gridsize[0] = 9;
  f->gridsize[1] = 5;
  const float figure[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const float pane[4] = {0.97f, 0.97f, 0.97f, 1.0f};
  // MuJoCo draws legend text in the line colours with a dark shadow: a dark box
  // keeps it legible on the light pane
  const float legend[4] = {0.18f, 0.18f, 0.2f, 0.88f};
  const float grid[3] = {0.75f, 0.75f, 0.75f};
  const float text[3] = {0.1f, 0.1f, 0.1f};
  std::copy(figure, figure + 4, f->figurergba);
  std::copy(pane, pane + 4, f->panergba);
  std::copy(legend, legend + 4, f->legendrgba);
  std::copy(grid, grid + 3, f->gridrgb);
  std::copy(text, text + 3, f->textrgb);
  CopyText(f->title, sizeof(f->title), p.title);
  CopyText(f->xlabel, sizeof(f->xlabel), p.xlabel);
  CopyText(f->xformat, sizeof(f->xformat), "%.1f");
  CopyText(f->yformat, sizeof(f->yformat), p.yformat);
  CopyText(f->minwidth, sizeof(f->minwidth), "-00.00");

  // ranges: explicit, or fitted to the data with a little air
  double x0 = p.xmin, x1 = p.xmax, y0 = p.ymin, y1 = p.ymax;
  if (x0 >= x1 || y0 >= y1) {
    double dx0 = INFINITY, dx1 = -INFINITY, dy0 = INFINITY, dy1 = -INFINITY;
    for (const PlotLine& l : p.lines) {
      for (double v : l.x) dx0 = std::min(dx0, v), dx1 = std::max(dx1, v);
      for (double v : l.y) dy0 = std::min(dy0, v), dy1 = std::max(dy1, v);
    }
    if (!(dx0 < dx1)) dx0 = 0, dx1 = 1;
    if (!(dy0 <= dy1)) dy0 = 0, dy1 = 1;
    const double air = std::max((dy1 - dy0) * 0.08, 1e-3);
    if (x0 >= x1) x0 = dx0, x1 = dx1;
    if (y0 >= y1) y0 = dy0 - air, y1 = dy1 + air;
  }
  f->range[0][0] = static_cast<float>(x0);
  f->range[0][1] = static_cast<float>(x1);
  f->range[1][0] = static_cast<float>(y0);
  f->range[1][1] = static_cast<float>(y1);

  // lines, decimated to what a figure holds
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    const PlotLine l = Decimate(p.lines[i], mjMAXLINEPNT);
    CopyText(f->linename[i], sizeof(f->linename[i]), l.name);
    for (int k = 0; k < 3; ++k) f->linergb[i][k] = l.rgb[k];
    f->linepnt[i] = static_cast<int>(l.x.size());
    for (std::size_t k = 0; k < l.x.size(); ++k) {
      f->linedata[i][2 * k] = static_cast<float>(l.x[k]);
      f->linedata[i][2 * k + 1] = static_cast<float>(l.y[k]);
    }
  }
}

}  // namespace

PlotLine HorizontalLine(std::string name, double y, double x0, double x1,
                        std::array<float, 3> rgb) {
  PlotLine l;
  l.name = std::move(name);
  l.x = {x0, x1};
  l.y = {y, y};
  l.rgb = rgb;
  return l;
}

PlotLine Decimate(const PlotLine& line, int max_points) {
  const std::size_t n = std::min(line.x.size(), line.y.size());
  PlotLine out = line;
  out.x.clear();
  out.y.clear();
  if (max_points < 4) max_points = 4;
  const std::size_t cap = static_cast<std::size_t>(max_points);
  if (line.step) {
    // a staircase: one point where a value starts and one where it is replaced
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0 && line.y[i] != line.y[i - 1]) {
        out.x.push_back(line.x[i]);
        out.y.push_back(line.y[i - 1]);
      }
      if (i == 0 || i + 1 == n || line.y[i] != line.y[i - 1]) {
        out.x.push_back(line.x[i]);
        out.y.push_back(line.y[i]);
      }
    }
    if (out.x.size() <= cap) return out;
    // too busy to draw every change: sample evenly, still as a staircase
    out.x.clear();
    out.y.clear();
    const std::size_t steps = cap / 2;
    for (std::size_t s = 0; s < steps; ++s) {
      const std::size_t i = s * (n - 1) / (steps - 1);
      if (s > 0) {
        out.x.push_back(line.x[i]);
        out.y.push_back(out.y.back());
      }
      out.x.push_back(line.x[i]);
      out.y.push_back(line.y[i]);
    }
    return out;
  }
  if (n <= cap) {
    out.x.assign(line.x.begin(), line.x.begin() + n);
    out.y.assign(line.y.begin(), line.y.begin() + n);
    return out;
  }
  // min and max of each bucket, in the order they occur
  const std::size_t buckets = cap / 2;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t i0 = b * n / buckets, i1 = (b + 1) * n / buckets;
    std::size_t lo = i0, hi = i0;
    for (std::size_t i = i0; i < i1; ++i) {
      if (line.y[i] < line.y[lo]) lo = i;
      if (line.y[i] > line.y[hi]) hi = i;
    }
    const std::size_t a = std::min(lo, hi), c = std::max(lo, hi);
    out.x.push_back(line.x[a]);
    out.y.push_back(line.y[a]);
    if (c != a) {
      out.x.push_back(line.x[c]);
      out.y.push_back(line.y[c]);
    }
  }
  return out;
}

PlotRenderer::PlotRenderer(int width, int height)
    : width_(width), height_(height), context_(std::make_unique<mjrContext>()) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("PlotRenderer: image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is not positive");
  mjr_defaultContext(context_.get());
  gl_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (gl_ == nullptr) throw std::runtime_error("PlotRenderer: OSMesaCreateContextExt failed");
  osmesa_buffer_.resize(static_cast<std::size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(gl_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(gl_);
    throw std::runtime_error("PlotRenderer: OSMesaMakeCurrent failed");
  }
  mjModel* m = nullptr;
  try {
    m = EmptyModel(width, height);
  } catch (...) {
    OSMesaDestroyContext(gl_);
    throw;
  }
  mjr_makeContext(m, context_.get(), height / 3 < 400 ? mjFONTSCALE_100 : mjFONTSCALE_150);
  mj_deleteModel(m);
  mjr_setBuffer(mjFB_OFFSCREEN, context_.get());
  if (context_->offWidth < width || context_->offHeight < height) {
    mjr_freeContext(context_.get());
    OSMesaDestroyContext(gl_);
    throw std::runtime_error("PlotRenderer: offscreen framebuffer too small");
  }
}

PlotRenderer::~PlotRenderer() {
  OSMesaMakeCurrent(gl_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_);
  mjr_freeContext(context_.get());
  OSMesaDestroyContext(gl_);
}

Image PlotRenderer::Render(const std::vector<PlotPanel>& panels) {
  if (panels.empty()) throw std::invalid_argument("PlotRenderer::Render: no panels");
  for (const PlotPanel& p : panels)
    if (p.lines.size() > mjMAXLINE)
      throw std::invalid_argument("PlotRenderer::Render: more than 100 lines in '" + p.title + "'");

  OSMesaMakeCurrent(gl_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_);
  mjr_setBuffer(mjFB_OFFSCREEN, context_.get());
  const mjrRect all = {0, 0, width_, height_};
  const float white[3] = {1, 1, 1};
  mjr_rectangle(all, white[0], white[1], white[2], 1);

  // panels top to bottom; the figure is large, so it lives on the heap
  auto fig = std::make_unique<mjvFigure>();
  const int n = static_cast<int>(panels.size());
  for (int i = 0; i < n; ++i) {
    const int y0 = height_ * (n - 1 - i) / n, y1 = height_ * (n - i) / n;
    FillFigure(panels[i], fig.get());
    mjr_figure(mjrRect{0, y0, width_, y1 - y0}, fig.get(), context_.get());
  }

  // read back, top row first
  std::vector<unsigned char> rows(static_cast<std::size_t>(width_) * height_ * 3);
  mjr_readPixels(rows.data(), nullptr, all, context_.get());
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgb.resize(rows.size());
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y)
    std::memcpy(img.rgb.data() + row * y, rows.data() + row * (height_ - 1 - y), row);
  return img;
}

}  // namespace handjog::render
