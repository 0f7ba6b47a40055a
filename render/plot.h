#pragma once
// Plots rendered to images with MuJoCo's own 2D figures (mjvFigure, mjr_figure) in
// an OSMesa context: time series, reference lines, logic-analyser timelines.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "render/image.h"

struct osmesa_context;
struct mjrContext_;

namespace handjog::render {

// One line of a panel: points (x[i], y[i]); x ascending. `step` draws a signal
// that holds its value until the next sample (a staircase), for discrete states.
struct PlotLine {
  std::string name;                  // legend entry; empty = not in the legend
  std::vector<double> x;
  std::vector<double> y;
  std::array<float, 3> rgb = {0.1f, 0.3f, 0.8f};
  bool step = false;
};

// One panel: title, lines, the x label and axis ranges (min >= max: fitted to the
// data, as mjvFigure does).
struct PlotPanel {
  std::string title;
  std::string xlabel = "time (s)";
  std::vector<PlotLine> lines;
  double xmin = 0.0, xmax = 0.0;
  double ymin = 0.0, ymax = 0.0;
  std::string yformat = "%.2f";
  bool legend = true;
  bool yticks = true;                // false: no y tick labels (timeline lanes)
};

// A horizontal reference line across [x0, x1] at y (limits, margins).
PlotLine HorizontalLine(std::string name, double y, double x0, double x1,
                        std::array<float, 3> rgb);

// Reduces a line to at most `max_points` (MuJoCo's figures hold mjMAXLINEPNT per
// line) without losing what the eye needs: a step line keeps every change (or is
// resampled evenly if it changes too often); a continuous line keeps each bucket's
// minimum and maximum, so peaks and plateaus survive. Public for tests.
PlotLine Decimate(const PlotLine& line, int max_points);

// Renders plots off-screen. Owns an OSMesa context and MuJoCo's GL resources
// (fonts) built from an empty model. Not real-time safe; one thread at a time.
class PlotRenderer {
 public:
  // width x height pixels of the whole image (> 0). Throws std::invalid_argument
  // for a bad size, std::runtime_error when GL cannot be set up.
  PlotRenderer(int width, int height);
  ~PlotRenderer();
  PlotRenderer(const PlotRenderer&) = delete;
  PlotRenderer& operator=(const PlotRenderer&) = delete;

  // Draws `panels` stacked top to bottom, equal heights, into one image.
  // Throws std::invalid_argument for no panels or more than 100 lines in one.
  Image Render(const std::vector<PlotPanel>& panels);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_;
  int height_;
  osmesa_context* gl_ = nullptr;
  std::vector<unsigned char> osmesa_buffer_;
  std::unique_ptr<mjrContext_> context_;
};

}  // namespace handjog::render
