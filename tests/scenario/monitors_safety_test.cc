// The safety ground truth (src/scenario/monitors_safety.h) on the lab cell: which
// geoms it judges and why, exact whole-body distances at poses derived by hand, the
// start-state check's messages, and zone_clearance's allow pairs.

#include "scenario/monitors_safety.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "backend/sim/sim_backend.h"
#include "common/files.h"
#include "core/allocation_counter.h"  // replaces operator new: this binary only
#include "core/errors.h"
#include "safety/safety_config.h"
#include "safety/safety_config_yaml.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

using handjog::testing::kRoot;
constexpr double kDeg = M_PI / 180.0;

std::unique_ptr<backend::SimBackend> Cell(const Vector6d& deg, double gripper = 0.0) {
  auto sim = backend::SimBackend::Load(kRoot + "/models/lab_cell.xml");
  sim->Reset(deg * kDeg, gripper);
  return sim;
}

Vector6d Pose(double a, double b, double c, double d, double e, double f) {
  Vector6d q;
  q << a, b, c, d, e, f;
  return q;
}

std::vector<std::string> Names(const SafetyGroundTruth& t, const std::vector<int>& geoms) {
  std::vector<std::string> n;
  for (int g : geoms) n.push_back(t.GeomName(g));
  return n;
}

// signed distance of one robot geom to one zone, by name
double Distance(const backend::SimBackend& sim, const SafetyGroundTruth& t, const std::string& geom,
                const std::string& zone, bool wall) {
  const int g = mj_name2id(sim.model(), mjOBJ_GEOM, geom.c_str());
  for (const auto& z : t.zones())
    if (z.name == zone && z.wall == wall) {
      GeomShape s = t.ShapeOf(sim.data(), z.geom);
      if (wall) s = z.shape;
      return GeomSeparation(t.ShapeOf(sim.data(), g), s).distance;
    }
  return std::numeric_limits<double>::quiet_NaN();
}

