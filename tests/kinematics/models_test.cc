// The MJCF files under models/: they load cleanly, simulate stably, hold the robot
// exactly as the URDF states it, and name the cell objects other modules rely on.

#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "common/mujoco_model.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"

namespace handjog::kinematics {
namespace {

using handjog::testing::FailOnMujocoWarning;
using handjog::testing::IdOf;
using handjog::testing::LoadMjcf;

RobotModel Irb140() {
  return RobotModel::FromUrdfFile(handjog::testing::kRoot + "/models/irb140.urdf");
}

class ModelFileTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ModelFileTest, LoadsAndStepsStablyWithZeroControl) {
  FailOnMujocoWarning no_warnings;
  auto mj = LoadMjcf(GetParam());
  ASSERT_TRUE(mj.model) << mj.load_error;
  EXPECT_EQ(mj.load_error, "");
  const mjModel* m = mj.model.get();
  mjData* d = mj.data.get();
  EXPECT_EQ(m->opt.timestep, 0.001);
  for (int step = 0; step < 2000; ++step) mj_step(m, d);
  for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(d->warning[i].number, 0) << "warning " << i;
  for (int i = 0; i < m->nq; ++i) EXPECT_TRUE(std::isfinite(d->qpos[i])) << i;
  for (int i = 0; i < m->nv; ++i) EXPECT_LT(std::abs(d->qvel[i]), 50.0) << "dof " << i;
}

TEST_P(ModelFileTest, RobotIsTheUrdfRobot) {
  const RobotModel urdf = Irb140();
  auto mj = LoadMjcf(GetParam());
  ASSERT_TRUE(mj.model) << mj.load_error;
  const mjModel* m = mj.model.get();
  const char* bodies[] = {"link_1", "link_2", "link_3", "link_4", "link_5", "link_6"};
  EXPECT_GE(IdOf(m, mjOBJ_BODY, "base_link"), 0);
  EXPECT_GE(IdOf(m, mjOBJ_BODY, "gripper"), 0);
  for (int i = 0; i < kNumJoints; ++i) {
    const JointInfo& info = urdf.joints()[i];
    const int j = IdOf(m, mjOBJ_JOINT, info.name.c_str());
    const int b = IdOf(m, mjOBJ_BODY, bodies[i]);
    ASSERT_GE(j, 0);
    ASSERT_GE(b, 0);
    EXPECT_EQ(m->jnt_bodyid[j], b);
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_EQ(m->jnt_limited[j], 1);
    // same numbers as the URDF, not merely close ones
    EXPECT_EQ(m->jnt_range[2 * j], info.lower) << info.name;
    EXPECT_EQ(m->jnt_range[2 * j + 1], info.upper) << info.name;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(m->jnt_axis[3 * j + k], info.axis[k]) << info.name;
      EXPECT_EQ(m->body_pos[3 * b + k], info.origin.translation()[k]) << bodies[i];
      EXPECT_EQ(m->jnt_pos[3 * j + k], 0.0);
    }
    EXPECT_EQ(m->body_quat[4 * b], 1.0) << bodies[i];

    // torque motors clamped to the URDF efforts
    const std::string motor = "motor_" + std::to_string(i + 1);
    const int a = IdOf(m, mjOBJ_ACTUATOR, motor.c_str());
    ASSERT_GE(a, 0);
    EXPECT_EQ(m->actuator_trnid[2 * a], j);
    EXPECT_EQ(m->actuator_gear[6 * a], 1.0);
    EXPECT_EQ(m->actuator_ctrllimited[a], 1);
    EXPECT_EQ(m->actuator_ctrlrange[2 * a], -info.max_effort);
    EXPECT_EQ(m->actuator_ctrlrange[2 * a + 1], info.max_effort);
    // geared drives: heavy reflected inertia on the main axes
    EXPECT_EQ(m->dof_armature[m->jnt_dofadr[j]], i < 3 ? 1.0 : 0.1);
  }
  EXPECT_GE(IdOf(m, mjOBJ_SITE, "tool0"), 0);
  EXPECT_GE(IdOf(m, mjOBJ_SITE, "tcp"), 0);
  // total mass about 98 kg of robot plus about 1 kg of gripper
  double mass = 0;
  for (int b = IdOf(m, mjOBJ_BODY, "base_link"); b < m->nbody; ++b) {
    if (m->body_rootid[b] == IdOf(m, mjOBJ_BODY, "base_link")) mass += m->body_mass[b];
  }
  EXPECT_NEAR(mass, 98.5, 1.0);
}

