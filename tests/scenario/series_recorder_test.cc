// The recorded series of scenarios/joint_limit.yaml, judged as the robot-response
// plot is read: the reference keeps commanding joint 4 while its ground-truth
// position flattens at the limit, and reference and response never disagree in sign.

#include "scenario/series_recorder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/files.h"
#include "scenario/runner.h"
#include "scenario/scenario_plots.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

constexpr int kJ4 = 3;

const ScenarioResult& JointLimitRun() {
  static const ScenarioResult result = [] {
    RunOptions o;
    o.render = false;
    o.write = false;
    return RunScenario(LoadScenario(handjog::testing::kRoot + "/scenarios/joint_limit.yaml"), o);
  }();
  return result;
}

TEST(SeriesRecorderTest, OneSamplePerControlCycleWithGroundTruth) {
  const ScenarioResult& r = JointLimitRun();
  const Recording& rec = r.recording;
  ASSERT_EQ(static_cast<long>(rec.samples.size()), r.report["control_cycles"].get<long>());
  // 4 ms apart, from 0
  EXPECT_DOUBLE_EQ(rec.samples.front().t, 0.0);
  EXPECT_NEAR(rec.samples[1].t - rec.samples[0].t, 0.004, 1e-12);
  // the start pose of the scenario file is the twin's first position
  EXPECT_NEAR(rec.samples.front().q[kJ4], 150.0 * M_PI / 180.0, 1e-6);
  // the cell's six walls are known, and the robot geoms that can move in the cell
  // (not base_link, welded to the world, nor link_1's column, coaxial with joint_1)
  const std::vector<std::string> walls = {"front", "back", "left", "right", "ceiling", "table"};
  EXPECT_EQ(rec.walls, walls);
  const std::vector<std::string> geoms = {"link_1_shoulder", "link_2", "link_3", "link_4",
                                          "link_5", "link_6", "gripper", "finger_left",
                                          "pad_left", "finger_right", "pad_right"};
  EXPECT_EQ(rec.geoms, geoms);
  // the whole body stays inside every wall, each distance from a named geom
  for (const CycleSample& s : rec.samples)
    for (std::size_t w = 0; w < walls.size(); ++w) {
      EXPECT_GT(s.wall_distance[w], 0.0) << walls[w] << " at t=" << s.t;
      EXPECT_GE(s.wall_geom[w], 0);
      EXPECT_LT(s.wall_geom[w], static_cast<int>(geoms.size()));
    }
  EXPECT_EQ(JointThatMovedMost(rec), kJ4);
}

TEST(SeriesRecorderTest, JointLimitResponseFlattensWhileTheReferenceStillCommands) {
  const Recording& rec = JointLimitRun().recording;
  // the last stretch in which teleop asks joint 4 to move positive
  int last = -1;
  for (int i = 0; i < static_cast<int>(rec.samples.size()); ++i)
    if (rec.samples[i].request_kind == MotionKind::kJointVelocity &&
        rec.samples[i].request_qd[kJ4] > 0.0)
      last = i;
  ASSERT_GT(last, 0) << "the trace never commanded joint 4 positive";
  const int window = 250;  // the last second of commanding
  ASSERT_GT(last, window);
  double lo = INFINITY, hi = -INFINITY;
  for (int i = last - window; i <= last; ++i) {
    const CycleSample& s = rec.samples[i];
    EXPECT_EQ(s.request_kind, MotionKind::kJointVelocity) << "t=" << s.t;
    EXPECT_GT(s.request_qd[kJ4], 0.3) << "reference not commanding at t=" << s.t;
    lo = std::min(lo, s.q[kJ4]);
    hi = std::max(hi, s.q[kJ4]);
  }
  // flat: within 0.1 mrad over a second of full reference, and at the limit's margin
  EXPECT_LT(hi - lo, 1e-4);
  EXPECT_LE(hi, rec.upper[kJ4]);
  EXPECT_GE(hi, rec.upper[kJ4] - rec.joint_margin);
}

TEST(SeriesRecorderTest, NoSignMismatchBetweenReferenceSpeedAndPosition) {
  const Recording& rec = JointLimitRun().recording;
  // while the command after safety moves joint 4 positive (> 0.05 rad/s) for 40 ms
  // in a row, its ground-truth position rises over those 40 ms
  const int span = 10;
  int checked = 0;
  for (std::size_t i = 0; i + span < rec.samples.size(); ++i) {
    bool moving = true;
    for (int k = 0; k <= span; ++k) moving = moving && rec.samples[i + k].qd_ref[kJ4] > 0.05;
    if (!moving) continue;
    ++checked;
    EXPECT_GT(rec.samples[i + span].q[kJ4], rec.samples[i].q[kJ4]) << "t=" << rec.samples[i].t;
  }
  EXPECT_GT(checked, 100);
  // and the reference (teleop's request) is never negative in this run while the
  // joint never runs backwards more than 2 mrad from the furthest it reached
  double furthest = -INFINITY;
  double backslide = 0.0;
  for (const CycleSample& s : rec.samples) {
    EXPECT_GE(s.request_qd[kJ4], 0.0) << "t=" << s.t;
    furthest = std::max(furthest, s.q[kJ4]);
    backslide = std::max(backslide, furthest - s.q[kJ4]);
  }
  EXPECT_LT(backslide, 2e-3);
  // the command after safety has the request's sign whenever both are non-zero
  for (const CycleSample& s : rec.samples)
    if (std::abs(s.qd_ref[kJ4]) > 1e-9 && std::abs(s.request_qd[kJ4]) > 1e-9) {
      EXPECT_EQ(std::signbit(s.qd_ref[kJ4]), std::signbit(s.request_qd[kJ4])) << "t=" << s.t;
    }
}

