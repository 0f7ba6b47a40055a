#pragma once
// RobotModel: the immutable kinematic description of a serial 6-axis arm, built
// from a URDF through urdfdom (no hard-coded DH table). Configure-time only.

#include <array>
#include <string>

#include "core/types.h"

namespace handjog::kinematics {

// One revolute joint of the chain, as the URDF states it.
struct JointInfo {
  std::string name;
  Isometry3d origin = Isometry3d::Identity();  // parent link frame -> joint frame at q = 0
  Vector3d axis = Vector3d::UnitZ();           // unit, in the joint frame
  double lower = 0.0;                          // rad
  double upper = 0.0;                          // rad
  double max_velocity = 0.0;                   // rad/s
  double max_effort = 0.0;                     // N m
};

// Immutable after construction. Copyable; holds no pointers into urdfdom.
class RobotModel {
 public:
  // Parses a URDF file and extracts the chain base_link -> tcp_link, which must
  // contain exactly 6 revolute joints (fixed joints are folded in).
  // Throws InputError naming the file and what is wrong.
  static RobotModel FromUrdfFile(const std::string& path,
                                 const std::string& base_link = "base_link",
                                 const std::string& tool0_link = "tool0",
                                 const std::string& tcp_link = "tcp");
  // Same, from URDF text; `origin` names the source in error messages.
  static RobotModel FromUrdfString(const std::string& xml, const std::string& origin,
                                   const std::string& base_link = "base_link",
                                   const std::string& tool0_link = "tool0",
                                   const std::string& tcp_link = "tcp");

  const std::array<JointInfo, kNumJoints>& joints() const { return joints_; }
  // base_link -> frame of joint 1's parent link (fixed joints before joint 1)
  const Isometry3d& base_offset() const { return base_offset_; }
  // last joint's child link -> tool0 (flange) and -> tcp (gripper centre point)
  const Isometry3d& tool0_offset() const { return tool0_offset_; }
  const Isometry3d& tcp_offset() const { return tcp_offset_; }
  const Vector6d& lower() const { return lower_; }
  const Vector6d& upper() const { return upper_; }
  const Vector6d& max_velocity() const { return max_velocity_; }
  const std::string& name() const { return name_; }
  // FNV-1a hash of the URDF text, to tie recordings to the model they came from
  std::uint64_t hash() const { return hash_; }

 private:
  std::string name_;
  std::array<JointInfo, kNumJoints> joints_{};
  Isometry3d base_offset_ = Isometry3d::Identity();
  Isometry3d tool0_offset_ = Isometry3d::Identity();
  Isometry3d tcp_offset_ = Isometry3d::Identity();
  Vector6d lower_ = Vector6d::Zero();
  Vector6d upper_ = Vector6d::Zero();
  Vector6d max_velocity_ = Vector6d::Zero();
  std::uint64_t hash_ = 0;
};

}  // namespace handjog::kinematics