TEST_P(ModelFileTest, GripperOpensSymmetrically) {
  FailOnMujocoWarning no_warnings;
  auto mj = LoadMjcf(GetParam());
  ASSERT_TRUE(mj.model) << mj.load_error;
  const mjModel* m = mj.model.get();
  mjData* d = mj.data.get();
  const int left = IdOf(m, mjOBJ_JOINT, "finger_left");
  const int right = IdOf(m, mjOBJ_JOINT, "finger_right");
  const int act = IdOf(m, mjOBJ_ACTUATOR, "gripper");
  ASSERT_GE(act, 0);
  EXPECT_EQ(m->jnt_type[left], mjJNT_SLIDE);
  EXPECT_EQ(m->jnt_range[2 * left], 0.0);
  EXPECT_EQ(m->jnt_range[2 * left + 1], 0.04);
  EXPECT_EQ(m->jnt_range[2 * right + 1], 0.04);
  EXPECT_EQ(m->actuator_trnid[2 * act], left);
  EXPECT_EQ(m->actuator_ctrlrange[2 * act], 0.0);
  EXPECT_EQ(m->actuator_ctrlrange[2 * act + 1], 0.04);
  EXPECT_EQ(m->neq, 1);
  EXPECT_EQ(m->eq_type[0], mjEQ_JOINT);

  // hold the arm still (gravity compensation by hand) and open to 0.03 m per finger;
  // the two coupled slides' damping (2 x 200 N s/m) against kp 800 N/m is a 0.5 s
  // time constant, so 3 s settle within 0.03 x e^-6 = 0.07 mm
  d->ctrl[act] = 0.03;
  for (int step = 0; step < 3000; ++step) {
    for (int i = 0; i < 6; ++i) d->qfrc_applied[i] = d->qfrc_bias[i];
    mj_step(m, d);
  }
  const double ql = d->qpos[m->jnt_qposadr[left]];
  const double qr = d->qpos[m->jnt_qposadr[right]];
  EXPECT_NEAR(ql, 0.03, 1e-3);
  EXPECT_NEAR(qr, ql, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Models, ModelFileTest, ::testing::Values("irb140.xml", "lab_cell.xml"));

struct Wall {
  const char* name;
  Eigen::Vector3d normal;  // into the safe side
  int axis;                // the coordinate the wall fixes
  double value;
};

TEST(LabCellTest, VirtualWallsFollowTheNormalConvention) {
  auto mj = LoadMjcf("lab_cell.xml");
  ASSERT_TRUE(mj.model) << mj.load_error;
  const mjModel* m = mj.model.get();
  mjData* d = mj.data.get();
  mj_forward(m, d);
  const Wall walls[] = {
      {"vwall_front", {-1, 0, 0}, 0, 0.85},  {"vwall_back", {1, 0, 0}, 0, -0.40},
      {"vwall_left", {0, -1, 0}, 1, 0.50},   {"vwall_right", {0, 1, 0}, 1, -0.50},
      {"vwall_ceiling", {0, 0, -1}, 2, 1.10}, {"vwall_table", {0, 0, 1}, 2, 0.22},
  };
  for (const Wall& w : walls) {
    const int g = IdOf(m, mjOBJ_GEOM, w.name);
    ASSERT_GE(g, 0);
    EXPECT_EQ(m->geom_type[g], mjGEOM_BOX) << w.name;
    EXPECT_EQ(m->geom_contype[g], 0) << w.name;
    EXPECT_EQ(m->geom_conaffinity[g], 0) << w.name;
    EXPECT_EQ(m->geom_group[g], 2) << w.name;
    EXPECT_EQ(m->geom_size[3 * g + 2], 0.001) << w.name;
    EXPECT_LT(m->geom_rgba[4 * g + 3], 0.5) << w.name;
    // plane: centre on it, local +z (3rd column of xmat) = inward normal
    const Eigen::Vector3d z(d->geom_xmat[9 * g + 2], d->geom_xmat[9 * g + 5],
                            d->geom_xmat[9 * g + 8]);
    EXPECT_NEAR((z - w.normal).norm(), 0.0, 1e-12) << w.name;
    EXPECT_NEAR(d->geom_xpos[3 * g + w.axis], w.value, 1e-12) << w.name;
  }
  // the tcp at q = 0 is inside every wall's safe side
  const int tcp = IdOf(m, mjOBJ_SITE, "tcp");
  for (const Wall& w : walls) {
    const int g = IdOf(m, mjOBJ_GEOM, w.name);
    double side = 0;
    for (int k = 0; k < 3; ++k) {
      side += (d->site_xpos[3 * tcp + k] - d->geom_xpos[3 * g + k]) * w.normal[k];
    }
    EXPECT_GT(side, 0.0) << w.name;
  }
}

TEST(LabCellTest, ObstaclesAndCameraExist) {
  auto mj = LoadMjcf("lab_cell.xml");
  ASSERT_TRUE(mj.model) << mj.load_error;
  const mjModel* m = mj.model.get();
  mjData* d = mj.data.get();
  mj_forward(m, d);
  struct Box {
    const char* name;
    double lo[3], hi[3];
  };
  const Box boxes[] = {{"table", {0.40, -0.40, 0.0}, {0.90, 0.40, 0.20}},
                       {"cabinet", {-0.25, 0.55, 0.0}, {0.25, 0.95, 1.0}},
                       {"box", {0.525, -0.025, 0.20}, {0.575, 0.025, 0.25}}};
  for (const Box& b : boxes) {
    const int g = IdOf(m, mjOBJ_GEOM, b.name);
    ASSERT_GE(g, 0);
    EXPECT_EQ(m->geom_type[g], mjGEOM_BOX) << b.name;
    EXPECT_NE(m->geom_contype[g] & m->geom_conaffinity[IdOf(m, mjOBJ_GEOM, "link_3")], 0)
        << b.name << " must collide with the robot";
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(d->geom_xpos[3 * g + k] - m->geom_size[3 * g + k], b.lo[k], 1e-12) << b.name;
      EXPECT_NEAR(d->geom_xpos[3 * g + k] + m->geom_size[3 * g + k], b.hi[k], 1e-12) << b.name;
    }
  }
  // the back wall is a plane: face at x = -0.58, facing the robot (+x), solid behind
  const int wall = IdOf(m, mjOBJ_GEOM, "back_wall");
  ASSERT_GE(wall, 0);
  EXPECT_EQ(m->geom_type[wall], mjGEOM_PLANE);
  EXPECT_NEAR(d->geom_xpos[3 * wall], -0.58, 1e-12);
  EXPECT_NEAR(d->geom_xmat[9 * wall + 2], 1.0, 1e-12);  // local z (the normal) = world +x
  EXPECT_NEAR(d->geom_xmat[9 * wall + 5], 0.0, 1e-12);
  EXPECT_NEAR(d->geom_xmat[9 * wall + 8], 0.0, 1e-12);
  EXPECT_NE(m->geom_contype[wall] & m->geom_conaffinity[IdOf(m, mjOBJ_GEOM, "link_3")], 0);
  const int box_body = IdOf(m, mjOBJ_BODY, "box");
  EXPECT_NEAR(m->body_mass[box_body], 0.2, 1e-12);
  EXPECT_EQ(m->jnt_type[m->body_jntadr[box_body]], mjJNT_FREE);
  EXPECT_GE(IdOf(m, mjOBJ_CAMERA, "overview"), 0);
  EXPECT_GE(m->nlight, 1);
  // the arm in the zero pose touches nothing (the cube rests on the table)
  const int robot = IdOf(m, mjOBJ_BODY, "base_link");
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
    EXPECT_NE(m->body_rootid[b1], robot) << mj_id2name(m, mjOBJ_GEOM, d->contact[c].geom1);
    EXPECT_NE(m->body_rootid[b2], robot) << mj_id2name(m, mjOBJ_GEOM, d->contact[c].geom2);
  }
}

}  // namespace
}  // namespace handjog::kinematics