std::string StartError(const backend::SimBackend& sim, const std::string& key = "start_pose_deg") {
  try {
    CheckStartState(sim, "x.yaml", key);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SafetyGroundTruth, JudgesEveryRobotGeomThatCanMoveInTheCell) {
  const auto sim = Cell(Pose(0, 0, 0, 0, 90, 0));
  const SafetyGroundTruth t(*sim);
  // base_link is welded to the world; link_1's column turns about its own axis
  // (joint_1's); link_1_shoulder is off that axis and judged
  EXPECT_EQ(Names(t, t.fixed()), (std::vector<std::string>{"base_link", "link_1"}));
  EXPECT_EQ(Names(t, t.judged()),
            (std::vector<std::string>{"link_1_shoulder", "link_2", "link_3", "link_4", "link_5",
                                      "link_6", "gripper", "finger_left", "pad_left",
                                      "finger_right", "pad_right"}));
  // the six walls, then every collidable cell geom
  std::vector<std::string> zones;
  for (const auto& z : t.zones()) zones.push_back((z.wall ? "wall " : "") + z.name);
  EXPECT_EQ(zones, (std::vector<std::string>{"wall front", "wall back", "wall left", "wall right",
                                             "wall ceiling", "wall table", "floor", "table",
                                             "back_wall", "cabinet", "box"}));
  EXPECT_EQ(t.num_walls(), 6);
}

TEST(SafetyGroundTruth, FixedInCellIsTheModelsVerdictNotANameList) {
  const auto sim = Cell(Pose(37, 0, 0, 0, 90, 0));
  const mjModel* m = sim->model();
  auto fixed = [&](const char* n) {
    return SafetyGroundTruth::FixedInCell(m, sim->data(), mj_name2id(m, mjOBJ_GEOM, n));
  };
  // the same at any joint_1: the column stays where it is
  EXPECT_TRUE(fixed("base_link"));
  EXPECT_TRUE(fixed("link_1"));
  EXPECT_FALSE(fixed("link_1_shoulder"));
  EXPECT_FALSE(fixed("link_2"));   // a box has no axis of symmetry
  EXPECT_FALSE(fixed("link_5"));   // a cylinder, but joint_2.. move it
}

TEST(SafetyGroundTruth, UpperArmBelowTheTableGuardByHand) {
  // joint 2 at 110 deg, forearm straight up, turned to -y (the fixture
  // start_below_table_guard.yaml): link_2's box (half 0.06, 0.05, 0.14, centre 0.18
  // up the arm from the shoulder at z 0.352) reaches z = 0.352 + 0.32 cos q2 -
  // 0.06 sin q2; link_3's capsule 0.06 + 0.055 m below the elbow, z 0.352 + 0.36 cos q2
  const auto sim = Cell(Pose(-90, 110, -200, 0, 0, 0));
  const SafetyGroundTruth t(*sim);
  const double q2 = 110 * kDeg;
  EXPECT_NEAR(Distance(*sim, t, "link_2", "table", true),
              0.352 + 0.32 * std::cos(q2) - 0.06 * std::sin(q2) - 0.22, 1e-9);
  EXPECT_NEAR(Distance(*sim, t, "link_3", "table", true),
              0.352 + 0.36 * std::cos(q2) - 0.06 - 0.055 - 0.22, 1e-9);
  const SafetyGroundTruth::Clearance c = t.Nearest(sim->data(), INFINITY);
  EXPECT_EQ(t.GeomName(c.geom), "link_3");
  EXPECT_EQ(t.zones()[c.zone].name, "table");
  EXPECT_TRUE(t.zones()[c.zone].wall);
  EXPECT_NEAR(c.distance, 0.352 + 0.36 * std::cos(q2) - 0.115 - 0.22, 1e-9);
  // the joint-mode wall series: the same numbers for each wall's nearest geom
  std::vector<double> dist(t.num_walls());
  std::vector<int> geom(t.num_walls());
  t.WallClearances(sim->data(), dist.data(), geom.data());
  EXPECT_EQ(t.GeomName(t.judged()[geom[5]]), "link_3");
  EXPECT_NEAR(dist[5], c.distance, 1e-12);
  EXPECT_EQ(StartError(*sim), "x.yaml: start pose: link_3 is 106.1 mm beyond wall table");
}

TEST(SafetyGroundTruth, WristInTheCabinetByHand) {
  // [0, 15, -15, 0, 90, 0] puts the wrist centre at x 0.07 + 0.36 sin 15 + 0.38, the
  // forearm level; joint 1 at 90 deg turns that to y, into the cabinet (y >= 0.55),
  // link_5's cylinder (r 0.04, its axis along x now) 0.04 beyond the centre
  const auto sim = Cell(Pose(90, 15, -15, 0, 90, 0));
  const SafetyGroundTruth t(*sim);
  const double depth = 0.07 + 0.36 * std::sin(15 * kDeg) + 0.38 + 0.04 - 0.55;
  EXPECT_NEAR(Distance(*sim, t, "link_5", "cabinet", false), -depth, 1e-9);
  EXPECT_EQ(StartError(*sim), "x.yaml: start pose: link_5 touches cabinet (33.2 mm deep)");
}

TEST(SafetyGroundTruth, CullingNeverHidesTheNearestPair) {
  // random poses over the joint ranges: the culled search finds what every pair's
  // exact distance says, and a bound only hides pairs at or beyond it
  auto sim = Cell(Pose(0, 0, 0, 0, 90, 0));
  const SafetyGroundTruth t(*sim);
  const mjModel* m = sim->model();
  std::mt19937_64 rng(14);
  int near = 0, inside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Vector6d q;
    for (int j = 0; j < kNumJoints; ++j) {
      const int id = mj_name2id(m, mjOBJ_JOINT, ("joint_" + std::to_string(j + 1)).c_str());
      q[j] = std::uniform_real_distribution<double>(m->jnt_range[2 * id], m->jnt_range[2 * id + 1])(rng);
    }
    sim->Reset(q);
    double brute = INFINITY;
    for (int g : t.judged())
      for (const auto& z : t.zones()) {
        const GeomShape zone = z.wall ? z.shape : t.ShapeOf(sim->data(), z.geom);
        brute = std::min(brute, GeomSeparation(t.ShapeOf(sim->data(), g), zone).distance);
      }
    const SafetyGroundTruth::Clearance c = t.Nearest(sim->data(), INFINITY);
    ASSERT_GE(c.geom, 0);
    EXPECT_NEAR(c.distance, brute, 1e-9) << "trial " << trial;
    const SafetyGroundTruth::Clearance below = t.Nearest(sim->data(), brute + 1e-6);
    EXPECT_EQ(below.geom, c.geom);
    EXPECT_EQ(t.Nearest(sim->data(), brute - 1e-6).geom, -1);
    near += brute < 0.05;
    inside += brute < 0.0;
  }
  // the poses came near zones and into them
  EXPECT_GT(near, 100);
  EXPECT_GT(inside, 50);
}

