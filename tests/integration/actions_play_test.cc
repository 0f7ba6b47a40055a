// `handjog actions play NAME` plays an action on the twin through the cell's
// SafetyFilter and judges the twin's ground truth: an action written to dive through
// the table guard is held at the wall (exit 0, the arm stays inside, cycles held
// back), and with a safety config that lacks that wall the same action breaches it
// and play says so (exit 1), so the check can fail.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/files.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "safety/safety_config.h"
#include "safety/safety_config_yaml.h"
#include "teach/action_library.h"
#include "teach/trajectory.h"

namespace handjog {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using testing::ChildProcess;

using ::handjog::testing::kRoot;
const std::string kBinary = HANDJOG_BINARY;

Vector6d Deg(double a, double b, double c, double d, double e, double f) {
  Vector6d q;
  q << a, b, c, d, e, f;
  return q * (std::numbers::pi / 180.0);
}

// A joint blend from `from` to `to` as an action of the lab cell, stamped for `robot`.
teach::Action BlendAction(const kinematics::RobotModel& robot, const safety::SafetyConfig& cell,
                          const std::string& name, const std::string& source, const Vector6d& from,
                          const Vector6d& to) {
  teach::Action a;
  a.name = name;
  a.created = "2026-12-13T08:00:00";
  a.source = source;
  a.robot_hash = robot.hash();
  a.cell = "lab_cell";
  a.period_s = 0.004;
  a.samples = teach::JointBlend(robot, from, to, 0.0, teach::PlanningLimits(robot, cell), 0.004);
  return a;
}

struct Played {
  int exit_code = -1;
  std::string output;
  nlohmann::json report;
};

Played Play(const fs::path& lib, const std::string& name, const fs::path& out,
            const std::string& safety) {
  std::vector<std::string> args{"actions", "--library", lib.string()};
  if (!safety.empty()) args.insert(args.end(), {"--safety", safety});
  args.insert(args.end(), {"play", name, "--out", out.string()});
  ChildProcess p(kBinary, args);
  p.Wait(Clock::now() + std::chrono::seconds(120));
  Played r;
  r.exit_code = p.exit_code();
  r.output = p.output();
  std::ifstream in(out / "play.json");
  if (in) r.report = nlohmann::json::parse(in);
  return r;
}

TEST(ActionsPlay, AnActionThroughTheTableGuardIsHeldAtTheWall) {
  const fs::path d = ::handjog::testing::TempDir("");
  const auto robot = kinematics::RobotModel::FromUrdfFile(kRoot + "/models/irb140.urdf");
  const auto cell = safety::LoadSafetyConfig(kRoot + "/models/cell_safety.yaml");
  // a hand-edited action: from home down through the table guard (z = 0.22 m)
  const teach::Action dive = BlendAction(robot, cell, "dive", "test: through the table guard",
                                         Deg(0, 0, 0, 0, 90, 0), Deg(0, 70, 30, 0, 60, 0));
  ASSERT_LT(kinematics::TcpPose(robot, dive.samples.back().q).translation().z(), 0.20);
  teach::ActionLibrary(d.string()).Save(dive);

  // the cell's own safety config: held at the wall, the twin stays inside
  const Played held = Play(d, "dive", d / "held", "");
  ASSERT_EQ(held.exit_code, 0) << held.output;
  EXPECT_NE(held.output.find("inside the cell's limits"), std::string::npos) << held.output;
  ASSERT_TRUE(held.report.is_object()) << held.output;
  EXPECT_TRUE(held.report["inside_limits"].get<bool>());
  EXPECT_EQ(held.report["nearest_wall"], "table");
  const double gap_mm = held.report["min_wall_distance_mm"].get<double>();
  EXPECT_GE(gap_mm, 0.0);
  // it did go down to the wall, most of the way from where it started (the gripper's
  // zone spheres meet the wall a few centimetres before the TCP would)
  double start_gap_mm = 0.0;
  for (const safety::Wall& w : cell.walls)
    if (w.name == "table")
      start_gap_mm =
          w.normal.dot(kinematics::TcpPose(robot, dive.samples.front().q).translation() - w.point) * 1e3;
  ASSERT_GT(start_gap_mm, 100.0);
  EXPECT_LT(gap_mm, 0.15 * start_gap_mm);
  EXPECT_GT(held.report["limited_cycles"].get<long>(), 0);
  EXPECT_GT(held.report["tcp_max_mm"].get<double>(), 20.0);   // it could not follow the file
  EXPECT_LE(held.report["peak_tcp_speed_mm_s"].get<double>(), 255.0);

  // without the table wall in the safety config the same file goes through it, and
  // play's ground-truth judgement says so
  const Played breached =
      Play(d, "dive", d / "breached", kRoot + "/tests/fixtures/cell_safety_no_table_wall.yaml");
  EXPECT_EQ(breached.exit_code, 1) << breached.output;
  EXPECT_NE(breached.output.find("LIMITS BREACHED"), std::string::npos) << breached.output;
  ASSERT_TRUE(breached.report.is_object()) << breached.output;
  EXPECT_FALSE(breached.report["inside_limits"].get<bool>());
  EXPECT_LT(breached.report["min_wall_distance_mm"].get<double>(), 0.0);

  std::printf("[ figures ] dive held: exit %d, %.3f mm from the table wall (started %.1f mm above "
              "it), %ld of %ld cycles held back, tcp max error %.1f mm; unguarded: exit %d, %.1f mm "
              "through the wall\n",
              held.exit_code, gap_mm, start_gap_mm, held.report["limited_cycles"].get<long>(),
              held.report["cycles"].get<long>(), held.report["tcp_max_mm"].get<double>(),
              breached.exit_code, -breached.report["min_wall_distance_mm"].get<double>());
  fs::remove_all(d);
}

TEST(ActionsPlay, AStartPoseOutsideTheCellIsRefused) {
  const fs::path d = ::handjog::testing::TempDir("");
  const auto robot = kinematics::RobotModel::FromUrdfFile(kRoot + "/models/irb140.urdf");
  const auto cell = safety::LoadSafetyConfig(kRoot + "/models/cell_safety.yaml");
  const teach::Action nod = BlendAction(robot, cell, "nod", "test: a small wrist nod",
                                        Deg(0, 0, 0, 0, 90, 0), Deg(0, 0, 0, 0, 80, 0));
  teach::ActionLibrary(d.string()).Save(nod);
  // bad input: exit 2 and one line, before the twin moves
  auto play_from = [&](std::vector<std::string> from) {
    std::vector<std::string> args{"actions", "--library", d.string(), "play", "nod", "--from-deg"};
    args.insert(args.end(), from.begin(), from.end());
    ChildProcess p(kBinary, args);
    p.Wait(Clock::now() + std::chrono::seconds(60));
    return std::make_pair(p.exit_code(), p.output());
  };
  auto [code, out] = play_from({"0", "0", "0", "0", "116", "0"});
  EXPECT_EQ(code, 2) << out;
  EXPECT_EQ(out, "handjog: --from-deg: joint 5 at 116.0 deg is outside its range [-115.0, 115.0] "
                 "by 1.0 deg\n");
  std::tie(code, out) = play_from({"0", "0", "0", "0", "nan", "0"});
  EXPECT_EQ(code, 2) << out;
  // refused at parse now (app/flags.h), before the twin exists
  EXPECT_EQ(out, "handjog: --from-deg: 'nan' is not a finite number (see handjog --help)\n");
  // the wrist in the cabinet (tests/fixtures/start_in_cabinet.yaml derives the depth)
  std::tie(code, out) = play_from({"90", "15", "-15", "0", "90", "0"});
  EXPECT_EQ(code, 2) << out;
  EXPECT_EQ(out, "handjog: start pose: link_5 touches cabinet (33.2 mm deep)\n");
  fs::remove_all(d);
}

// Issue 16, item 1: an action whose samples no robot can follow (joint 2 at 5 rad in
// one sample, 1250 rad/s, 1e308) is refused before the twin runs: exit 2, one line
// naming the file, the sample and what is wrong, no report written; `build`
// refuses the same content.
TEST(ActionsPlay, AnActionNoRobotCanFollowIsRefusedBeforeItPlays) {
  const fs::path d = ::handjog::testing::TempDir("");
  const auto robot = kinematics::RobotModel::FromUrdfFile(kRoot + "/models/irb140.urdf");
  const auto cell = safety::LoadSafetyConfig(kRoot + "/models/cell_safety.yaml");
  const teach::Action base = BlendAction(robot, cell, "", "test: hand-edited",
                                         Deg(0, 0, 0, 0, 90, 0), Deg(0, 0, 0, 0, 80, 0));
  ASSERT_GT(base.samples.size(), 20u);
  const teach::ActionLibrary lib(d.string());
  struct Bad {
    const char* name;
    int field;      // 0: q, 1: qd
    double value;
    const char* says;
  };
  for (const Bad& b : {Bad{"far", 0, 5.0, "joint 2 at 5 rad is outside its limits"},
                       Bad{"fast", 1, 1250.0, "joint 2 speed 1250 rad/s is over its limit"},
                       Bad{"huge", 0, 1e308, "joint 2 at 1e+308 rad is outside its limits"}}) {
    teach::Action a = base;
    a.name = b.name;
    (b.field == 0 ? a.samples[10].q : a.samples[10].qd)[1] = b.value;
    lib.Save(a);
    const Played r = Play(d, b.name, d / (std::string(b.name) + "_out"), "");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_EQ(r.output.rfind("handjog: " + lib.PathOf(b.name) + ": not played: sample ", 0), 0u)
        << r.output;
    EXPECT_NE(r.output.find(std::string("sample 11 (t=0.04000 s): ") + b.says), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(d / (std::string(b.name) + "_out"))) << "a report was written";
    // the same file in a build: refused as well, nothing saved
    ChildProcess build(kBinary, {"actions", "--library", d.string(), "build", "built", b.name});
    build.Wait(Clock::now() + std::chrono::seconds(60));
    EXPECT_EQ(build.exit_code(), 2) << build.output();
    EXPECT_FALSE(lib.Exists("built"));
  }
  fs::remove_all(d);
}

// Issue 16, item 2: the start pose is checked against the robot model's joint ranges
// before the twin is loaded: a model whose wrist (joint 5) turns only +-100 deg
// refuses --from-deg with joint 5 at 105 deg, inside the twin's +-115.
TEST(ActionsPlay, AStartPoseOutsideTheRobotModelsRangesIsRefused) {
  const fs::path d = ::handjog::testing::TempDir("");
  std::string urdf = ::handjog::testing::ReadText(kRoot + "/models/irb140.urdf");
  const std::string wrist = "lower=\"-2.007128639793479\" upper=\"2.007128639793479\"";
  ASSERT_NE(urdf.find(wrist), std::string::npos);
  urdf.replace(urdf.find(wrist), wrist.size(),
               "lower=\"-1.7453292519943295\" upper=\"1.7453292519943295\"");
  ::handjog::testing::WriteText(d / "narrow.urdf", urdf);
  const auto robot = kinematics::RobotModel::FromUrdfFile((d / "narrow.urdf").string());
  const auto cell = safety::LoadSafetyConfig(kRoot + "/models/cell_safety.yaml");
  const teach::Action nod = BlendAction(robot, cell, "nod", "test: a small wrist nod",
                                        Deg(0, 0, 0, 0, 90, 0), Deg(0, 0, 0, 0, 80, 0));
  teach::ActionLibrary(d.string()).Save(nod);
  ChildProcess p(kBinary, {"actions", "--library", d.string(), "--robot", (d / "narrow.urdf").string(),
                           "play", "nod", "--from-deg", "0", "0", "0", "0", "105", "0"});
  p.Wait(Clock::now() + std::chrono::seconds(60));
  EXPECT_EQ(p.exit_code(), 2) << p.output();
  EXPECT_EQ(p.output(), "handjog: --from-deg: joint 5 at 105.0 deg is outside its range [-100.0, "
                        "100.0] by 5.0 deg\n");
  fs::remove_all(d);
}

}  // namespace
}  // namespace handjog
