#pragma once
// What teleoperation asks for, what the safety layer sends, what the robot reports.

#include <cstdint>

#include "core/types.h"

namespace handjog {

enum class MotionKind : std::uint8_t {
  kHold = 0,        // stand still
  kTwist,           // Cartesian velocity of the TCP, base frame
  kJointVelocity,   // joint velocities
};

enum class GripperCommand : std::int8_t { kRelease = -1, kNone = 0, kGrab = 1 };

// One cycle's request from teleop, before any safety limit.
struct MotionRequest {
  MotionKind kind = MotionKind::kHold;
  // kTwist: [vx vy vz wx wy wz] of the TCP in the base frame (m/s, rad/s)
  Vector6d twist = Vector6d::Zero();
  // kJointVelocity: rad/s per joint
  Vector6d joint_velocity = Vector6d::Zero();
  GripperCommand gripper = GripperCommand::kNone;
};

// One cycle's command to the robot, after the safety filter.
struct JointCommand {
  Vector6d position = Vector6d::Zero();  // rad, reference position
  Vector6d velocity = Vector6d::Zero();  // rad/s, reference velocity (feed-forward)
  double gripper = 0.0;                  // 0 open .. 1 closed (reference)
  TimeNs stamp = 0;
};

// What the robot side reports each cycle.
struct RobotState {
  Vector6d position = Vector6d::Zero();  // rad
  Vector6d velocity = Vector6d::Zero();  // rad/s
  double gripper = 0.0;                  // 0 open .. 1 closed (measured)
  TimeNs stamp = 0;
  bool valid = false;
};

}  // namespace handjog
