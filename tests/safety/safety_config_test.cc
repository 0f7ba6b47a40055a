// The cell's safety config: parsing, errors with file:line, and agreement with the
// MJCF cell (walls, keep-out boxes) and the robot's geoms (the capsule model covers
// every robot geom at any pose).

#include "safety/safety_config.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "safety/limits.h"

namespace handjog::safety {
namespace {

const std::string kSrc = HANDJOG_SOURCE_DIR;

SafetyConfig Cell() { return LoadSafetyConfig(kSrc + "/models/cell_safety.yaml"); }

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseSafetyConfig(yaml, "x.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SafetyConfig, LoadsTheCell) {
  const SafetyConfig c = Cell();
  EXPECT_EQ(c.walls.size(), 6u);
  EXPECT_EQ(c.boxes.size(), 4u);
  EXPECT_GE(c.spheres.size(), 8u);
  EXPECT_GE(c.capsules.size(), 10u);
  ASSERT_EQ(c.crossings.size(), 2u);
  EXPECT_EQ(c.crossings[0].joint, 2);
  EXPECT_DOUBLE_EQ(c.crossings[0].angle, -M_PI / 2);
  EXPECT_EQ(c.crossings[1].joint, 4);
  EXPECT_TRUE(c.zones_enabled && c.self_collision_enabled && c.crossing_enabled);
  EXPECT_DOUBLE_EQ(c.cartesian_speed, 0.250);
  EXPECT_DOUBLE_EQ(c.self_stop, 0.005);
}

TEST(SafetyConfig, ErrorsNameTheLine) {
  EXPECT_EQ(ErrorOf("version: 1\nzones:\n  boxes:\n    - {name: a, min: [0, 0, 0], max: [1, 0, 1]}\n"),
            "x.yaml:4: keep-out box 'a': max must exceed min on every axis");
  EXPECT_EQ(ErrorOf("version: 1\nzones:\n  spheres:\n    - {name: s, link: 7, center: [0, 0, 0], radius_m: 0.1}\n"),
            "x.yaml:4: link 7.0 is outside [0, 6]");
  EXPECT_NE(ErrorOf("version: 1\nself_collision:\n  capsules:\n    - {name: c, link: 1, a: [0, 0, 0], b: [0, 0, 1], radius_m: 0.1}\n"
                    "    - {name: c, link: 2, a: [0, 0, 0], b: [0, 0, 1], radius_m: 0.1}\n")
                .find("x.yaml:5: duplicate name 'c'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("version: 1\nsingularity:\n  crossing: {joints: [{joint: 5, angle_deg: 0}]}\n")
                .find("x.yaml:3"),
            std::string::npos);
  EXPECT_NE(ErrorOf("version: 1\nzones: {enabled: maybe}\n").find("x.yaml:2"), std::string::npos);
}

TEST(SafetyConfig, TheCubeIsGraspableAndTheSpheresCarryGripRoles) {
  const SafetyConfig c = Cell();
  for (const KeepOutBox& b : c.boxes) EXPECT_EQ(b.graspable, b.name == "box") << b.name;
  for (const ZoneSphere& s : c.spheres) {
    const GripRole want = s.name == "tcp" || s.name == "fingertips_closed" ? GripRole::kBetween
                          : s.name == "fingertip_left" || s.name == "fingertip_right"
                              ? GripRole::kFinger
                              : GripRole::kNone;
    EXPECT_EQ(s.grip, want) << s.name;
  }
  EXPECT_EQ(ErrorOf("version: 1\nzones:\n  spheres:\n"
                    "    - {name: s, link: 6, center: [0, 0, 0], radius_m: 0.1, grip: palm}\n"),
            "x.yaml:4: unknown grip 'palm' (expected one of: between, finger)");
  EXPECT_NE(ErrorOf("version: 1\nzones:\n  boxes:\n"
                    "    - {name: a, min: [0, 0, 0], max: [1, 1, 1], graspable: often}\n")
                .find("x.yaml:4"),
            std::string::npos);
}

TEST(SafetyConfig, GripRulesExemptOnlyTheSpaceBetweenTheFingers) {
  KeepOutBox cube{"cube", Vector3d(0, 0, 0), Vector3d(0.05, 0.05, 0.05), true};
  KeepOutBox table{"table", Vector3d(0, 0, -1), Vector3d(1, 1, 0), false};
  ZoneSphere between{"b", 5, Vector3d::Zero(), 0.0, GripRole::kBetween};
  ZoneSphere finger{"f", 5, Vector3d::Zero(), 0.013, GripRole::kFinger};
  ZoneSphere housing{"h", 5, Vector3d::Zero(), 0.08, GripRole::kNone};
  // open: the space between the fingers may enter the cube, nothing else
  EXPECT_TRUE(ExemptFromBox(between, cube, /*gripper_open=*/true, /*holding=*/false));
  EXPECT_FALSE(ExemptFromBox(finger, cube, true, false));
  EXPECT_FALSE(ExemptFromBox(housing, cube, true, false));
  EXPECT_FALSE(ExemptFromBox(between, table, true, false));
  // closed: only while holding it
  EXPECT_FALSE(ExemptFromBox(between, cube, false, false));
  EXPECT_TRUE(ExemptFromBox(between, cube, false, true));
  EXPECT_FALSE(ExemptFromBox(between, table, false, true));
  // fingers keep the stop alone from the cube, box_clearance from furniture
  EXPECT_EQ(BoxClearanceOf(finger, cube, 0.010), 0.0);
  EXPECT_EQ(BoxClearanceOf(finger, table, 0.010), 0.010);
  EXPECT_EQ(BoxClearanceOf(housing, cube, 0.010), 0.010);
  EXPECT_EQ(BoxClearanceOf(between, cube, 0.010), 0.010);
  // taking hold: the centre strictly inside the cube
  EXPECT_TRUE(TakesHold(between, cube, Vector3d(0.025, 0.025, 0.049)));
  EXPECT_FALSE(TakesHold(between, cube, Vector3d(0.025, 0.025, 0.051)));
  EXPECT_FALSE(TakesHold(finger, cube, Vector3d(0.025, 0.025, 0.025)));
  EXPECT_FALSE(TakesHold(between, table, Vector3d(0.5, 0.5, -0.5)));
}

class CellModel : public ::testing::Test {
 protected:
  void SetUp() override {
    char err[512] = "";
    m_ = mj_loadXML((kSrc + "/models/lab_cell.xml").c_str(), nullptr, err, sizeof err);
    ASSERT_NE(m_, nullptr) << err;
    d_ = mj_makeData(m_);
    mj_forward(m_, d_);
  }
  void TearDown() override {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
  }
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

TEST_F(CellModel, WallsMatchTheVirtualWallGeoms) {
  for (const Wall& w : Cell().walls) {
    const int g = mj_name2id(m_, mjOBJ_GEOM, ("vwall_" + w.name).c_str());
    ASSERT_GE(g, 0) << w.name;
    const Vector3d p(d_->geom_xpos[3 * g], d_->geom_xpos[3 * g + 1], d_->geom_xpos[3 * g + 2]);
    const Vector3d n(d_->geom_xmat[9 * g + 2], d_->geom_xmat[9 * g + 5], d_->geom_xmat[9 * g + 8]);
    EXPECT_NEAR((n - w.normal).norm(), 0.0, 1e-9) << w.name;
    EXPECT_NEAR(w.normal.dot(p - w.point), 0.0, 1e-9) << w.name;
  }
}

TEST_F(CellModel, KeepOutBoxesAreTheObstacleGeomsExactly) {
  for (const KeepOutBox& b : Cell().boxes) {
    const int g = mj_name2id(m_, mjOBJ_GEOM, b.name.c_str());
    ASSERT_GE(g, 0) << b.name;
    if (m_->geom_type[g] == mjGEOM_PLANE) {
      // a solid wall drawn as a plane (the back wall): the box's face on the free
      // side lies on the plane, and the box spans the plane's drawn extent
      const Vector3d c(d_->geom_xpos[3 * g], d_->geom_xpos[3 * g + 1], d_->geom_xpos[3 * g + 2]);
      const Vector3d n(d_->geom_xmat[9 * g + 2], d_->geom_xmat[9 * g + 5], d_->geom_xmat[9 * g + 8]);
      int axis = 0;
      n.cwiseAbs().maxCoeff(&axis);
      ASSERT_NEAR(std::abs(n[axis]), 1.0, 1e-9) << b.name << ": plane not axis-aligned";
      EXPECT_NEAR(n[axis] > 0 ? b.max[axis] : b.min[axis], c[axis], 1e-9) << b.name;
      for (int k = 0; k < 2; ++k) {
        const Vector3d t(d_->geom_xmat[9 * g + k], d_->geom_xmat[9 * g + 3 + k],
                         d_->geom_xmat[9 * g + 6 + k]);
        int along = 0;
        t.cwiseAbs().maxCoeff(&along);
        const double h = m_->geom_size[3 * g + k];
        EXPECT_NEAR(b.min[along], c[along] - h, 1e-9) << b.name << " axis " << along;
        EXPECT_NEAR(b.max[along], c[along] + h, 1e-9) << b.name << " axis " << along;
      }
      continue;
    }
    ASSERT_EQ(m_->geom_type[g], mjGEOM_BOX);
    for (int a = 0; a < 3; ++a) {
      const double c = d_->geom_xpos[3 * g + a], h = m_->geom_size[3 * g + a];
      EXPECT_NEAR(b.min[a], c - h, 1e-9) << b.name << " axis " << a;
      EXPECT_NEAR(b.max[a], c + h, 1e-9) << b.name << " axis " << a;
    }
  }
}

// Points on the surface of a geom, world frame: box corners and edge midpoints,
// capsule / cylinder rims.
std::vector<Vector3d> GeomPoints(const mjModel* m, const mjData* d, int g) {
  std::vector<Vector3d> local;
  const double* s = m->geom_size + 3 * g;
  if (m->geom_type[g] == mjGEOM_BOX) {
    for (double x : {-1.0, 0.0, 1.0})
      for (double y : {-1.0, 0.0, 1.0})
        for (double z : {-1.0, 0.0, 1.0}) local.emplace_back(x * s[0], y * s[1], z * s[2]);
  } else {
    const bool cap = m->geom_type[g] == mjGEOM_CAPSULE;
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * M_PI * k / 16;
      for (double z : {-1.0, 0.0, 1.0}) {
        local.emplace_back(s[0] * std::cos(a), s[0] * std::sin(a), z * s[1]);
        if (cap && z != 0.0) local.emplace_back(0, 0, z * (s[1] + s[0]));
      }
    }
  }
  std::vector<Vector3d> out;
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->geom_xmat + 9 * g);
  const Vector3d c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
  for (const Vector3d& p : local) out.push_back(c + r * p);
  return out;
}

// link index (-1 base .. 5) of the body a geom belongs to, as the config counts it
int LinkOf(const mjModel* m, int g) {
  const std::string body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
  if (body == "base_link") return -1;
  if (body.rfind("link_", 0) == 0) return std::stoi(body.substr(5)) - 1;
  return 5;  // gripper and fingers ride on link_6
}

TEST_F(CellModel, CapsulesCoverEveryMovingRobotGeomAtRandomPoses) {
  const SafetyConfig c = Cell();
  const kinematics::RobotModel robot =
      kinematics::RobotModel::FromUrdfFile(kSrc + "/models/irb140.urdf");
  std::mt19937_64 rng(5);
  int checked = 0;
  for (int pose = 0; pose < 20; ++pose) {
    Vector6d q;
    for (int i = 0; i < kNumJoints; ++i)
      q[i] = std::uniform_real_distribution<double>(robot.lower()[i], robot.upper()[i])(rng);
    const double opening = pose % 2 ? 0.04 : 0.0;
    for (int i = 0; i < kNumJoints; ++i)
      d_->qpos[m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, ("joint_" + std::to_string(i + 1)).c_str())]] = q[i];
    d_->qpos[m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, "finger_left")]] = opening;
    d_->qpos[m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, "finger_right")]] = opening;
    mj_forward(m_, d_);
    kinematics::ChainFrames f;
    kinematics::ComputeFrames(robot, q, &f);
    for (int g = 0; g < m_->ngeom; ++g) {
      const int body = m_->geom_bodyid[g];
      const std::string bn = mj_id2name(m_, mjOBJ_BODY, body);
      const bool robot_geom = bn.rfind("link_", 0) == 0 || bn == "gripper" || bn.rfind("finger", 0) == 0;
      if (!robot_geom || m_->geom_contype[g] == 0) continue;
      const int link = LinkOf(m_, g);
      for (const Vector3d& p : GeomPoints(m_, d_, g)) {
        double best = 1e9;
        for (const Capsule& cap : c.capsules) {
          if (cap.link != link) continue;
          const Isometry3d t = cap.link < 0 ? Isometry3d::Identity() : f.joint[cap.link];
          Vector3d a, b;
          best = std::min(best, SegmentDistance(t * cap.a, t * cap.b, p, p, &a, &b) - cap.radius);
        }
        EXPECT_LE(best, 1e-6) << mj_id2name(m_, mjOBJ_GEOM, g) << " pose " << pose;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace handjog::safety
