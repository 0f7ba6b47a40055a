#include "scenario/scenario_plots.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>

namespace handjog::scenario {
namespace {

using render::PlotLine;
using render::PlotPanel;
using render::Rgb;
using Point2 = std::array<double, 2>;

constexpr Rgb kBlue = {0.12f, 0.35f, 0.75f};
constexpr Rgb kOrange = {0.92f, 0.48f, 0.05f};
constexpr Rgb kGreen = {0.15f, 0.55f, 0.2f};
constexpr Rgb kGrey = {0.5f, 0.5f, 0.5f};
constexpr Rgb kRed = {0.82f, 0.08f, 0.08f};
constexpr Rgb kPurple = {0.55f, 0.25f, 0.7f};
constexpr Rgb kDark = {0.2f, 0.2f, 0.2f};
constexpr Rgb kFailure = {0.75f, 0.0f, 0.35f};   // the marker: apart from the wall's red
constexpr Rgb kBox = {0.42f, 0.42f, 0.5f};
constexpr Rgb kPalette[] = {kBlue, kOrange, kGreen, kPurple, kRed, {0.1f, 0.55f, 0.6f},
                            {0.6f, 0.42f, 0.15f}, {0.8f, 0.25f, 0.55f}, kGrey,
                            {0.3f, 0.3f, 0.3f}, {0.45f, 0.6f, 0.05f}, {0.2f, 0.2f, 0.6f}};

// walls: none orange or red, those mark the margin and the wall
constexpr Rgb kWallColors[] = {kBlue, kGreen, kPurple, {0.1f, 0.55f, 0.6f}, {0.6f, 0.42f, 0.15f},
                               {0.8f, 0.25f, 0.55f}, kGrey, {0.3f, 0.3f, 0.3f}};

// the most samples a path keeps (evenly spaced, the last always)
constexpr std::size_t kPathPoints = 1500;
// m between kept samples: farther, the nearest point has moved to another geom
constexpr double kPathJump = 0.03;

template <typename F>
PlotLine Series(const Recording& rec, std::string name, Rgb rgb, F value, bool step = false) {
  PlotLine l;
  l.name = std::move(name);
  l.rgb = rgb;
  l.step = step;
  l.x.reserve(rec.samples.size());
  l.y.reserve(rec.samples.size());
  for (const CycleSample& s : rec.samples) {
    l.x.push_back(s.t);
    l.y.push_back(value(s));
  }
  return l;
}

double EndTime(const Recording& rec) {
  return rec.samples.empty() ? 1.0 : std::max(rec.samples.back().t, 1e-3);
}

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// a time panel over the whole run, with the failure marked
PlotPanel TimePanel(const Recording& rec, const PlotMarks& marks, std::string title) {
  PlotPanel p;
  p.title = std::move(title);
  p.xmin = 0.0;
  p.xmax = EndTime(rec);
  if (marks.failure_s) {
    render::PlotMarker m;
    m.x = *marks.failure_s;
    m.rgb = kFailure;
    m.label = "first failure " + Fmt("%.3f", *marks.failure_s) + " s";
    m.name = "first failure" + (marks.failure_what.empty() ? "" : ": " + marks.failure_what);
    p.markers.push_back(m);
  }
  return p;
}

// the whole body's distance to the nearest wall, mm (NaN: no wall)
double NearestWallMm(const CycleSample& s, int walls) {
  double d = INFINITY;
  for (int w = 0; w < walls; ++w)
    if (std::isfinite(s.wall_distance[w])) d = std::min(d, s.wall_distance[w]);
  return std::isfinite(d) ? d * 1e3 : NAN;
}

// 2-D convex hull, counter-clockwise (Andrew's monotone chain)
std::vector<Point2> Hull(std::vector<Point2> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  auto cross = [](const Point2& o, const Point2& a, const Point2& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<Point2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// one path view: world axes a (across) and b (up) of x, y, z
PlotPanel PathView(const Recording& rec, const PlotMarks& marks, int a, int b, std::string title) {
  static const char* const kAxis[] = {"x (m)", "y (m)", "z (m)"};
  const int c = 3 - a - b;   // the axis looked along
  PlotPanel p;
  p.title = std::move(title);
  p.xlabel = kAxis[a];
  p.ylabel = kAxis[b];
  p.equal_aspect = true;
  p.height = 520;

  // the paths, evenly thinned
  const std::size_t n = rec.samples.size();
  const std::size_t every = std::max<std::size_t>(1, (n + kPathPoints - 1) / kPathPoints);
  PlotLine tcp, near;
  tcp.name = "TCP path";
  tcp.rgb = kBlue;
  near.name = "robot point nearest to a wall";
  near.rgb = kOrange;
  near.width = 1.3;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  auto grow = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; i += every) kept.push_back(i);
  if (n > 0 && kept.back() != n - 1) kept.push_back(n - 1);
  const CycleSample* prev = nullptr;
  for (std::size_t k : kept) {
    const CycleSample& s = rec.samples[k];
    tcp.x.push_back(s.tcp[a]);
    tcp.y.push_back(s.tcp[b]);
    grow(tcp.x.back(), tcp.y.back());
    // the nearest point jumps when another wall or a distant geom becomes the
    // nearest: a gap rather than a line across (the two fingers trading places
    // stay one line)
    const bool has = s.nearest_wall >= 0;
    if (has && prev && prev->nearest_wall >= 0 &&
        (prev->nearest_point - s.nearest_point).norm() > kPathJump) {
      near.x.push_back(NAN);
      near.y.push_back(NAN);
    }
    near.x.push_back(has ? s.nearest_point[a] : NAN);
    near.y.push_back(has ? s.nearest_point[b] : NAN);
    grow(near.x.back(), near.y.back());
    prev = &s;
  }
  p.lines = {tcp, near};

  // the boxes, as their outlines seen along c (clipped to the view: the range is
  // the paths')
  bool first_box = true;
  for (const CellOutline& o : rec.outlines) {
    if (o.wall || o.shape.type != GeomType::kBox) continue;
    std::vector<Point2> corners;
    for (int k = 0; k < 8; ++k) {
      const Vector3d local((k & 1 ? 1 : -1) * o.shape.size[0], (k & 2 ? 1 : -1) * o.shape.size[1],
                           (k & 4 ? 1 : -1) * o.shape.size[2]);
      const Vector3d w = o.shape.pos + o.shape.rot * local;
      corners.push_back({w[a], w[b]});
    }
    render::PlotShape box;
    box.points = Hull(corners);
    box.rgb = kBox;
    box.fill_opacity = 0.18;
    box.label = o.name + (o.moves ? " (at start)" : "");
    if (first_box) box.name = "cell boxes (obstacles)", first_box = false;
    p.shapes.push_back(box);
  }
  if (!(x0 <= x1)) x0 = -0.5, x1 = 0.5, y0 = -0.5, y1 = 0.5;

  // the wall the robot came nearest to, over the whole run: the view holds it
  int critical = -1;
  double least = INFINITY;
  for (const CycleSample& s : rec.samples)
    if (s.nearest_wall >= 0 && s.wall_distance[s.nearest_wall] < least)
      least = s.wall_distance[s.nearest_wall], critical = s.nearest_wall;

  // the walls and other planes seen edge-on: their normal lies in the view; the
  // view's centre projected onto each, so that the range holds it
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  struct Edge {
    const CellOutline* o;
    Point2 foot, along, normal;
  };
  std::vector<Edge> edges;
  for (const CellOutline& o : rec.outlines) {
    if (o.shape.type != GeomType::kPlane) continue;
    const Vector3d nn = o.shape.rot.col(2);
    if (std::abs(nn[c]) > 1e-6) continue;   // not edge-on in this view
    const double len = std::hypot(nn[a], nn[b]);
    const Point2 n2 = {nn[a] / len, nn[b] / len};
    const double off = n2[0] * (cx - o.shape.pos[a]) + n2[1] * (cy - o.shape.pos[b]);
    const Point2 foot = {cx - off * n2[0], cy - off * n2[1]};
    edges.push_back({&o, foot, {-n2[1], n2[0]}, n2});
    if (o.wall && critical >= 0 && o.name == rec.walls[critical]) grow(foot[0], foot[1]);
  }
  const double air = std::max(0.12, 0.15 * std::max(x1 - x0, y1 - y0));
  p.xmin = x0 - air, p.xmax = x1 + air, p.ymin = y0 - air, p.ymax = y1 + air;
  const double far = 10.0 * (std::max(p.xmax - p.xmin, p.ymax - p.ymin) + 1.0);
  bool first_wall = true;
  for (const Edge& e : edges) {
    const Point2 l0 = {e.foot[0] - far * e.along[0], e.foot[1] - far * e.along[1]};
    const Point2 l1 = {e.foot[0] + far * e.along[0], e.foot[1] + far * e.along[1]};
    // the unsafe side (behind the normal), lightly shaded
    if (e.o->wall) {
      render::PlotShape side;
      side.points = {l0, l1, {l1[0] - far * e.normal[0], l1[1] - far * e.normal[1]},
                     {l0[0] - far * e.normal[0], l0[1] - far * e.normal[1]}};
      side.rgb = kRed;
      side.fill_opacity = 0.06;
      side.closed = true;
      p.shapes.insert(p.shapes.begin(), side);
    }
    render::PlotShape line;
    line.points = {l0, l1};
    line.closed = false;
    line.rgb = e.o->wall ? kRed : kGrey;
    line.label = e.o->wall ? "wall " + e.o->name : e.o->name;
    line.label_at = e.foot;
    if (e.o->wall && first_wall) line.name = "virtual walls (far side shaded)", first_wall = false;
    p.shapes.push_back(line);
  }

  // where the run started, ended and first failed
  if (n > 0) {
    const CycleSample& s0 = rec.samples.front();
    const CycleSample& s1 = rec.samples.back();
    p.points.push_back({"start", s0.tcp[a], s0.tcp[b], kGreen, false, false});
    p.points.push_back({"end", s1.tcp[a], s1.tcp[b], kDark, false, true});
    if (marks.failure_s) {
      const auto it = std::lower_bound(rec.samples.begin(), rec.samples.end(), *marks.failure_s,
                                       [](const CycleSample& s, double t) { return s.t < t; });
      const CycleSample& f = it == rec.samples.end() ? s1 : *it;
      p.points.push_back({"TCP at first failure " + Fmt("%.3f", f.t) + " s", f.tcp[a], f.tcp[b],
                          kFailure, true, false});
      if (f.nearest_wall >= 0)
        p.points.push_back({"nearest point then", f.nearest_point[a], f.nearest_point[b], kFailure,
                            true, true});
    }
  }
  return p;
}

}  // namespace

std::vector<PlotPanel> ResponsePanels(const Recording& rec, std::vector<int> joints,
                                      const PlotMarks& marks) {
  if (joints.empty()) joints.push_back(JointThatMovedMost(rec));
  const double t1 = EndTime(rec);
  std::vector<PlotPanel> panels;
  for (int j : joints) {
    const std::string jn = "joint " + std::to_string(j + 1);
    PlotPanel pos = TimePanel(rec, marks, jn + ": actual position (rad, twin ground truth)");
    pos.ylabel = "rad";
    pos.lines.push_back(Series(rec, "position q (twin)", kBlue, [j](const CycleSample& s) { return s.q[j]; }));
    pos.lines.push_back(Series(rec, "reference position q_ref", kGrey,
                               [j](const CycleSample& s) { return s.q_ref[j]; }));
    pos.lines.back().dashed = true;
    // the limit and the start of its margin, when the run comes near them
    double lo = INFINITY, hi = -INFINITY;
    for (const CycleSample& s : rec.samples) lo = std::min(lo, s.q[j]), hi = std::max(hi, s.q[j]);
    const double near = 3.0 * rec.joint_margin;
    if (rec.upper[j] - hi <= near) {
      pos.lines.push_back(render::HorizontalLine("upper limit", rec.upper[j], 0, t1, kRed));
      pos.lines.push_back(render::HorizontalLine("limit - margin", rec.upper[j] - rec.joint_margin,
                                                 0, t1, kOrange));
      pos.bands.push_back({"", rec.upper[j] - rec.joint_margin, rec.upper[j], kOrange, 0.15});
    }
    if (lo - rec.lower[j] <= near) {
      pos.lines.push_back(render::HorizontalLine("lower limit", rec.lower[j], 0, t1, kRed));
      pos.lines.push_back(render::HorizontalLine("limit + margin", rec.lower[j] + rec.joint_margin,
                                                 0, t1, kOrange));
      pos.bands.push_back({"", rec.lower[j], rec.lower[j] + rec.joint_margin, kOrange, 0.15});
    }
    panels.push_back(pos);

    PlotPanel speed = TimePanel(rec, marks, jn + ": reference speed (rad/s)");
    speed.ylabel = "rad/s";
    speed.lines.push_back(Series(rec, "reference (teleop request)", kOrange, [j](const CycleSample& s) {
      return s.request_kind == MotionKind::kJointVelocity ? s.request_qd[j] : 0.0;
    }));
    speed.lines.push_back(Series(rec, "command after safety", kGreen,
                                 [j](const CycleSample& s) { return s.qd_ref[j]; }));
    speed.lines.push_back(Series(rec, "actual speed (twin)", kBlue,
                                 [j](const CycleSample& s) { return s.qd[j]; }));
    panels.push_back(speed);
  }
  return panels;
}

std::vector<PlotPanel> WallPanels(const Recording& rec, const PlotMarks& marks) {
  const double t1 = EndTime(rec);
  const double margin_mm = rec.wall_margin * 1e3;
  const int walls = static_cast<int>(rec.walls.size());
  const std::string margin_name =
      "margin " + std::to_string(static_cast<int>(std::lround(margin_mm))) + " mm";
  auto panel = [&](const std::string& title) {
    PlotPanel p = TimePanel(rec, marks, title);
    p.ylabel = "mm";
    p.bands.push_back({"", 0.0, margin_mm, kOrange, 0.14});
    return p;
  };
  auto references = [&](PlotPanel* p) {
    p->lines.push_back(render::HorizontalLine(margin_name, margin_mm, 0, t1, kOrange));
    p->lines.push_back(render::HorizontalLine("wall", 0.0, 0, t1, kRed));
  };
  // the geom nearest to a wall where the wall came closest: "table: link_3"
  auto closest = [&](int w, double* best) {
    *best = INFINITY;
    int geom = -1;
    for (const CycleSample& s : rec.samples)
      if (s.wall_distance[w] < *best) *best = s.wall_distance[w], geom = s.wall_geom[w];
    return rec.walls[w] + (geom >= 0 ? ": " + rec.geoms[geom] : "");
  };

  // the nearest wall over time, and every wall
  PlotPanel nearest = panel("whole body: distance of the robot to the nearest virtual wall (mm)");
  int nearest_wall = -1;
  double nearest_m = INFINITY;
  std::string nearest_name;
  for (int w = 0; w < walls; ++w) {
    double best;
    const std::string name = closest(w, &best);
    if (best < nearest_m) nearest_m = best, nearest_wall = w, nearest_name = name;
  }
  nearest.lines.push_back(Series(rec, nearest_wall >= 0 ? "closest: " + nearest_name : "no wall",
                                 kBlue, [walls](const CycleSample& s) { return NearestWallMm(s, walls); }));
  references(&nearest);
  PlotPanel each = panel("whole body: distance of the nearest robot geom to each virtual wall (mm)");
  for (int w = 0; w < walls; ++w) {
    double best;
    each.lines.push_back(Series(rec, closest(w, &best), kWallColors[w % std::size(kWallColors)],
                                [w](const CycleSample& s) { return s.wall_distance[w] * 1e3; }));
  }
  references(&each);

  // the critical band zoomed: from past the deepest point (or a fifth of the margin
  // behind the wall) to 1.25 margins (the band, and the approach into it), so
  // millimetres read at the scale of the margin
  const double band_mm = margin_mm > 0.0 ? margin_mm : 10.0;
  const double least_mm = nearest_m * 1e3;
  PlotPanel zoom = panel("critical band, zoomed: the nearest wall's distance from " +
                         Fmt("%.0f", 1.25 * band_mm) + " mm down to past the deepest point (mm)");
  zoom.lines.push_back(nearest.lines.front());
  references(&zoom);
  zoom.ymax = 1.25 * band_mm;
  zoom.ymin = std::isfinite(least_mm) && least_mm < 0.0 ? 1.15 * least_mm : -0.2 * band_mm;
  if (std::isfinite(least_mm) && least_mm < zoom.ymax) {
    // the deepest (or closest) instant, labelled
    double t = 0.0;
    for (const CycleSample& s : rec.samples)
      if (NearestWallMm(s, walls) == least_mm) {
        t = s.t;
        break;
      }
    zoom.points.push_back({(least_mm < 0.0 ? "deepest " : "closest ") + Fmt("%.1f", least_mm) +
                               " mm at " + Fmt("%.2f", t) + " s",
                           t, least_mm, least_mm < 0.0 ? kRed : kDark, false, false});
  }
  return {nearest, each, zoom};
}

std::vector<PlotPanel> TimelinePanels(const Recording& rec, const PlotMarks& marks) {
  // lanes from the top: states, the modes seen, every safety code raised
  struct Lane {
    std::string name;
    std::function<bool(const CycleSample&)> on;
  };
  std::vector<Lane> lanes;
  lanes.push_back({"engaged", [](const CycleSample& s) { return s.engaged; }});
  lanes.push_back({"hands tracked", [](const CycleSample& s) { return s.tracking; }});
  for (int m = 0; m <= static_cast<int>(teleop::TeleopMode::kIdle); ++m) {
    const auto mode = static_cast<teleop::TeleopMode>(m);
    const bool seen = std::any_of(rec.samples.begin(), rec.samples.end(),
                                  [&](const CycleSample& s) { return s.mode == mode; });
    if (seen)
      lanes.push_back({std::string("mode ") + stack::ModeName(mode),
                       [mode](const CycleSample& s) { return s.mode == mode; }});
  }
  for (int c = 1; c < kNumSafetyCodes; ++c) {
    const std::uint32_t bit = 1u << c;
    const bool seen = std::any_of(rec.samples.begin(), rec.samples.end(),
                                  [&](const CycleSample& s) { return (s.raised & bit) != 0; });
    if (seen)
      lanes.push_back({std::string(SafetyCodeName(static_cast<SafetyCode>(c))),
                       [bit](const CycleSample& s) { return (s.raised & bit) != 0; }});
  }
  PlotPanel p = TimePanel(rec, marks, "timeline: engagement, mode and safety status (lane high = active)");
  const int n = static_cast<int>(lanes.size());
  p.ymin = -0.25;
  p.ymax = n - 0.1;
  p.height = 90 + 28 * n;
  for (int k = 0; k < n; ++k) {
    const double base = n - 1 - k;
    const auto& on = lanes[k].on;
    const Rgb rgb = kPalette[k % std::size(kPalette)];
    // the lanes are labelled in place: the legend lists the marker only
    p.lines.push_back(Series(rec, "", rgb, [&](const CycleSample& s) { return base + (on(s) ? 0.7 : 0.0); },
                             true));
    p.lanes.push_back({base + 0.35, lanes[k].name});
    // every other lane on a light stripe
    if (k % 2 == 0) p.bands.push_back({"", base - 0.15, base + 0.85, {0.5f, 0.5f, 0.55f}, 0.07});
  }
  return {p};
}

std::vector<PlotPanel> PathPanels(const Recording& rec, const PlotMarks& marks) {
  return {PathView(rec, marks, 0, 1, "top view (x-y): the TCP's path and the robot point nearest to a wall"),
          PathView(rec, marks, 0, 2, "side view (x-z): the TCP's path and the robot point nearest to a wall")};
}

PlotFiles WriteScenarioPlots(const Recording& rec, const std::vector<int>& joints,
                             const std::string& dir, const PlotMarks& marks) {
  namespace fs = std::filesystem;
  PlotFiles files;
  auto write = [&](const std::vector<PlotPanel>& panels, const char* name) {
    const std::string path = (fs::path(dir) / name).string();
    render::WriteSvg(path, panels);
    return path;
  };
  files.response = write(ResponsePanels(rec, joints, marks), "response.svg");
  files.walls = write(WallPanels(rec, marks), "walls.svg");
  files.timeline = write(TimelinePanels(rec, marks), "timeline.svg");
  files.paths = write(PathPanels(rec, marks), "paths.svg");
  return files;
}

}  // namespace handjog::scenario
