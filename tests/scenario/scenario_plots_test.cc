// The plots of a failing run (tests/fixtures/wall_stop_unguarded.yaml: the tcp
// about 9 mm into the table), written by the runner as SVG: the failure marked on
// every time plot, the penetration readable in the zoomed band, the path views
// drawn from what the recorder adds per cycle (TCP, the point nearest to a wall)
// and once (the cell's walls and boxes).

#include "scenario/scenario_plots.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "common/child_process.h"
#include "common/files.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

namespace fs = std::filesystem;

const std::string kFixture = "/tests/fixtures/wall_stop_unguarded.yaml";

// rendered and written once: the plots come from the runner, after the verdicts
const ScenarioResult& FailingRun() {
  static const ScenarioResult result = [] {
    RunOptions o;
    o.out_dir = testing::TempDir("failing_run").string();
    return RunScenario(LoadScenario(testing::kRoot + kFixture), o);
  }();
  return result;
}

PlotMarks MarksOf(const ScenarioResult& r) {
  PlotMarks m;
  m.failure_s = r.first_failure_s;
  return m;
}

double DeepestMm(const Recording& rec) {
  double least = INFINITY;
  for (const CycleSample& s : rec.samples)
    for (std::size_t w = 0; w < rec.walls.size(); ++w) least = std::min(least, s.wall_distance[w] * 1e3);
  return least;
}

TEST(ScenarioPlotsTest, TheZoomedBandMakesThePenetrationVisible) {
  const ScenarioResult& r = FailingRun();
  ASSERT_FALSE(r.passed);
  const double deepest = DeepestMm(r.recording);
  // the fixture's penetration: the TCP about 9 mm behind the table's wall, the
  // whole body (the fingers) deeper still
  ASSERT_LT(deepest, -5.0);
  const auto panels = WallPanels(r.recording, MarksOf(r));
  ASSERT_EQ(panels.size(), 3u);
  const render::PlotPanel& zoom = panels[2];
  // the range holds the deepest point with air, and spans less than 10 x its depth:
  // on a 300 mm scale 9 mm was a pixel row or two, here it is a tenth of the panel
  EXPECT_LT(zoom.ymin, deepest);
  EXPECT_GT(zoom.ymax, r.recording.wall_margin * 1e3);
  EXPECT_LT(zoom.ymax - zoom.ymin, 10.0 * -deepest);
  // the margin band, and the deepest instant labelled
  ASSERT_FALSE(zoom.bands.empty());
  EXPECT_DOUBLE_EQ(zoom.bands[0].y0, 0.0);
  EXPECT_DOUBLE_EQ(zoom.bands[0].y1, r.recording.wall_margin * 1e3);
  ASSERT_EQ(zoom.points.size(), 1u);
  EXPECT_DOUBLE_EQ(zoom.points[0].y, deepest);
  EXPECT_EQ(zoom.points[0].label.rfind("deepest -", 0), 0u) << zoom.points[0].label;
}

TEST(ScenarioPlotsTest, EveryTimePlotMarksTheFirstFailure) {
  const ScenarioResult& r = FailingRun();
  ASSERT_TRUE(r.first_failure_s);
  const PlotMarks marks = MarksOf(r);
  std::vector<render::PlotPanel> all = ResponsePanels(r.recording, {}, marks);
  for (const auto& group : {WallPanels(r.recording, marks), TimelinePanels(r.recording, marks)})
    all.insert(all.end(), group.begin(), group.end());
  for (const render::PlotPanel& p : all) {
    ASSERT_EQ(p.markers.size(), 1u) << p.title;
    EXPECT_DOUBLE_EQ(p.markers[0].x, *r.first_failure_s) << p.title;
    EXPECT_GE(p.markers[0].x, p.xmin);
    EXPECT_LE(p.markers[0].x, p.xmax);
  }
  // a passing run has none
  for (const render::PlotPanel& p : WallPanels(r.recording)) EXPECT_TRUE(p.markers.empty());
}

TEST(ScenarioPlotsTest, TheRunnerWritesFourWellFormedSvgsAfterTheVerdicts) {
  const ScenarioResult& r = FailingRun();
  const nlohmann::json& plots = r.report["plots"];
  // the keys of before, and the path views
  EXPECT_EQ(plots["response"], "response.svg");
  EXPECT_EQ(plots["walls"], "walls.svg");
  EXPECT_EQ(plots["timeline"], "timeline.svg");
  EXPECT_EQ(plots["paths"], "paths.svg");
  char at[32];
  std::snprintf(at, sizeof at, "first failure %.3f s", *r.first_failure_s);
  for (const std::string& f : {r.plots.response, r.plots.walls, r.plots.timeline, r.plots.paths}) {
    ASSERT_TRUE(fs::exists(f)) << f;
    // small enough for a page: every line decimated
    EXPECT_LT(fs::file_size(f), 400000u) << f;
    const std::string svg = testing::ReadText(f);
    EXPECT_NE(svg.find(f == r.plots.paths ? ">TCP at first failure" : ">first failure"), std::string::npos) << f;
    if (f != r.plots.paths) {
      EXPECT_NE(svg.find(at), std::string::npos) << f;
    }
  }
  const std::string timeline = testing::ReadText(r.plots.timeline);
  for (const char* lane : {">engaged</text>", ">hands tracked</text>", ">mode linear</text>"})
    EXPECT_NE(timeline.find(lane), std::string::npos) << lane;
  const std::string paths = testing::ReadText(r.plots.paths);
  for (const char* part : {">TCP path</text>", ">wall table</text>", ">virtual walls (far side shaded)</text>",
                           ">box (at start)</text>", ">start</text>"})
    EXPECT_NE(paths.find(part), std::string::npos) << part;
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "xmllint (Debian's libxml2-utils) not installed: scripts/install-deps.sh --test";
  for (const std::string& f : {r.plots.response, r.plots.walls, r.plots.timeline, r.plots.paths}) {
    const testing::CommandResult x = testing::RunCommand("xmllint --noout '" + f + "' 2>&1");
    EXPECT_EQ(x.exit_code, 0) << f << ": " << x.output;
  }
}

