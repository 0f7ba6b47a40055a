#include "kinematics/robot_model.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/files.h"
#include "core/errors.h"
#include "kinematics/kinematics.h"

namespace handjog::kinematics {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;

double Deg(double deg) { return deg * kPi / 180.0; }

std::string UrdfPath() { return handjog::testing::kRoot + "/models/irb140.urdf"; }

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// a minimal serial chain link_0 .. link_n, then tool0 and tcp on fixed joints;
// joint 3 (1-based) can be given another type or lose its <limit>
struct ChainSpec {
  int revolute = 6;
  std::string joint3_type = "revolute";
  bool joint3_limit = true;
  bool with_tcp = true;
  bool tool0_on_link_1 = false;
};

std::string MakeChainUrdf(const ChainSpec& spec) {
  std::ostringstream u;
  u << "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n  <link name=\"base_link\"/>\n";
  std::string parent = "base_link";
  for (int i = 1; i <= spec.revolute; ++i) {
    const std::string link = "link_" + std::to_string(i);
    const std::string type = i == 3 ? spec.joint3_type : "revolute";
    u << "  <link name=\"" << link << "\"/>\n"
      << "  <joint name=\"joint_" << i << "\" type=\"" << type << "\">\n"
      << "    <origin xyz=\"0 0 0.1\" rpy=\"0 0 0\"/><parent link=\"" << parent
      << "\"/><child link=\"" << link << "\"/><axis xyz=\"0 0 1\"/>\n";
    if (i != 3 || spec.joint3_limit) {
      u << "    <limit lower=\"-1\" upper=\"1\" velocity=\"2\" effort=\"3\"/>\n";
    }
    u << "  </joint>\n";
    parent = link;
  }
  const std::string tool_parent = spec.tool0_on_link_1 ? "link_1" : parent;
  u << "  <link name=\"tool0\"/>\n  <joint name=\"to_tool0\" type=\"fixed\"><parent link=\""
    << tool_parent << "\"/><child link=\"tool0\"/></joint>\n";
  if (spec.with_tcp) {
    u << "  <link name=\"tcp\"/>\n  <joint name=\"to_tcp\" type=\"fixed\"><origin "
         "xyz=\"0 0 0.2\"/><parent link=\""
      << parent << "\"/><child link=\"tcp\"/></joint>\n";
  }
  u << "</robot>\n";
  return u.str();
}

// the message of the InputError thrown by loading `xml`, or "" if none
std::string LoadError(const std::string& xml) {
  try {
    RobotModel::FromUrdfString(xml, "test.urdf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotModelTest, LoadsIrb140JointNamesAxesAndOrigins) {
  const RobotModel model = RobotModel::FromUrdfFile(UrdfPath());
  EXPECT_EQ(model.name(), "irb140");
  const double offsets[kNumJoints][3] = {{0, 0, 0},     {0.070, 0, 0.352}, {0, 0, 0.360},
                                         {0.200, 0, 0}, {0.180, 0, 0},     {0.065, 0, 0}};
  const Vector3d axes[kNumJoints] = {Vector3d::UnitZ(), Vector3d::UnitY(), Vector3d::UnitY(),
                                     Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitX()};
  for (int i = 0; i < kNumJoints; ++i) {
    const JointInfo& j = model.joints()[i];
    EXPECT_EQ(j.name, "joint_" + std::to_string(i + 1));
    EXPECT_EQ(j.origin.translation(), Vector3d(offsets[i][0], offsets[i][1], offsets[i][2]))
        << j.name;
    EXPECT_TRUE(j.origin.linear().isIdentity(0.0)) << j.name;
    EXPECT_EQ(j.axis, axes[i]) << j.name;
  }
  EXPECT_TRUE(model.base_offset().isApprox(Isometry3d::Identity(), 0.0));
}

TEST(RobotModelTest, LimitsInRadians) {
  const RobotModel model = RobotModel::FromUrdfFile(UrdfPath());
  const double lower_deg[kNumJoints] = {-180, -90, -230, -200, -115, -400};
  const double upper_deg[kNumJoints] = {180, 110, 50, 200, 115, 400};
  const double speed_deg[kNumJoints] = {250, 250, 260, 360, 360, 450};
  const double effort[kNumJoints] = {300, 300, 200, 60, 60, 30};
  for (int i = 0; i < kNumJoints; ++i) {
    const JointInfo& j = model.joints()[i];
    EXPECT_NEAR(j.lower, Deg(lower_deg[i]), 1e-15) << j.name;
    EXPECT_NEAR(j.upper, Deg(upper_deg[i]), 1e-15) << j.name;
    EXPECT_NEAR(j.max_velocity, Deg(speed_deg[i]), 1e-15) << j.name;
    EXPECT_EQ(j.max_effort, effort[i]) << j.name;
    EXPECT_EQ(model.lower()[i], j.lower);
    EXPECT_EQ(model.upper()[i], j.upper);
    EXPECT_EQ(model.max_velocity()[i], j.max_velocity);
  }
  // the file writes the exact doubles
  EXPECT_EQ(model.joints()[1].lower, -1.5707963267948966);
  EXPECT_EQ(model.joints()[2].lower, -4.014257279586958);
}

TEST(RobotModelTest, ToolFramesAndTcpAtZero) {
  const RobotModel model = RobotModel::FromUrdfFile(UrdfPath());
  // tool0: rpy (0, pi/2, 0) on link_6, so its z axis is link_6's x
  const Matrix3d ry = Eigen::AngleAxisd(kPi / 2, Vector3d::UnitY()).toRotationMatrix();
  EXPECT_TRUE(model.tool0_offset().linear().isApprox(ry, 1e-15));
  EXPECT_EQ(model.tool0_offset().translation(), Vector3d::Zero());
  EXPECT_TRUE(model.tcp_offset().linear().isApprox(ry, 1e-15));
  EXPECT_NEAR((model.tcp_offset().translation() - Vector3d(0.160, 0, 0)).norm(), 0.0, 1e-15);

  const Isometry3d tcp = TcpPose(model, Vector6d::Zero());
  EXPECT_NEAR((tcp.translation() - Vector3d(0.675, 0, 0.712)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((tcp.linear().col(2) - Vector3d::UnitX()).norm(), 0.0, 1e-15);
  ChainFrames f;
  ComputeFrames(model, Vector6d::Zero(), &f);
  EXPECT_NEAR((f.tool0.translation() - Vector3d(0.515, 0, 0.712)).norm(), 0.0, 1e-15);
}

TEST(RobotModelTest, HashIsFnv1aOfTheText) {
  const std::string text = ReadText(UrdfPath());
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  const RobotModel from_file = RobotModel::FromUrdfFile(UrdfPath());
  EXPECT_EQ(from_file.hash(), h);
  EXPECT_EQ(RobotModel::FromUrdfString(text, "x").hash(), h);
  EXPECT_NE(RobotModel::FromUrdfString(text + " ", "x").hash(), h);
}

TEST(RobotModelTest, SyntheticChainLoads) {
  const RobotModel model = RobotModel::FromUrdfString(MakeChainUrdf({}), "test.urdf");
  EXPECT_EQ(model.name(), "chain");
  EXPECT_EQ(model.joints()[5].max_effort, 3.0);
  EXPECT_NEAR(TcpPose(model, Vector6d::Zero()).translation().z(), 0.8, 1e-15);
}

TEST(RobotModelTest, ErrorUnreadableFile) {
  try {
    RobotModel::FromUrdfFile("/nonexistent/robot.urdf");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.urdf: cannot open URDF file");
  }
}

TEST(RobotModelTest, ErrorParseFailure) {
  // the parser's own reason (tinyxml via urdfdom) follows our prefix
  EXPECT_EQ(LoadError("<robot name=\"x\"><link name=\"a\"></robot>"),
            "test.urdf: URDF parse failed: Error reading end tag.");
  EXPECT_EQ(LoadError("this is not xml"), "test.urdf: URDF parse failed: Error document empty.");
}

TEST(RobotModelTest, ErrorMissingLink) {
  ChainSpec spec;
  spec.with_tcp = false;
  EXPECT_EQ(LoadError(MakeChainUrdf(spec)), "test.urdf: URDF has no link named 'tcp'");
}

TEST(RobotModelTest, ErrorWrongJointCount) {
  ChainSpec spec;
  spec.revolute = 5;
  EXPECT_EQ(LoadError(MakeChainUrdf(spec)),
            "test.urdf: the chain 'base_link' -> 'tcp' has 5 revolute joints; expected 6");
  spec.revolute = 7;
  EXPECT_THAT(LoadError(MakeChainUrdf(spec)), HasSubstr("has 7 revolute joints; expected 6"));
}

TEST(RobotModelTest, ErrorContinuousJoint) {
  ChainSpec spec;
  spec.joint3_type = "continuous";
  spec.joint3_limit = false;
  EXPECT_EQ(LoadError(MakeChainUrdf(spec)),
            "test.urdf: joint 'joint_3' between 'base_link' and 'tcp' is continuous; only "
            "revolute (with limits) and fixed joints are supported");
}

TEST(RobotModelTest, ErrorMissingLimits) {
  // urdfdom itself rejects a revolute joint without <limit>; the message carries its reason
  ChainSpec spec;
  spec.joint3_limit = false;
  const std::string message = LoadError(MakeChainUrdf(spec));
  EXPECT_THAT(message, HasSubstr("test.urdf: URDF parse failed"));
  EXPECT_THAT(message,
              HasSubstr("Joint [joint_3] is of type REVOLUTE but it does not specify limits"));
}

TEST(RobotModelTest, ErrorToolNotRigid) {
  ChainSpec spec;
  spec.tool0_on_link_1 = true;
  EXPECT_EQ(LoadError(MakeChainUrdf(spec)),
            "test.urdf: link 'tool0' is not rigidly attached below link 'link_6' (the child of "
            "joint 'joint_6')");
}

}  // namespace
}  // namespace handjog::kinematics
