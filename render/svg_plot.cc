#include "render/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "render/xml_text.h"

namespace handjog::render {
namespace {

// the steps a tick may take within a decade, the decade's next one last
constexpr double kMantissas[] = {1.0, 2.0, 5.0, 10.0};

// how many multiples of step lie in [lo, hi], with a relative slack so that a range
// ending on a multiple keeps it despite rounding
long CountMultiples(double lo, double hi, double step) {
  const double eps = 1e-9;
  return static_cast<long>(std::floor(hi / step + eps) - std::ceil(lo / step - eps)) + 1;
}
// a legend column holds this many characters of 11.5 px text
std::string Clip(const std::string& s, std::size_t chars) {
  return s.size() <= chars ? s : s.substr(0, chars - 3) + "...";
}

std::string Hex(const Rgb& c) {
  char buf[8];
  auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c[0]), byte(c[1]), byte(c[2]));
  return buf;
}

// a pixel coordinate, one decimal, kept finite and small for a far-off value
std::string Px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", std::clamp(v, -1e5, 1e5));
  return buf;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// text with a white halo, legible over lines and bands
std::string Text(double x, double y, const std::string& s, const char* anchor, int size,
                 const std::string& fill, bool halo, const std::string& extra = "") {
  std::string t = "<text x=\"" + Px(x) + "\" y=\"" + Px(y) + "\" font-size=\"" +
                  std::to_string(size) + "\" text-anchor=\"" + anchor + "\" fill=\"" + fill + "\"";
  if (halo) t += " stroke=\"#ffffff\" stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
  return t + extra + ">" + XmlEscape(s) + "</text>\n";
}

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void Add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

// a fitted range: the data's, with `air` of its span on each side; a flat or empty
// one widened so that it has a span
std::pair<double, double> Fit(const Range& r, double air) {
  if (!r.valid()) return {0.0, 1.0};
  double lo = r.lo, hi = r.hi;
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double d = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    return {lo - d, hi + d};
  }
  const double a = (hi - lo) * air;
  return {lo - a, hi + a};
}

struct Entry {
  enum Kind { kLine, kBand, kShape, kMarker } kind;
  std::string name;
  Rgb rgb;
  bool dashed;
  double opacity;
};