TEST(SafetyGroundTruth, JudgingAPhysicsStepAllocatesNothing) {
  // the monitors that run every physics step, on an arm moving down over the cube
  auto sim = Cell(Pose(0, 15, -15, 0, 90, 0));
  const safety::SafetyConfig cell = safety::LoadSafetyConfig(kRoot + "/models/cell_safety.yaml");
  const MonitorContext ctx{*sim, cell, "x.yaml"};
  std::vector<std::unique_ptr<Monitor>> monitors;
  for (const auto& [kind, params] : std::vector<std::pair<std::string, std::string>>{
           {"zone_clearance", "{max_penetration_mm: 1, allow: [[pad_left, box], [pad_right, box]]}"},
           {"tcp_speed_max", "{max_mm_s: 255, sites: [tcp, tool0]}"},
           {"angular_speed_max", "{max_deg_s: 58.44}"},
           {"no_self_contact", "{}"},
           {"joint_speed_max", "{urdf: " + kRoot + "/models/irb140.urdf}"}})
    monitors.push_back(MakeMonitor({kind, 1, YAML::Load(params)}, ctx));
  JointCommand down;
  down.position = Pose(0, 15, -15, 0, 90, 0) * kDeg;
  down.velocity << 0.0, 0.3, 0.2, 0.0, -0.5, 0.0;
  sim->WriteCommand(down);
  const long before = AllocationCount();
  for (int i = 0; i < 400; ++i) {
    sim->Step();
    for (auto& m : monitors) m->OnPhysicsStep(*sim);
  }
  EXPECT_EQ(AllocationCount() - before, 0);
  // and it moved: the verdicts have something to say
  EXPECT_GT(monitors[1]->Finish(*sim).measured, 10.0);
}

TEST(CheckStartState, AcceptsTheScenariosHomePose) {
  EXPECT_EQ(StartError(*Cell(Pose(0, 0, 0, 0, 90, 0))), "(accepted)");
  // at a limit exactly (written in degrees) is inside
  EXPECT_EQ(StartError(*Cell(Pose(0, 0, 0, 0, 115, 0))), "(accepted)");
}

TEST(CheckStartState, JointOutsideItsRangeOrNotFinite) {
  EXPECT_EQ(StartError(*Cell(Pose(0, 0, 0, 0, 116, 0))),
            "x.yaml: start_pose_deg: joint 5 at 116.0 deg is outside its range [-115.0, 115.0] by "
            "1.0 deg");
  EXPECT_EQ(StartError(*Cell(Pose(0, -95, 0, 0, 90, 0)), "--from-deg"),
            "x.yaml: --from-deg: joint 2 at -95.0 deg is outside its range [-90.0, 110.0] by 5.0 deg");
  EXPECT_EQ(StartError(*Cell(Pose(0, 0, NAN, 0, 90, 0))),
            "x.yaml: start_pose_deg: joint 3 is not a finite angle");
}