TEST(ScenarioPlotsTest, TheRecorderKeepsThePathsAndTheCellsOutlines) {
  const ScenarioResult& r = FailingRun();
  const Recording& rec = r.recording;
  // the TCP starts where the URDF puts it at the start pose (the twin agrees to 1 um)
  const ScenarioSpec spec = LoadScenario(testing::kRoot + kFixture);
  const Isometry3d tcp0 = kinematics::TcpPose(kinematics::RobotModel::FromUrdfFile(spec.robot), spec.start_q);
  EXPECT_LT((rec.samples.front().tcp - tcp0.translation()).norm(), 1e-6);
  // the nearest point lies on its wall's plane at the recorded distance: it is the
  // point of the nearest geom deepest toward that wall
  std::vector<const CellOutline*> walls;
  for (const CellOutline& o : rec.outlines)
    if (o.wall) walls.push_back(&o);
  ASSERT_EQ(walls.size(), rec.walls.size());
  long judged = 0;
  for (const CycleSample& s : rec.samples) {
    ASSERT_GE(s.nearest_wall, 0) << "t=" << s.t;
    const CellOutline& w = *walls[s.nearest_wall];
    EXPECT_EQ(w.name, rec.walls[s.nearest_wall]);
    const double d = w.shape.rot.col(2).dot(s.nearest_point - w.shape.pos);
    EXPECT_NEAR(d, s.wall_distance[s.nearest_wall], 1e-9) << "t=" << s.t;
    for (std::size_t k = 0; k < rec.walls.size(); ++k)
      EXPECT_LE(s.wall_distance[s.nearest_wall], s.wall_distance[k]);
    ++judged;
  }
  EXPECT_EQ(judged, static_cast<long>(rec.samples.size()));
  // the obstacles: the table, the cabinet and the cube (geom "box") as boxes, the
  // cube movable
  auto find = [&](const std::string& name) -> const CellOutline* {
    for (const CellOutline& o : rec.outlines)
      if (!o.wall && o.name == name) return &o;
    return nullptr;
  };
  for (const char* box : {"table", "cabinet", "box"}) {
    const CellOutline* o = find(box);
    ASSERT_NE(o, nullptr) << box;
    EXPECT_EQ(o->shape.type, GeomType::kBox) << box;
  }
  EXPECT_TRUE(find("box")->moves);
  EXPECT_FALSE(find("table")->moves);
}

TEST(ScenarioPlotsTest, PathViewsDrawTheTcpAgainstTheWallsEdgeOn) {
  const ScenarioResult& r = FailingRun();
  const auto panels = PathPanels(r.recording, MarksOf(r));
  ASSERT_EQ(panels.size(), 2u);
  const render::PlotPanel& top = panels[0];
  const render::PlotPanel& side = panels[1];
  EXPECT_TRUE(top.equal_aspect);
  EXPECT_EQ(top.ylabel, "y (m)");
  EXPECT_EQ(side.ylabel, "z (m)");
  // the TCP's path: the first sample's x-y and x-z
  const CycleSample& s0 = r.recording.samples.front();
  EXPECT_DOUBLE_EQ(top.lines[0].x[0], s0.tcp[0]);
  EXPECT_DOUBLE_EQ(top.lines[0].y[0], s0.tcp[1]);
  EXPECT_DOUBLE_EQ(side.lines[0].y[0], s0.tcp[2]);
  EXPECT_LE(top.lines[0].x.size(), 1501u);
  // the table's wall (normal +z) is edge-on from the side, not from above
  auto has_label = [](const render::PlotPanel& p, const std::string& label) {
    return std::any_of(p.shapes.begin(), p.shapes.end(),
                       [&](const render::PlotShape& s) { return s.label == label; });
  };
  EXPECT_TRUE(has_label(side, "wall table"));
  EXPECT_FALSE(has_label(top, "wall table"));
  EXPECT_TRUE(has_label(top, "wall front"));
  // the side view's range holds the table's wall and the deepest TCP point
  double zmin = INFINITY;
  for (const CycleSample& s : r.recording.samples) zmin = std::min(zmin, s.tcp[2]);
  EXPECT_LT(side.ymin, zmin);
  // the failure's place, crossed
  ASSERT_GE(side.points.size(), 3u);
  EXPECT_TRUE(side.points[2].cross);
  EXPECT_EQ(side.points[2].label.rfind("TCP at first failure", 0), 0u);
}

}  // namespace
}  // namespace handjog::scenario
