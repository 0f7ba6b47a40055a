#include "scenario/scenario_plots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include "render/image.h"

namespace handjog::scenario {
namespace {

using render::PlotLine;
using render::PlotPanel;
using Rgb = std::array<float, 3>;

constexpr Rgb kBlue = {0.12f, 0.35f, 0.75f};
constexpr Rgb kOrange = {0.95f, 0.5f, 0.05f};
constexpr Rgb kGreen = {0.15f, 0.6f, 0.2f};
constexpr Rgb kGrey = {0.55f, 0.55f, 0.55f};
constexpr Rgb kRed = {0.85f, 0.1f, 0.1f};
constexpr Rgb kPurple = {0.55f, 0.25f, 0.7f};
constexpr Rgb kPalette[] = {kBlue, kOrange, kGreen, kPurple, kRed, {0.1f, 0.6f, 0.65f},
                            {0.6f, 0.45f, 0.2f}, {0.85f, 0.3f, 0.6f}, kGrey,
                            {0.3f, 0.3f, 0.3f}, {0.5f, 0.7f, 0.1f}, {0.2f, 0.2f, 0.6f}};

// walls: none orange or red, those mark the margin and the wall
constexpr Rgb kWallColors[] = {kBlue, kGreen, kPurple, {0.1f, 0.6f, 0.65f}, {0.6f, 0.45f, 0.2f},
                               {0.85f, 0.3f, 0.6f}, kGrey, {0.3f, 0.3f, 0.3f}};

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

}  // namespace

std::vector<PlotPanel> ResponsePanels(const Recording& rec, std::vector<int> joints) {
  if (joints.empty()) joints.push_back(JointThatMovedMost(rec));
  const double t1 = EndTime(rec);
  std::vector<PlotPanel> panels;
  for (int j : joints) {
    const std::string jn = "joint " + std::to_string(j + 1);
    PlotPanel pos;
    pos.title = jn + ": actual position (rad, twin ground truth)";
    pos.xmin = 0.0;
    pos.xmax = t1;
    pos.lines.push_back(Series(rec, "position q (twin)", kBlue, [j](const CycleSample& s) { return s.q[j]; }));
    pos.lines.push_back(Series(rec, "reference position q_ref", kGrey,
                               [j](const CycleSample& s) { return s.q_ref[j]; }));
    // the limit and the start of its margin, when the run comes near them
    double lo = INFINITY, hi = -INFINITY;
    for (const CycleSample& s : rec.samples) lo = std::min(lo, s.q[j]), hi = std::max(hi, s.q[j]);
    const double near = 3.0 * rec.joint_margin;
    if (rec.upper[j] - hi <= near) {
      pos.lines.push_back(render::HorizontalLine("upper limit", rec.upper[j], 0, t1, kRed));
      pos.lines.push_back(render::HorizontalLine("limit - margin", rec.upper[j] - rec.joint_margin,
                                                 0, t1, kOrange));
    }
    if (lo - rec.lower[j] <= near) {
      pos.lines.push_back(render::HorizontalLine("lower limit", rec.lower[j], 0, t1, kRed));
      pos.lines.push_back(render::HorizontalLine("limit + margin", rec.lower[j] + rec.joint_margin,
                                                 0, t1, kOrange));
    }
    panels.push_back(pos);

    PlotPanel speed;
    speed.title = jn + ": reference speed (rad/s)";
    speed.xmin = 0.0;
    speed.xmax = t1;
    speed.lines.push_back(Series(rec, "reference (teleop request)", kOrange, [j](const CycleSample& s) {
      return s.request_kind == MotionKind::kJointVelocity ? s.request_qd[j] : 0.0;
    }));
    speed.lines.push_back(Series(rec, "command after safety", kGreen,
                                 [j](const CycleSample& s) { return s.qd_ref[j]; }));
    speed.lines.push_back(Series(rec, "actual speed (twin)", kBlue,
                                 [j](const CycleSample& s) { return s.qd[j]; }));
    speed.lines.push_back(render::HorizontalLine("", 0.0, 0, t1, kGrey));
    panels.push_back(speed);
  }
  return panels;
}

std::vector<PlotPanel> WallPanels(const Recording& rec) {
  const double t1 = EndTime(rec);
  const double margin_mm = rec.wall_margin * 1e3;
  const int walls = static_cast<int>(rec.walls.size());
  auto panel = [&](const std::string& title) {
    PlotPanel p;
    p.title = title;
    p.xmin = 0.0;
    p.xmax = t1;
    p.yformat = "%.0f";
    return p;
  };
  auto references = [&](PlotPanel* p) {
    p->lines.push_back(render::HorizontalLine("margin " + std::to_string(static_cast<int>(
                                                  std::lround(margin_mm))) + " mm",
                                              margin_mm, 0, t1, kOrange));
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
  double nearest_mm = INFINITY;
  std::string nearest_name;
  for (int w = 0; w < walls; ++w) {
    double best;
    const std::string name = closest(w, &best);
    if (best < nearest_mm) nearest_mm = best, nearest_wall = w, nearest_name = name;
  }
  nearest.lines.push_back(Series(rec, nearest_wall >= 0 ? "closest: " + nearest_name : "no wall",
                                 kBlue, [walls](const CycleSample& s) {
                                   double d = INFINITY;
                                   for (int w = 0; w < walls; ++w) d = std::min(d, s.wall_distance[w]);
                                   return d * 1e3;
                                 }));
  references(&nearest);
  PlotPanel each = panel("whole body: distance of the nearest robot geom to each virtual wall (mm)");
  for (int w = 0; w < walls; ++w) {
    double best;
    each.lines.push_back(Series(rec, closest(w, &best), kWallColors[w % std::size(kWallColors)],
                                [w](const CycleSample& s) { return s.wall_distance[w] * 1e3; }));
  }
  references(&each);
  return {nearest, each};
}

std::vector<PlotPanel> TimelinePanels(const Recording& rec) {
  // lanes from the top: states, the modes seen, every safety code raised
  struct Lane {
    std::string name;
    std::function<bool(const CycleSample&)> on;
  };
  std::vector<Lane> lanes;
  lanes.push_back({"engaged", [](const CycleSample& s) { return s.engaged; }});
  lanes.push_back({"hands tracked", [](const CycleSample& s) { return s.tracking; }});
  for (int m = 0; m < 8; ++m) {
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
  PlotPanel p;
  p.title = "timeline: mode, engagement and safety status (lane high = active)";
  p.xmin = 0.0;
  p.xmax = EndTime(rec);
  p.yticks = false;
  const int n = static_cast<int>(lanes.size());
  p.ymin = -0.3;
  p.ymax = n + 0.1;
  for (int k = 0; k < n; ++k) {
    const double base = n - 1 - k;
    const auto& on = lanes[k].on;
    p.lines.push_back(Series(rec, lanes[k].name, kPalette[k % std::size(kPalette)],
                             [&](const CycleSample& s) { return base + (on(s) ? 0.75 : 0.0); },
                             true));
  }
  return {p};
}

PlotFiles WriteScenarioPlots(const Recording& rec, const std::vector<int>& joints,
                             const std::string& dir) {
  namespace fs = std::filesystem;
  PlotFiles files;
  const auto response = ResponsePanels(rec, joints);
  const auto walls = WallPanels(rec);
  const auto timeline = TimelinePanels(rec);
  const int lanes = static_cast<int>(timeline.front().lines.size());
  auto write = [&](const std::vector<PlotPanel>& panels, int height, const char* name) {
    render::PlotRenderer plot(1000, height);
    const std::string path = (fs::path(dir) / name).string();
    render::WritePng(path, plot.Render(panels));
    return path;
  };
  files.response = write(response, 330 * static_cast<int>(response.size()), "response.png");
  files.walls = write(walls, 660, "walls.png");
  files.timeline = write(timeline, std::max(260, 60 + 38 * lanes), "timeline.png");
  return files;
}

}  // namespace handjog::scenario