TEST(CheckStartState, ThroughTheFloorNamesTheDeepestGeom) {
  // [0, 110, 0, 0, 90, 0]: the forearm and the tool point down through the floor
  EXPECT_EQ(StartError(*Cell(Pose(0, 110, 0, 0, 90, 0))),
            "x.yaml: start pose: link_5 touches floor (168.2 mm deep)");
}

// --- zone_clearance ------------------------------------------------------------

const ExpectationResult* Find(const ScenarioResult& r, const std::string& name) {
  for (const auto& e : r.expectations)
    if (e.name == name) return &e;
  return nullptr;
}

ScenarioResult RunQuiet(ScenarioSpec spec) {
  RunOptions o;
  o.render = false;
  o.write = false;
  return RunScenario(spec, o);
}

// the scenario with its zone_clearance expectation replaced
ScenarioSpec WithZoneClearance(const std::string& scenario, const std::string& params) {
  ScenarioSpec spec = LoadScenario(kRoot + "/scenarios/" + scenario);
  for (ExpectationSpec& e : spec.expect)
    if (e.kind == "zone_clearance") e.params = YAML::Load(params);
  return spec;
}

TEST(ZoneClearance, ThePadsOnTheCubeAreAGraspOnlyWhenAllowed) {
  // gripper_pick squeezes the cube between the pads: MuJoCo's soft contacts let them
  // sink in a fraction of a millimetre, which the whole body sees
  const ScenarioResult strict = RunQuiet(WithZoneClearance("gripper_pick.yaml", "{max_penetration_mm: 0}"));
  const ExpectationResult* z = Find(strict, "zone_clearance");
  ASSERT_NE(z, nullptr);
  EXPECT_FALSE(z->passed);
  EXPECT_GT(z->measured, 0.0);
  EXPECT_LT(z->measured, 1.0);
  EXPECT_EQ(z->detail.rfind("pad_", 0), 0u) << z->detail;
  EXPECT_NE(z->detail.find(" mm inside box at t = "), std::string::npos) << z->detail;
  const ScenarioResult grasp = RunQuiet(WithZoneClearance(
      "gripper_pick.yaml", "{max_penetration_mm: 0, allow: [[pad_left, box], [pad_right, box]]}"));
  z = Find(grasp, "zone_clearance");
  ASSERT_NE(z, nullptr);
  EXPECT_TRUE(z->passed) << z->detail;
  EXPECT_EQ(z->measured, 0.0);
  // the least clearance is positive, and named
  ASSERT_FALSE(z->labels.empty());
  EXPECT_EQ(z->labels[0].first, "min_clearance_geom");
  EXPECT_EQ(z->figures[0].first, "min_clearance_mm");
  EXPECT_GT(z->figures[0].second, 0.0);
}

std::string MakeError(const std::string& params) {
  try {
    (void)RunQuiet(WithZoneClearance("safety_wall_table.yaml", params));
  } catch (const InputError& e) {
    const std::string w = e.what();
    return w.substr(w.find(": ") + 2);
  }
  return "(no error)";
}

TEST(ZoneClearance, AllowPairsNameGeomsTheCellHas) {
  EXPECT_EQ(MakeError("{allow: [[pad_left, crate]]}"), "the cell has no geom 'crate'");
  EXPECT_EQ(MakeError("{allow: [[table, box]]}"), "zone_clearance allow: 'table' is not a robot geom");
  EXPECT_EQ(MakeError("{allow: [[pad_left, link_3]]}"),
            "zone_clearance allow: 'link_3' is not a zone (a wall or an obstacle of the cell)");
}

}  // namespace
}  // namespace handjog::scenario