TEST(ScenarioPlotsTest, ResponsePlotShowsTheLimitAndTheReference) {
  const Recording& rec = JointLimitRun().recording;
  const auto panels = ResponsePanels(rec, {});
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_NE(panels[0].title.find("joint 4"), std::string::npos);
  bool limit = false;
  for (const auto& l : panels[0].lines)
    if (l.name == "upper limit") {
      limit = true;
      EXPECT_DOUBLE_EQ(l.y[0], rec.upper[kJ4]);
    }
  EXPECT_TRUE(limit);
  EXPECT_EQ(panels[1].lines[0].name, "reference (teleop request)");
  EXPECT_EQ(panels[1].lines[0].y.size(), rec.samples.size());
  // chosen joints override the default
  EXPECT_NE(ResponsePanels(rec, {0, 1})[2].title.find("joint 2"), std::string::npos);
}

TEST(SeriesRecorderTest, SeriesCsvHasAWholeBodyColumnPairPerWall) {
  const Recording& rec = JointLimitRun().recording;
  const std::string path = (testing::TempDir("") / "series.csv").string();
  WriteRecordingCsv(rec, path);
  std::ifstream in(path);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  // the walls' columns end the header, in the recording's order, units in the names
  std::string walls;
  for (const std::string& w : rec.walls) walls += "," + w + "_wall_m," + w + "_nearest_geom";
  ASSERT_GE(header.size(), walls.size());
  EXPECT_EQ(header.substr(header.size() - walls.size()), walls);
  EXPECT_EQ(header.find("tcp_wall_m"), std::string::npos);  // the old point columns
  // the first row ends with the first sample's table distance and geom
  const CycleSample& s = rec.samples.front();
  char num[64];
  std::snprintf(num, sizeof(num), ",%.9g,", s.wall_distance[5]);
  const std::string tail = num + rec.geoms[s.wall_geom[5]];
  EXPECT_EQ(first.substr(first.size() - tail.size()), tail);
  std::filesystem::remove(path);
}

TEST(ScenarioPlotsTest, WallsPlotNamesTheGeomNearestEachWall) {
  const Recording& rec = JointLimitRun().recording;
  const auto panels = WallPanels(rec);
  ASSERT_EQ(panels.size(), 3u);   // nearest, each, the zoomed band
  // per wall: "wall: the geom at its closest approach", the whole-body distance in mm
  const auto& each = panels[1].lines;
  ASSERT_EQ(each.size(), rec.walls.size() + 2);  // + margin and wall lines
  std::string nearest;
  double least = INFINITY;
  for (std::size_t w = 0; w < rec.walls.size(); ++w) {
    double best = INFINITY;
    int geom = -1;
    for (const CycleSample& s : rec.samples)
      if (s.wall_distance[w] < best) best = s.wall_distance[w], geom = s.wall_geom[w];
    const std::string name = rec.walls[w] + ": " + rec.geoms[geom];
    EXPECT_EQ(each[w].name, name);
    EXPECT_DOUBLE_EQ(each[w].y.front(), rec.samples.front().wall_distance[w] * 1e3);
    if (best < least) least = best, nearest = name;
  }
  EXPECT_EQ(panels[0].lines[0].name, "closest: " + nearest);
  EXPECT_EQ(each[rec.walls.size()].name, "margin 50 mm");
  EXPECT_EQ(each[rec.walls.size() + 1].name, "wall");
}

TEST(ScenarioPlotsTest, TimelineHasALaneForEveryCodeRaised) {
  const auto panels = TimelinePanels(JointLimitRun().recording);
  ASSERT_EQ(panels.size(), 1u);
  // one labelled lane per line
  ASSERT_EQ(panels[0].lanes.size(), panels[0].lines.size());
  std::vector<std::string> names;
  for (const auto& l : panels[0].lanes) names.push_back(l.label);
  for (const char* expected : {"engaged", "hands tracked", "mode joint", "halt_joint_limit"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  // a code never raised has no lane
  EXPECT_EQ(std::find(names.begin(), names.end(), "halt_wall"), names.end());
}

}  // namespace
}  // namespace handjog::scenario