namespace handjog::kinematics {
namespace {

// The gripper can pick the cube: the arm is driven kinematically along an IK path
// (qpos and qvel written every step), the fingers and the cube are simulated.
TEST(LabCellTest, GripperPicksTheCube) {
  FailOnMujocoWarning no_warnings;
  const RobotModel urdf = Irb140();
  auto mj = LoadMjcf("lab_cell.xml");
  ASSERT_TRUE(mj.model) << mj.load_error;
  const mjModel* m = mj.model.get();
  mjData* d = mj.data.get();
  int qadr[kNumJoints], dadr[kNumJoints];
  for (int i = 0; i < kNumJoints; ++i) {
    const int j = IdOf(m, mjOBJ_JOINT, urdf.joints()[i].name.c_str());
    qadr[i] = m->jnt_qposadr[j];
    dadr[i] = m->jnt_dofadr[j];
  }
  const int gripper = IdOf(m, mjOBJ_ACTUATOR, "gripper");
  const int box = IdOf(m, mjOBJ_BODY, "box");

  // tcp pointing down, fingers closing along world y
  auto arm_at = [&](double z, Vector6d* q) {
    Isometry3d pose = Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(3.14159265358979323846, Vector3d::UnitY()).toRotationMatrix();
    pose.translation() = Vector3d(0.55, 0.0, z);
    std::array<Vector6d, 8> sol;
    const int n = AnalyticIk(urdf, pose, &sol);
    if (n == 0) return false;
    // elbow up, wrist not flipped: the solution closest to a reference pose
    const Vector6d ref = (Vector6d() << 0, 0.5, 0.3, 0, 0.8, 0).finished();
    int best = 0;
    for (int k = 1; k < n; ++k) {
      if ((sol[k] - ref).norm() < (sol[best] - ref).norm()) best = k;
    }
    *q = sol[best];
    return true;
  };
  // phases: hover and open, descend, close, lift
  const double dt = m->opt.timestep;
  Vector6d q_prev;
  ASSERT_TRUE(arm_at(0.35, &q_prev));
  for (int step = 0; step < 3000; ++step) {
    const double t = step * dt;
    double z = 0.35;
    if (t >= 0.3 && t < 0.8) z = 0.35 - (0.35 - 0.225) * (t - 0.3) / 0.5;
    if (t >= 0.8 && t < 1.5) z = 0.225;
    if (t >= 1.5 && t < 2.5) z = 0.225 + (0.45 - 0.225) * (t - 1.5) / 1.0;
    if (t >= 2.5) z = 0.45;
    Vector6d q;
    ASSERT_TRUE(arm_at(z, &q)) << "z " << z;
    for (int i = 0; i < kNumJoints; ++i) {
      d->qpos[qadr[i]] = q[i];
      d->qvel[dadr[i]] = step == 0 ? 0.0 : (q[i] - q_prev[i]) / dt;
      // cancel gravity so the solver does not see the arm falling within the step
      d->qfrc_applied[dadr[i]] = d->qfrc_bias[dadr[i]];
    }
    q_prev = q;
    d->ctrl[gripper] = t < 0.9 ? 0.04 : 0.0;
    mj_step(m, d);
  }
  const double box_z = d->xpos[3 * box + 2];
  // the tcp ends at z = 0.45: the cube came along, sagging at most a few millimetres
  EXPECT_GT(box_z, 0.44) << "the cube was not lifted";
  EXPECT_NEAR(d->xpos[3 * box + 0], 0.55, 0.01);
  EXPECT_NEAR(d->xpos[3 * box + 1], 0.0, 0.01);
}

}  // namespace
}  // namespace handjog::kinematics
