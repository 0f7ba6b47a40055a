#include "render/svg_plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/child_process.h"
#include "common/files.h"

namespace handjog::render {
namespace {

TEST(DecimateTest, StepLineKeepsEveryChangeAsAStaircase) {
  PlotLine l;
  l.step = true;
  for (int i = 0; i < 5000; ++i) {
    l.x.push_back(i * 0.004);
    l.y.push_back(i >= 1000 && i < 3000 ? 1.0 : 0.0);
  }
  const PlotLine d = Decimate(l, 1000);
  // start, rise (old value then new), fall (old then new), end
  ASSERT_EQ(d.x.size(), 6u);
  EXPECT_DOUBLE_EQ(d.x[1], 4.0);
  EXPECT_DOUBLE_EQ(d.y[1], 0.0);
  EXPECT_DOUBLE_EQ(d.x[2], 4.0);
  EXPECT_DOUBLE_EQ(d.y[2], 1.0);
  EXPECT_DOUBLE_EQ(d.x[4], 12.0);
  EXPECT_DOUBLE_EQ(d.y[4], 0.0);
  EXPECT_DOUBLE_EQ(d.x.back(), l.x.back());
}

TEST(DecimateTest, ContinuousLineKeepsPeaksWithinTheBudget) {
  PlotLine l;
  for (int i = 0; i < 10000; ++i) {
    l.x.push_back(i);
    l.y.push_back(i == 7777 ? 5.0 : i == 1234 ? -3.0 : std::sin(i * 0.001));
  }
  const PlotLine d = Decimate(l, 1000);
  EXPECT_LE(d.x.size(), 1000u);
  double hi = -INFINITY, lo = INFINITY;
  for (double y : d.y) hi = std::max(hi, y), lo = std::min(lo, y);
  EXPECT_DOUBLE_EQ(hi, 5.0);
  EXPECT_DOUBLE_EQ(lo, -3.0);
  for (std::size_t i = 1; i < d.x.size(); ++i) EXPECT_LT(d.x[i - 1], d.x[i]);
  // short lines pass unchanged
  PlotLine s;
  s.x = {0, 1, 2};
  s.y = {3, 4, 5};
  EXPECT_EQ(Decimate(s, 1000).y, s.y);
}

// A tick step is {1, 2, 5} x 10^k: its mantissa, rounded, is one of those.
bool IsNiceStep(double step) {
  const double m = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  return std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9;
}

// Every value a multiple of the step, ascending, inside [lo, hi], at most max.
void ExpectNice(const Ticks& t, double lo, double hi, int max) {
  ASSERT_FALSE(t.values.empty());
  EXPECT_TRUE(IsNiceStep(t.step)) << t.step;
  EXPECT_LE(static_cast<int>(t.values.size()), max);
  for (std::size_t i = 0; i < t.values.size(); ++i) {
    const double v = t.values[i];
    EXPECT_NEAR(v / t.step, std::round(v / t.step), 1e-6) << v;
    EXPECT_GE(v, lo - 1e-9 * std::abs(t.step));
    EXPECT_LE(v, hi + 1e-9 * std::abs(t.step));
    if (i > 0) {
      EXPECT_NEAR(v - t.values[i - 1], t.step, 1e-9 * t.step);
    }
  }
}

bool HasZero(const Ticks& t) {
  for (double v : t.values)
    if (v == 0.0 && !std::signbit(v)) return true;
  return false;
}

TEST(NiceTicksTest, TheIssuesRangesGetRoundSteps) {
  // 0.9, 1.9, 2.8 s was the old x axis: now 0, 0.5, ... 2.5
  Ticks t = NiceTicks(0.0, 2.8, 8);
  ExpectNice(t, 0.0, 2.8, 8);
  EXPECT_DOUBLE_EQ(t.step, 0.5);
  EXPECT_EQ(t.values, (std::vector<double>{0.0, 0.5, 1.0, 1.5, 2.0, 2.5}));
  EXPECT_EQ(t.decimals, 1);
  // -0.11 .. 0.47 rad: -0.1 .. 0.4 by 0.1, 0 among them
  t = NiceTicks(-0.11, 0.47, 8);
  ExpectNice(t, -0.11, 0.47, 8);
  EXPECT_DOUBLE_EQ(t.step, 0.1);
  ASSERT_EQ(t.values.size(), 6u);
  EXPECT_DOUBLE_EQ(t.values.front(), -0.1);
  EXPECT_DOUBLE_EQ(t.values.back(), 0.4);
  EXPECT_TRUE(HasZero(t));
  // -300 .. 9.5 mm: by 50 down from 0
  t = NiceTicks(-300.0, 9.5, 8);
  ExpectNice(t, -300.0, 9.5, 8);
  EXPECT_DOUBLE_EQ(t.step, 50.0);
  EXPECT_DOUBLE_EQ(t.values.front(), -300.0);
  EXPECT_TRUE(HasZero(t));
  // the finest step that fits: 2 is refused for 0..10 in 5 ticks (6 of them)
  t = NiceTicks(0.0, 10.0, 5);
  EXPECT_DOUBLE_EQ(t.step, 5.0);
  EXPECT_DOUBLE_EQ(NiceTicks(0.0, 10.0, 6).step, 2.0);
}

TEST(NiceTicksTest, ZeroIsATickWheneverTheRangeSpansIt) {
  const std::pair<double, double> ranges[] = {{-1.0, 1.0},    {-0.003, 17.0}, {-7.3, 0.02},
                                              {-12.5, 130.0}, {-1e-7, 3e-6},  {-4e11, 2e9},
                                              {-0.01, 0.01},  {0.0, 1.0},     {-2.0, 0.0}};
  for (const auto& [lo, hi] : ranges)
    for (int max : {3, 5, 8, 12}) {
      const Ticks t = NiceTicks(lo, hi, max);
      ExpectNice(t, lo, hi, max);
      // a range that spans 0 has it as a tick
      if (lo <= 0.0 && hi >= 0.0) {
        EXPECT_TRUE(HasZero(t)) << lo << ".." << hi << " max " << max;
      }
    }
}

TEST(NiceTicksTest, TinyHugeFlatAndReversedRanges) {
  Ticks t = NiceTicks(0.0, 3e-9, 6);
  ExpectNice(t, 0.0, 3e-9, 6);
  EXPECT_DOUBLE_EQ(t.step, 1e-9);
  EXPECT_EQ(TickLabel(2e-9, t), "2e-09");
  t = NiceTicks(-2e12, 5e12, 8);
  ExpectNice(t, -2e12, 5e12, 8);
  EXPECT_DOUBLE_EQ(t.step, 1e12);
  EXPECT_TRUE(HasZero(t));
  EXPECT_EQ(TickLabel(3e12, t), "3e+12");
  // lo == hi: widened by a tenth of the value, the value a tick
  t = NiceTicks(5.0, 5.0, 6);
  ExpectNice(t, 4.5, 5.5, 6);
  EXPECT_NE(std::find(t.values.begin(), t.values.end(), 5.0), t.values.end());
  t = NiceTicks(0.0, 0.0, 5);
  ExpectNice(t, -1.0, 1.0, 5);
  EXPECT_TRUE(HasZero(t));
  // reversed is swapped; non-finite has no ticks
  EXPECT_EQ(NiceTicks(2.8, 0.0, 8).values, NiceTicks(0.0, 2.8, 8).values);
  EXPECT_TRUE(NiceTicks(0.0, INFINITY, 8).values.empty());
  EXPECT_TRUE(NiceTicks(NAN, 1.0, 8).values.empty());
  // fewer than 2 ticks asked is 2
  EXPECT_LE(NiceTicks(0.0, 1.0, 0).values.size(), 2u);
}

TEST(NiceTicksTest, LabelsHaveTheStepsDecimalsAndNoNegativeZero) {
  const Ticks t = NiceTicks(-0.11, 0.47, 8);
  std::vector<std::string> labels;
  for (double v : t.values) labels.push_back(TickLabel(v, t));
  EXPECT_EQ(labels, (std::vector<std::string>{"-0.1", "0", "0.1", "0.2", "0.3", "0.4"}));
  const Ticks mm = NiceTicks(-300.0, 9.5, 8);
  EXPECT_EQ(TickLabel(-300.0, mm), "-300");
  EXPECT_EQ(TickLabel(-0.0, mm), "0");
  // a rounding residue of zero prints as zero
  const Ticks fine = NiceTicks(-0.02, 0.05, 8);
  EXPECT_DOUBLE_EQ(fine.step, 0.01);
  EXPECT_EQ(TickLabel(-1e-18, fine), "0");
  EXPECT_EQ(TickLabel(0.03, fine), "0.03");
}

// A panel with everything a scenario's plots use.
PlotPanel EveryPart() {
  PlotPanel p;
  p.title = "distance <to> the wall & more";
  p.ylabel = "mm";
  PlotLine d;
  d.name = "nearest \"geom\"";
  d.rgb = {0.1f, 0.3f, 0.8f};
  for (int i = 0; i <= 5000; ++i) {
    d.x.push_back(i * 0.001);
    d.y.push_back(i == 2500 ? NAN : 300.0 * std::cos(i * 0.001));
  }
  p.lines = {d, HorizontalLine("wall", 0.0, 0.0, 5.0, {0.8f, 0.1f, 0.1f})};
  p.bands.push_back({"margin band", 0.0, 30.0, {0.9f, 0.5f, 0.05f}, 0.15});
  p.markers.push_back({"first failure: wall_stop", "first failure 2.310 s", 2.31, {0.7f, 0.0f, 0.3f}});
  p.points.push_back({"deepest -9.4 mm", 2.31, -9.4, {0.8f, 0.1f, 0.1f}, true, false});
  p.shapes.push_back({"boxes", "table", std::nullopt, {{0.5, -100.0}, {1.5, -100.0}, {1.5, 0.0}},
                      {0.4f, 0.4f, 0.5f}, 0.2, true});
  return p;
}

TEST(SvgPlotTest, WritesWellFormedSvgWithLegendMarkerAndLanes) {
  PlotPanel lanes;
  lanes.title = "timeline";
  lanes.lanes = {{0.35, "engaged"}, {1.35, "halt_wall"}};
  PlotLine on;
  on.step = true;
  on.x = {0.0, 1.0, 2.0, 3.0};
  on.y = {0.0, 0.7, 0.7, 0.0};
  lanes.lines = {on};
  lanes.markers = EveryPart().markers;
  const std::string svg = RenderSvg({EveryPart(), lanes}, 900);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("width=\"900\""), std::string::npos);
  // the legend names, escaped; the marker's label; the lanes; nice y ticks
  EXPECT_NE(svg.find(">nearest &quot;geom&quot;</text>"), std::string::npos);
  EXPECT_NE(svg.find(">margin band</text>"), std::string::npos);
  EXPECT_NE(svg.find(">first failure 2.310 s</text>"), std::string::npos);
  EXPECT_NE(svg.find(">first failure: wall_stop</text>"), std::string::npos);
  EXPECT_NE(svg.find(">distance &lt;to&gt; the wall &amp; more</text>"), std::string::npos);
  EXPECT_NE(svg.find(">engaged</text>"), std::string::npos);
  EXPECT_NE(svg.find(">halt_wall</text>"), std::string::npos);
  EXPECT_NE(svg.find(">table</text>"), std::string::npos);
  EXPECT_NE(svg.find(">-300</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">-0</text>"), std::string::npos);
  // the NaN breaks the line: two pen-downs in the one path of the series
  const std::size_t path = svg.find("<path clip-path");
  ASSERT_NE(path, std::string::npos);
  const std::string d = svg.substr(path, svg.find("/>", path) - path);
  EXPECT_EQ(std::count(d.begin(), d.end(), 'M'), 2);
  // one clip per panel, the data drawn through it
  EXPECT_NE(svg.find("<clipPath id=\"clip0\">"), std::string::npos);
  EXPECT_NE(svg.find("<clipPath id=\"clip1\">"), std::string::npos);

  // well-formed XML, as a browser reads it
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "xmllint (Debian's libxml2-utils) not installed: scripts/install-deps.sh --test";
  const std::string file = (testing::TempDir("svg_plot") / "plot.svg").string();
  WriteSvg(file, {EveryPart(), lanes}, 900);
  EXPECT_EQ(testing::ReadText(file), svg);
  const testing::CommandResult r = testing::RunCommand("xmllint --noout '" + file + "' 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "");
}

TEST(SvgPlotTest, DecimatesLongLinesToBoundTheFile) {
  PlotPanel p;
  PlotLine l;
  for (int i = 0; i < 200000; ++i) {
    l.x.push_back(i * 1e-3);
    l.y.push_back(std::sin(i * 1e-2));
  }
  p.lines = {l};
  const std::string svg = RenderSvg({p});
  // at most kMaxLinePoints vertices of about 14 characters
  EXPECT_LT(svg.size(), 40000u);
  const std::size_t path = svg.find("<path clip-path");
  const std::string d = svg.substr(path, svg.find("/>", path) - path);
  EXPECT_LE(std::count(d.begin(), d.end(), 'L') + 1, kMaxLinePoints);
}

TEST(SvgPlotTest, EqualAspectGivesBothAxesOneScale) {
  PlotPanel p;
  p.equal_aspect = true;
  p.xmin = 0.0, p.xmax = 1.0, p.ymin = 0.0, p.ymax = 1.0;
  p.height = 400;
  // a unit square drawn as a shape: its pixel width equals its pixel height
  p.shapes.push_back({"", "", std::nullopt, {{0.0, 0.0}, {0.5, 0.0}, {0.5, 0.5}, {0.0, 0.5}},
                      {0.f, 0.f, 0.f}, 0.2, true});
  const std::string svg = RenderSvg({p}, 1000);
  const std::size_t at = svg.find("points=\"") + 8;
  const std::string pts = svg.substr(at, svg.find('"', at) - at);
  double x[4], y[4];
  ASSERT_EQ(std::sscanf(pts.c_str(), "%lf,%lf %lf,%lf %lf,%lf %lf,%lf", &x[0], &y[0], &x[1], &y[1],
                        &x[2], &y[2], &x[3], &y[3]),
            8);
  EXPECT_NEAR(x[1] - x[0], y[1] - y[2], 0.15);
  EXPECT_GT(x[1] - x[0], 50.0);
}

TEST(SvgPlotTest, RejectsBadInput) {
  EXPECT_THROW(RenderSvg({}), std::invalid_argument);
  EXPECT_THROW(RenderSvg({PlotPanel{}}, 0), std::invalid_argument);
  PlotPanel flat;
  flat.height = 0;
  EXPECT_THROW(RenderSvg({flat}), std::invalid_argument);
  EXPECT_THROW(WriteSvg("/nonexistent-dir/x/plot.svg", {PlotPanel{}}), std::runtime_error);
}

}  // namespace
}  // namespace handjog::render
