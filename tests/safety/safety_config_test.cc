// The cell's safety config: parsing, errors with file:line, and agreement with the
// MJCF cell (walls, keep-out boxes). That the shapes cover the robot's geoms is
// geometry_coverage_test.cc's proof.

#include "safety/safety_config.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "common/mujoco_model.h"
#include "core/errors.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "safety/limits.h"
#include "safety/safety_config_yaml.h"

namespace handjog::safety {
namespace {

using handjog::testing::kRoot;

SafetyConfig Cell() { return LoadSafetyConfig(kRoot + "/models/cell_safety.yaml"); }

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
  // base 4 + link_1 4 + shoulder 3 + link_2 + link_3 + link_4 + link_5 2 + link_6 2 +
  // gripper + 4 finger boxes: the cylinders are written as boxes
  ASSERT_EQ(c.shapes.size(), 23u);
  EXPECT_EQ(c.shapes[0].name, "base#1");
  EXPECT_EQ(c.shapes[0].link, -1);
  EXPECT_FALSE(c.shapes[0].zones);
  EXPECT_EQ(c.shapes[12].name, "link_3");
  EXPECT_EQ(c.shapes[12].kind, ShapeKind::kCapsule);
  EXPECT_DOUBLE_EQ(c.shapes[12].radius, 0.055);
  EXPECT_EQ(c.shapes[11].name, "link_2");
  EXPECT_EQ(c.shapes[11].kind, ShapeKind::kBox);
  EXPECT_EQ(c.shapes[11].half, Vector3d(0.06, 0.05, 0.14));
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
  EXPECT_EQ(ErrorOf("version: 1\ngeometry:\n  shapes:\n    - {name: s, link: 7, sphere: {center: [0, 0, 0], radius_m: 0.1}}\n"),
            "x.yaml:4: link 7.0 is outside [0, 6]");
  EXPECT_NE(ErrorOf("version: 1\ngeometry:\n  shapes:\n"
                    "    - {name: c, link: 1, capsule: {a: [0, 0, 0], b: [0, 0, 1], radius_m: 0.1}}\n"
                    "    - {name: c, link: 2, capsule: {a: [0, 0, 0], b: [0, 0, 1], radius_m: 0.1}}\n")
                .find("x.yaml:5: duplicate name 'c'"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("version: 1\ngeometry:\n  shapes:\n    - {name: s, link: 2}\n"),
            "x.yaml:4: shape 's' needs one of capsule, sphere, box, cylinder");
  EXPECT_EQ(ErrorOf("version: 1\ngeometry:\n  shapes:\n"
                    "    - {name: s, link: 2, sphere: {center: [0, 0, 0], radius_m: 0.1}, "
                    "box: {center: [0, 0, 0], half_m: [1, 1, 1]}}\n"),
            "x.yaml:4: shape 's' is both a sphere and a box");
  EXPECT_EQ(ErrorOf("version: 1\ngeometry:\n  shapes:\n"
                    "    - {name: s, link: 2, box: {center: [0, 0, 0], half_m: [0.1, 0, 0.1]}}\n"),
            "x.yaml:4: box 's': every half extent must be in (0, 1] m");
  EXPECT_EQ(ErrorOf("version: 1\ngeometry:\n  shapes:\n"
                    "    - {name: s, link: 2, sphere: {center: [0, 0, 0], radius_m: 0.1}, boxes: 2}\n"),
            "x.yaml:4: boxes: only a cylinder is written as boxes");
  EXPECT_EQ(ErrorOf("version: 1\ngeometry:\n  shapes:\n"
                    "    - {name: s, link: 2, cylinder: {a: [0, 0, 0], b: [0, 0, 0], radius_m: 0.1}}\n"),
            "x.yaml:4: cylinder 's': a and b coincide");
  EXPECT_NE(ErrorOf("version: 1\nsingularity:\n  crossing: {joints: [{joint: 5, angle_deg: 0}]}\n")
                .find("x.yaml:3"),
            std::string::npos);
  EXPECT_NE(ErrorOf("version: 1\nzones: {enabled: maybe}\n").find("x.yaml:2"), std::string::npos);
}

TEST(SafetyConfig, TheCubeIsGraspableAndTheFingerShapesCarryGripRoles) {
  const SafetyConfig c = Cell();
  for (const KeepOutBox& b : c.boxes) EXPECT_EQ(b.graspable, b.name == "box") << b.name;
  for (const Shape& s : c.shapes) {
    const bool inner = s.name.find("_inner") != std::string::npos;
    const bool outer = s.name.find("_outer") != std::string::npos;
    EXPECT_EQ(s.grip, inner ? GripRole::kBetween : outer ? GripRole::kFinger : GripRole::kNone)
        << s.name;
  }
  EXPECT_EQ(ErrorOf("version: 1\ngeometry:\n  shapes:\n"
                    "    - {name: s, link: 6, sphere: {center: [0, 0, 0], radius_m: 0.1}, grip: palm}\n"),
            "x.yaml:4: unknown grip 'palm' (expected one of: between, finger)");
  EXPECT_NE(ErrorOf("version: 1\nzones:\n  boxes:\n"
                    "    - {name: a, min: [0, 0, 0], max: [1, 1, 1], graspable: often}\n")
                .find("x.yaml:4"),
            std::string::npos);
}

TEST(SafetyConfig, CylindersAreWrittenAsTheirBoxes) {
  const SafetyConfig c = ParseSafetyConfig(
      "version: 1\ngeometry:\n  shapes:\n"
      "    - {name: c, link: 1, cylinder: {a: [0, 0, 0.2], b: [0, 0, 0.3], radius_m: 0.12}, "
      "boxes: 3, zones: false, grip: finger}\n",
      "x.yaml");
  ASSERT_EQ(c.shapes.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const Shape& s = c.shapes[static_cast<std::size_t>(i)];
    EXPECT_EQ(s.name, "c#" + std::to_string(i + 1));
    EXPECT_EQ(s.link, 0);
    EXPECT_EQ(s.kind, ShapeKind::kBox);
    EXPECT_FALSE(s.zones);
    EXPECT_EQ(s.grip, GripRole::kFinger);
    EXPECT_NEAR((s.center - Vector3d(0, 0, 0.25)).norm(), 0.0, 1e-15);
    // full length and diameter, 2 r sin(30 deg) wide
    EXPECT_NEAR(s.half[0], 0.05, 1e-15);
    EXPECT_NEAR(s.half[1], 0.12, 1e-15);
    EXPECT_NEAR(s.half[2], 0.06, 1e-15);
  }
}

TEST(SafetyConfig, GripRulesExemptOnlyTheSpaceBetweenTheFingers) {
  KeepOutBox cube{"cube", Vector3d(0, 0, 0), Vector3d(0.05, 0.05, 0.05), true};
  KeepOutBox table{"table", Vector3d(0, 0, -1), Vector3d(1, 1, 0), false};
  Shape between, finger, housing;
  between.grip = GripRole::kBetween;
  finger.grip = GripRole::kFinger;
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
}

TEST(SafetyConfig, TheGripperTakesHoldWhenTheInnerFingerTravelOverlapsTheObject) {
  // one between-the-fingers box on the base (link -1): 10 mm cube at the origin
  SafetyConfig c;
  Shape inner;
  inner.name = "inner";
  inner.link = -1;
  inner.kind = ShapeKind::kBox;
  inner.half = Vector3d(0.005, 0.005, 0.005);
  inner.grip = GripRole::kBetween;
  c.shapes.push_back(inner);
  kinematics::ChainFrames frames;
  KeepOutBox cube{"cube", Vector3d(0.004, -1, -1), Vector3d(1, 1, 1), true};
  EXPECT_TRUE(ClosesOn(c, cube, frames));    // 1 mm of overlap
  cube.min.x() = 0.006;
  EXPECT_FALSE(ClosesOn(c, cube, frames));   // 1 mm apart
  cube.min.x() = 0.004;
  cube.graspable = false;
  EXPECT_FALSE(ClosesOn(c, cube, frames));   // furniture is never held
  c.shapes[0].grip = GripRole::kFinger;
  cube.graspable = true;
  EXPECT_FALSE(ClosesOn(c, cube, frames));   // the outer finger travel does not grip
}

using CellModel = handjog::testing::LabCellTest;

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

}  // namespace
}  // namespace handjog::safety
