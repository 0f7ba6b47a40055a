#pragma once
// EGM codec: the project's values (SI: rad, rad/s) in and out of ABB's EGM messages
// (degrees and deg/s on the wire), for both ends of the link:
//
//   PC side     ReadEgmRobot  (datagram -> EgmFeedback, or a refusal reason)
//               FillEgmSensor (JointCommand -> the EgmSensor answering one EgmRobot)
//   robot side  FillEgmRobot  (EgmFeedback -> EgmRobot)
//               ReadEgmSensor (datagram -> EgmReference, or a refusal reason)
//
// The messages are the caller's, made once and kept for the link's life: protobuf
// reuses a message's sub-messages and repeated-field capacity, so after the first
// message of each shape reading and filling allocate nothing (tests/egm proves it
// over 1000 cycles). Every function here is noexcept; none blocks. A hostile datagram
// (unknown fields, hundreds of test signals) may make protobuf grow a message once;
// it is refused all the same when it breaks a rule below.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/motion.h"
#include "core/types.h"
#include "egm/egm.pb.h"

namespace handjog::egm {

inline constexpr double kRadPerDeg = M_PI / 180.0;
inline constexpr double kDegPerRad = 180.0 / M_PI;
constexpr double RadFromDeg(double deg) noexcept { return deg * kRadPerDeg; }
constexpr double DegFromRad(double rad) noexcept { return rad * kDegPerRad; }

// EGM's fastest cycle: the controller sends one EgmRobot every 4 ms (250 Hz).
inline constexpr double kEgmCycleS = 0.004;
// No EgmRobot or EgmSensor the protocol defines comes near this (a full EgmRobot,
// every optional field set, is well under 1 KiB); a larger datagram is refused unread.
inline constexpr std::size_t kMaxEgmMessage = 4096;
// A joint beyond this (rad, about 5730 deg) is no robot's: refused as out of range.
inline constexpr double kAbsurdJointRad = 100.0;

// Why a datagram was refused (never used): counted per reason by both ends.
enum class EgmRefusal : std::uint8_t {
  kTruncated,     // not a whole protobuf message: cut short, garbage, a required field missing
  kNotEgmRobot,   // parsed, but not controller data (no header, mtype not MSGTYPE_DATA)
  kNotEgmSensor,  // parsed, but not a sensor correction (no header, mtype not MSGTYPE_CORRECTION)
  kOversized,     // larger than kMaxEgmMessage (or than the receive buffer)
  kSeqBackwards,  // header.seqno not after the last accepted one (uint32 wrap-around allowed)
  kNonFinite,     // a joint (or speed) is NaN or infinite
  kOutOfRange,    // a joint beyond kAbsurdJointRad
  kWrongCount,    // not exactly 6 robot joints (or none at all)
  kJointJump,     // feedback farther from the last accepted than the joints' top speeds allow
  kForeignPeer,   // from an address other than the robot's the PC side pinned (its check, unread)
  kCount
};
inline constexpr int kNumEgmRefusals = static_cast<int>(EgmRefusal::kCount);
// "truncated", "not_egm_robot", "not_egm_sensor", "oversized", "seq_backwards",
// "non_finite", "out_of_range", "wrong_count", "joint_jump", "foreign_peer"
const char* EgmRefusalName(EgmRefusal r) noexcept;

// The controller's states, with the wire's numbers.
enum class MotorState : std::uint8_t { kUndefined = 0, kOn = 1, kOff = 2 };
enum class MciState : std::uint8_t { kUndefined = 0, kError = 1, kStopped = 2, kRunning = 3 };
enum class RapidState : std::uint8_t { kUndefined = 0, kStopped = 1, kRunning = 2 };
// "undefined" | "on" | "off"; "undefined" | "error" | "stopped" | "running";
// "undefined" | "stopped" | "running"
const char* MotorStateName(MotorState s) noexcept;
const char* MciStateName(MciState s) noexcept;
const char* RapidStateName(RapidState s) noexcept;

// True when seqno `seq` comes after `last` in uint32 arithmetic: up to 2^31 - 1
// ahead, so 0 follows 4294967295. Equal is not after.
constexpr bool SeqAfter(std::uint32_t seq, std::uint32_t last) noexcept {
  const std::uint32_t d = seq - last;
  return d != 0 && d < 0x80000000u;
}

// One EgmRobot, in SI.
struct EgmFeedback {
  std::uint32_t seqno = 0;
  std::uint32_t tm_ms = 0;                    // the controller's clock
  Vector6d position = Vector6d::Zero();       // rad: feedBack.joints
  bool has_planned = false;
  Vector6d planned = Vector6d::Zero();        // rad: planned.joints (when 6 and finite)
  MotorState motors = MotorState::kUndefined;
  MciState mci = MciState::kUndefined;
  RapidState rapid = RapidState::kUndefined;
  bool convergence_met = false;               // mciConvergenceMet
  double utilization_rate = 0.0;              // % of the motion cycle, 0 when absent
};

// One EgmSensor joint reference, in SI.
struct EgmReference {
  std::uint32_t seqno = 0;                    // the robot message it answers
  std::uint32_t tm_ms = 0;                    // the sensor's clock
  Vector6d position = Vector6d::Zero();       // rad: planned.joints
  bool has_velocity = false;
  Vector6d velocity = Vector6d::Zero();       // rad/s: speedRef.joints
};

// ---- PC side ----------------------------------------------------------------------
// Parses `size` bytes into *msg (kept by the caller) and reads it into *out. False,
// with *why, when the datagram must be refused: kOversized, kTruncated, kNotEgmRobot,
// kWrongCount (feedBack.joints absent or not 6), kNonFinite, kOutOfRange. Unset
// states read as undefined. Stateless: sequence and jump checks are the caller's.
bool ReadEgmRobot(const std::uint8_t* data, std::size_t size, abb::egm::EgmRobot* msg,
                  EgmFeedback* out, EgmRefusal* why) noexcept;

// Fills *msg (kept by the caller) as the answer to robot message `seqno`: header
// {seqno echoed, tm_ms, MSGTYPE_CORRECTION}, planned.joints = command.position (deg),
// speedRef.joints = command.velocity (deg/s). Nothing else is set.
void FillEgmSensor(const JointCommand& command, std::uint32_t seqno, std::uint32_t tm_ms,
                   abb::egm::EgmSensor* msg) noexcept;

// ---- robot side -------------------------------------------------------------------
// Fills *msg (kept by the caller) from `feedback`: header {seqno, tm_ms,
// MSGTYPE_DATA}, feedBack.joints (deg), planned.joints when has_planned, the three
// states, mciConvergenceMet and utilizationRate.
void FillEgmRobot(const EgmFeedback& feedback, abb::egm::EgmRobot* msg) noexcept;

// Parses `size` bytes into *msg (kept by the caller) and reads it into *out. False,
// with *why: kOversized, kTruncated, kNotEgmSensor, kWrongCount (planned.joints
// absent or not 6, or speedRef.joints present and not 6), kNonFinite, kOutOfRange
// (positions only). A speedRef without joints leaves has_velocity false.
bool ReadEgmSensor(const std::uint8_t* data, std::size_t size, abb::egm::EgmSensor* msg,
                   EgmReference* out, EgmRefusal* why) noexcept;

// ---- both ---------------------------------------------------------------------------
// Serializes `msg` into buf (capacity bytes). The bytes written, 0 when it does not
// fit. Allocation-free.
std::size_t SerializeEgm(const google::protobuf::MessageLite& msg, std::uint8_t* buf,
                         std::size_t capacity) noexcept;

}  // namespace handjog::egm
