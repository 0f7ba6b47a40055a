#pragma once
// Plots written as SVG text: panels of time series, staircases, horizontal bands,
// vertical markers, points, outlines and lane labels, stacked top to bottom, with
// ticks at 1/2/5 x 10^k and the legend in a column right of the data. No GL, no
// MuJoCo: a plot is a string. Not real-time safe (allocates); pure functions.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace handjog::render {

using Rgb = std::array<float, 3>;   // 0..1 per channel

// One line of a panel: points (x[i], y[i]); x ascending for time series (a path may
// go anywhere). A NaN y (or x) breaks the line there. `step` draws a signal that
// holds its value until the next sample (a staircase), for discrete states.
struct PlotLine {
  std::string name;                  // legend entry; empty = not in the legend
  std::vector<double> x;
  std::vector<double> y;
  Rgb rgb = {0.1f, 0.3f, 0.8f};
  bool step = false;
  bool dashed = false;
  double width = 1.6;                // px
};

// A horizontal band across the data, from y0 to y1 (a margin near a wall, a lane).
struct PlotBand {
  std::string name;                  // legend entry; empty = none
  double y0 = 0.0, y1 = 0.0;
  Rgb rgb = {0.95f, 0.5f, 0.05f};
  double opacity = 0.15;
};

// A vertical line at x across the data (the first failure), labelled at its top.
struct PlotMarker {
  std::string name;                  // legend entry; empty = none
  std::string label;                 // printed beside the line's top; empty = none
  double x = 0.0;
  Rgb rgb = {0.8f, 0.05f, 0.05f};
};

// A labelled dot (a path's start, end, the failure's place).
struct PlotPoint {
  std::string label;
  double x = 0.0, y = 0.0;
  Rgb rgb = {0.2f, 0.2f, 0.2f};
  bool cross = false;                // an x instead of a dot
  bool label_below_left = false;     // the label below-left of it (else above-right)
};

// A polygon in data units (a box's outline, the forbidden side of a wall), clipped
// to the data area; `label` is printed at `label_at`, else at its vertices' mean,
// when that falls inside the data area.
struct PlotShape {
  std::string name;                  // legend entry; empty = none
  std::string label;
  std::optional<std::array<double, 2>> label_at;
  std::vector<std::array<double, 2>> points;
  Rgb rgb = {0.5f, 0.5f, 0.5f};
  double fill_opacity = 0.2;
  bool closed = true;                // false: an open polyline, stroked only
};

// A named position on the y axis; a panel with lanes prints them in place of the
// y tick labels (a timeline's rows).
struct PlotLane {
  double y = 0.0;
  std::string label;
};

// One panel. Ranges: min >= max fits them to the lines, bands and points with a
// little air. `equal_aspect`: one data unit is as long in x as in y (path views),
// the ranges grow to fill the data area.
struct PlotPanel {
  std::string title;
  std::string xlabel = "time (s)";
  std::string ylabel;
  std::vector<PlotLine> lines;
  std::vector<PlotBand> bands;
  std::vector<PlotMarker> markers;
  std::vector<PlotPoint> points;
  std::vector<PlotShape> shapes;
  std::vector<PlotLane> lanes;
  double xmin = 0.0, xmax = 0.0;
  double ymin = 0.0, ymax = 0.0;
  bool equal_aspect = false;
  bool legend = true;
  int height = 320;                  // px, the whole panel with its title and labels
};

// Tick positions: every multiple of `step` in [lo, hi], step = {1, 2, 5} x 10^k.
struct Ticks {
  std::vector<double> values;        // ascending; an exact 0 where the range spans it
  double step = 0.0;
  int decimals = 0;                  // digits after the point that label every value
};

// The finest 1/2/5 x 10^k step that gives at most max_ticks (>= 2; less is taken as
// 2) multiples in [lo, hi], and those multiples. lo > hi is swapped; lo == hi is
// widened by 10 % of |lo| (by 1 when 0) on each side. Non-finite input: no ticks.
Ticks NiceTicks(double lo, double hi, int max_ticks);

// A tick's label with the ticks' decimals: "0" (never "-0.00"), "0.5", "-300";
// beyond 1e6 or below 1e-4 in step, "2e-06"-style.
std::string TickLabel(double v, const Ticks& ticks);

// A horizontal line across [x0, x1] at y (limits, the wall).
PlotLine HorizontalLine(std::string name, double y, double x0, double x1, Rgb rgb);

// Reduces a line to at most `max_points` without losing what the eye needs: a step
// line becomes a staircase that keeps every change (or is resampled evenly if it
// changes too often); a continuous line keeps each bucket's minimum and maximum, in
// the order they occur, so peaks and plateaus survive.
PlotLine Decimate(const PlotLine& line, int max_points);

// The most points a line keeps in an SVG (Decimate: at most a minimum and a maximum
// per pixel column of the data area, and never more than this), which bounds a
// plot's size.
inline constexpr int kMaxLinePoints = 1600;

// The panels stacked top to bottom into one SVG document, `width` px wide (> 0).
// Throws std::invalid_argument for no panels or a width or panel height <= 0.
std::string RenderSvg(const std::vector<PlotPanel>& panels, int width = 1000);

// RenderSvg written to `path` (through a temporary file, renamed). Throws
// std::runtime_error naming the path when it cannot be written.
void WriteSvg(const std::string& path, const std::vector<PlotPanel>& panels, int width = 1000);

}  // namespace handjog::render