// one panel into `out`, its top at `top` px
void DrawPanel(const PlotPanel& p, int index, int top, int width, std::string* out) {
  std::string& s = *out;
  // the legend's entries decide the right margin
  std::vector<Entry> entries;
  for (const PlotLine& l : p.lines)
    if (!l.name.empty()) entries.push_back({Entry::kLine, l.name, l.rgb, l.dashed, 1.0});
  for (const PlotBand& b : p.bands)
    if (!b.name.empty()) entries.push_back({Entry::kBand, b.name, b.rgb, false, b.opacity});
  for (const PlotShape& sh : p.shapes)
    if (!sh.name.empty()) entries.push_back({Entry::kShape, sh.name, sh.rgb, false, sh.fill_opacity});
  for (const PlotMarker& m : p.markers)
    if (!m.name.empty()) entries.push_back({Entry::kMarker, m.name, m.rgb, true, 1.0});
  const bool legend = p.legend && !entries.empty();
  const double legend_w = legend ? 250.0 : 0.0;

  // the data area: lane labels or y ticks on the left, the legend on the right
  std::size_t lane_chars = 0;
  for (const PlotLane& l : p.lanes) lane_chars = std::max(lane_chars, l.label.size());
  const double left = p.lanes.empty() ? 78.0 : std::clamp(16.0 + 6.8 * lane_chars, 60.0, 300.0);
  const double right = width - 16.0 - legend_w;
  const double dtop = top + 32.0;
  const double dbottom = top + p.height - 44.0;
  const double w = std::max(right - left, 10.0), h = std::max(dbottom - dtop, 10.0);

  // ranges: given, or fitted to the data
  double x0 = p.xmin, x1 = p.xmax, y0 = p.ymin, y1 = p.ymax;
  if (!(x0 < x1) || !(y0 < y1)) {
    Range rx, ry;
    for (const PlotLine& l : p.lines) {
      for (double v : l.x) rx.Add(v);
      for (double v : l.y) ry.Add(v);
    }
    for (const PlotBand& b : p.bands) ry.Add(b.y0), ry.Add(b.y1);
    for (const PlotPoint& pt : p.points) rx.Add(pt.x), ry.Add(pt.y);
    if (!(x0 < x1)) std::tie(x0, x1) = Fit(rx, p.equal_aspect ? 0.05 : 0.0);
    if (!(y0 < y1)) std::tie(y0, y1) = Fit(ry, 0.06);
  }
  if (p.equal_aspect) {
    // one scale for both axes: the axis with room to spare grows about its centre
    const double sx = w / (x1 - x0), sy = h / (y1 - y0), sc = std::min(sx, sy);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * w / sc, x1 = cx + 0.5 * w / sc;
    y0 = cy - 0.5 * h / sc, y1 = cy + 0.5 * h / sc;
  }
  auto X = [&](double v) { return left + (v - x0) / (x1 - x0) * w; };
  auto Y = [&](double v) { return dbottom - (v - y0) / (y1 - y0) * h; };
  const std::string clip = "url(#clip" + std::to_string(index) + ")";

  // the frame, the data area and its clip
  s += "<g>\n<clipPath id=\"clip" + std::to_string(index) + "\"><rect x=\"" + Px(left) +
       "\" y=\"" + Px(dtop) + "\" width=\"" + Px(w) + "\" height=\"" + Px(h) + "\"/></clipPath>\n";
  s += "<rect x=\"" + Px(left) + "\" y=\"" + Px(dtop) + "\" width=\"" + Px(w) + "\" height=\"" +
       Px(h) + "\" fill=\"#fbfbfb\"/>\n";

  // bands under everything else
  for (const PlotBand& b : p.bands) {
    const double ya = Y(std::max(b.y0, b.y1)), yb = Y(std::min(b.y0, b.y1));
    s += "<rect clip-path=\"" + clip + "\" x=\"" + Px(left) + "\" y=\"" + Px(ya) + "\" width=\"" +
         Px(w) + "\" height=\"" + Px(std::max(0.0, yb - ya)) + "\" fill=\"" + Hex(b.rgb) +
         "\" fill-opacity=\"" + Num(b.opacity) + "\"/>\n";
  }

  // grid at the ticks, the zero line darker
  const Ticks xt = NiceTicks(x0, x1, std::max(3, static_cast<int>(w / 80)));
  const Ticks yt = NiceTicks(y0, y1, std::max(3, static_cast<int>(h / 34)));
  for (double v : xt.values)
    s += "<line x1=\"" + Px(X(v)) + "\" y1=\"" + Px(dtop) + "\" x2=\"" + Px(X(v)) + "\" y2=\"" +
         Px(dbottom) + "\" stroke=\"" + (v == 0.0 && p.equal_aspect ? "#b0b0b0" : "#e4e4e4") +
         "\" stroke-width=\"1\"/>\n";
  if (p.lanes.empty())
    for (double v : yt.values)
      s += "<line x1=\"" + Px(left) + "\" y1=\"" + Px(Y(v)) + "\" x2=\"" + Px(right) + "\" y2=\"" +
           Px(Y(v)) + "\" stroke=\"" + (v == 0.0 ? "#b0b0b0" : "#e4e4e4") + "\" stroke-width=\"1\"/>\n";

  // shapes: outlines and forbidden sides
  for (const PlotShape& sh : p.shapes) {
    if (sh.points.empty()) continue;
    std::string pts;
    for (const auto& q : sh.points) pts += Px(X(q[0])) + "," + Px(Y(q[1])) + " ";
    s += std::string("<") + (sh.closed ? "polygon" : "polyline") + " clip-path=\"" + clip +
         "\" points=\"" + pts + "\" fill=\"" + (sh.closed ? Hex(sh.rgb) : "none") +
         "\" fill-opacity=\"" + Num(sh.fill_opacity) + "\" stroke=\"" + Hex(sh.rgb) +
         "\" stroke-width=\"1.2\"/>\n";
  }

  // lines, decimated to a minimum and a maximum per pixel column (no more is seen),
  // broken at non-finite values
  const int budget = std::min(kMaxLinePoints, 2 * static_cast<int>(w));
  for (const PlotLine& raw : p.lines) {
    const PlotLine l = Decimate(raw, budget);
    std::string d;
    bool pen = false;
    for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
      if (!std::isfinite(l.x[i]) || !std::isfinite(l.y[i])) {
        pen = false;
        continue;
      }
      d += (pen ? "L" : "M") + Px(X(l.x[i])) + " " + Px(Y(l.y[i])) + " ";
      pen = true;
    }
    if (d.empty()) continue;
    s += "<path clip-path=\"" + clip + "\" d=\"" + d + "\" fill=\"none\" stroke=\"" + Hex(l.rgb) +
         "\" stroke-width=\"" + Num(l.width) + "\" stroke-linejoin=\"round\"" +
         (l.dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
  }

  // shape labels over the lines, where they fall inside
  for (const PlotShape& sh : p.shapes) {
    if (sh.label.empty() || sh.points.empty()) continue;
    double mx = 0, my = 0;
    for (const auto& q : sh.points) mx += q[0], my += q[1];
    mx /= sh.points.size(), my /= sh.points.size();
    if (sh.label_at) mx = (*sh.label_at)[0], my = (*sh.label_at)[1];
    if (X(mx) > left + 20 && X(mx) < right - 20 && Y(my) > dtop + 10 && Y(my) < dbottom - 4)
      s += Text(X(mx), Y(my) + 4, sh.label, "middle", 11, "#333333", true);
  }

  // vertical markers with their labels at the top
  for (const PlotMarker& m : p.markers) {
    const double xm = X(m.x);
    if (xm < left - 0.5 || xm > right + 0.5) continue;
    s += "<line x1=\"" + Px(xm) + "\" y1=\"" + Px(dtop) + "\" x2=\"" + Px(xm) + "\" y2=\"" +
         Px(dbottom) + "\" stroke=\"" + Hex(m.rgb) + "\" stroke-width=\"1.8\" stroke-dasharray=\"6 4\"/>\n";
    if (!m.label.empty()) {
      const bool flip = xm > right - 170;
      s += Text(flip ? xm - 5 : xm + 5, dtop + 13, m.label, flip ? "end" : "start", 11, Hex(m.rgb),
                true, " font-weight=\"bold\"");
    }
  }

  // points
  for (const PlotPoint& pt : p.points) {
    if (!std::isfinite(pt.x) || !std::isfinite(pt.y)) continue;
    const double px = X(pt.x), py = Y(pt.y);
    if (pt.cross)
      s += "<path d=\"M" + Px(px - 5) + " " + Px(py - 5) + " L" + Px(px + 5) + " " + Px(py + 5) +
           " M" + Px(px - 5) + " " + Px(py + 5) + " L" + Px(px + 5) + " " + Px(py - 5) +
           "\" stroke=\"" + Hex(pt.rgb) + "\" stroke-width=\"2.2\"/>\n";
    else
      s += "<circle cx=\"" + Px(px) + "\" cy=\"" + Px(py) + "\" r=\"4\" fill=\"" + Hex(pt.rgb) +
           "\" stroke=\"#ffffff\" stroke-width=\"1\"/>\n";
    if (!pt.label.empty())
      s += pt.label_below_left ? Text(px - 7, py + 15, pt.label, "end", 11, Hex(pt.rgb), true)
                               : Text(px + 7, py - 6, pt.label, "start", 11, Hex(pt.rgb), true);
  }

  // the axes' frame and labels
  s += "<rect x=\"" + Px(left) + "\" y=\"" + Px(dtop) + "\" width=\"" + Px(w) + "\" height=\"" +
       Px(h) + "\" fill=\"none\" stroke=\"#8a8a8a\" stroke-width=\"1\"/>\n";
  for (double v : xt.values)
    s += Text(X(v), dbottom + 16, TickLabel(v, xt), "middle", 11, "#333333", false);
  if (p.lanes.empty()) {
    for (double v : yt.values)
      s += Text(left - 6, Y(v) + 4, TickLabel(v, yt), "end", 11, "#333333", false);
  } else {
    for (const PlotLane& l : p.lanes)
      s += Text(left - 8, Y(l.y) + 4, l.label, "end", 12, "#222222", false);
  }
  s += Text(left, top + 20, p.title, "start", 14, "#111111", false, " font-weight=\"bold\"");
  if (!p.xlabel.empty()) s += Text(left + 0.5 * w, dbottom + 34, p.xlabel, "middle", 12, "#333333", false);
  if (!p.ylabel.empty() && p.lanes.empty()) {
    const double yx = 16, yy = dtop + 0.5 * h;
    s += Text(yx, yy, p.ylabel, "middle", 12, "#333333", false,
              " transform=\"rotate(-90 " + Px(yx) + " " + Px(yy) + ")\"");
  }

  // the legend, a column right of the data
  if (legend) {
    const double lx = right + 14;
    const int rows = std::max(1, static_cast<int>(h / 18));
    for (int i = 0; i < static_cast<int>(entries.size()); ++i) {
      const double ly = dtop + 10 + 18.0 * i;
      if (i == rows - 1 && static_cast<int>(entries.size()) > rows) {
        s += Text(lx, ly + 4, "... " + std::to_string(entries.size() - i) + " more", "start", 11,
                  "#555555", false);
        break;
      }
      const Entry& e = entries[i];
      const std::string c = Hex(e.rgb);
      if (e.kind == Entry::kLine || e.kind == Entry::kMarker)
        s += "<line x1=\"" + Px(lx) + "\" y1=\"" + Px(ly) + "\" x2=\"" + Px(lx + 22) + "\" y2=\"" +
             Px(ly) + "\" stroke=\"" + c + "\" stroke-width=\"2.5\"" +
             (e.dashed ? " stroke-dasharray=\"5 3\"" : "") + "/>\n";
      else
        s += "<rect x=\"" + Px(lx) + "\" y=\"" + Px(ly - 6) + "\" width=\"22\" height=\"12\" fill=\"" +
             c + "\" fill-opacity=\"" + Num(std::max(0.3, e.opacity)) + "\" stroke=\"" + c + "\"/>\n";
      s += Text(lx + 28, ly + 4, Clip(e.name, 32), "start", 12, "#222222", false);
    }
  }
  s += "</g>\n";
}

}  // namespace

