#include "render/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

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

TEST(PlotRendererTest, DrawsLinesInTheirColours) {
  PlotRenderer r(600, 400);
  PlotPanel p;
  p.title = "test";
  PlotLine red;
  red.name = "red";
  red.rgb = {1, 0, 0};
  PlotLine blue;
  blue.name = "blue";
  blue.rgb = {0, 0, 1};
  for (int i = 0; i <= 100; ++i) {
    red.x.push_back(i * 0.1);
    red.y.push_back(std::sin(i * 0.1));
    blue.x.push_back(i * 0.1);
    blue.y.push_back(-0.5);
  }
  p.lines = {red, blue};
  const Image img = r.Render({p, p});
  ASSERT_EQ(img.width, 600);
  ASSERT_EQ(img.height, 400);
  long reds = 0, blues = 0, top_blues = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* px = &img.rgb[3 * (y * img.width + x)];
      if (px[0] > 200 && px[1] < 60 && px[2] < 60) ++reds;
      if (px[2] > 200 && px[0] < 60 && px[1] < 60) {
        ++blues;
        if (y < img.height / 2) ++top_blues;
      }
    }
  EXPECT_GT(reds, 300);
  EXPECT_GT(blues, 300);
  // two panels: both halves have the blue line
  EXPECT_GT(top_blues, 100);
  EXPECT_LT(top_blues, blues);
}

TEST(PlotRendererTest, RejectsBadInput) {
  EXPECT_THROW(PlotRenderer(0, 10), std::invalid_argument);
  PlotRenderer r(100, 100);
  EXPECT_THROW(r.Render({}), std::invalid_argument);
}

}  // namespace
}  // namespace handjog::render