Ticks NiceTicks(double lo, double hi, int max_ticks) {
  Ticks t;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return t;
  if (lo > hi) std::swap(lo, hi);
  if (lo == hi) {
    const double d = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= d, hi += d;
  }
  max_ticks = std::max(2, max_ticks);
  // from the decade of the even split upwards, the first step that fits
  const double raw = (hi - lo) / (max_ticks - 1);
  double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 0.0;
  for (int round = 0; round < 3 && step == 0.0; ++round, decade *= 10.0)
    for (double m : kMantissas)
      if (CountMultiples(lo, hi, m * decade) <= max_ticks) {
        step = m * decade;
        break;
      }
  const double eps = 1e-9;
  // a range too narrow for its magnitude to count in steps: its ends alone
  if (std::max(std::abs(lo), std::abs(hi)) / step > 1e15) {
    t.values = {lo, hi};
    t.step = hi - lo;
    t.decimals = 0;
    return t;
  }
  const long first = static_cast<long>(std::ceil(lo / step - eps));
  const long last = static_cast<long>(std::floor(hi / step + eps));
  for (long i = first; i <= last; ++i) t.values.push_back(i == 0 ? 0.0 : i * step);
  t.step = step;
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + eps)));
  return t;
}

std::string TickLabel(double v, const Ticks& ticks) {
  char buf[48];
  // a value within rounding of zero is zero: never "-0.00"
  if (std::abs(v) < 1e-9 * std::max(ticks.step, 1e-300)) return "0";
  if (ticks.step >= 1e6 || (ticks.step > 0 && ticks.step < 1e-4)) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.*f", ticks.decimals, v);
  return buf;
}

PlotLine HorizontalLine(std::string name, double y, double x0, double x1, Rgb rgb) {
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

std::string RenderSvg(const std::vector<PlotPanel>& panels, int width) {
  if (panels.empty()) throw std::invalid_argument("RenderSvg: no panels");
  if (width <= 0) throw std::invalid_argument("RenderSvg: width " + std::to_string(width) + " is not positive");
  int height = 0;
  for (const PlotPanel& p : panels) {
    if (p.height <= 0)
      throw std::invalid_argument("RenderSvg: panel '" + p.title + "' has height " +
                                  std::to_string(p.height));
    height += p.height;
  }
  const std::string ws = std::to_string(width), hs = std::to_string(height);
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + ws + "\" height=\"" + hs +
                  "\" viewBox=\"0 0 " + ws + " " + hs +
                  "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n"
                  "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  int top = 0;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    DrawPanel(panels[i], static_cast<int>(i), top, width, &s);
    top += panels[i].height;
  }
  return s + "</svg>\n";
}

void WriteSvg(const std::string& path, const std::vector<PlotPanel>& panels, int width) {
  const std::string svg = RenderSvg(panels, width);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << svg;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace handjog::render
