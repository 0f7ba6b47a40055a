#pragma once
// Per-cycle status codes (MoveIt Servo's style): what the safety layer did and why.
// Every stage of the SafetyFilter reports one code; a cycle's StepStatus keeps the
// set of codes raised (a bitmask) and the most severe one.

#include <cstdint>
#include <string_view>

namespace handjog {

// Ordered by severity: a later code outranks an earlier one.
enum class SafetyCode : std::uint8_t {
  kOk = 0,
  kSoftening,            // ramping up after (re)acquiring the hands
  kScaledForSpeed,       // Cartesian or joint speed cap scaled the command
  kScaledForAcceleration,  // the change of joint velocity was bounded
  kScaledForSingularity, // damped least squares near a singular configuration
  kCrossingSingularity,  // joint 3 or 5 is being driven through its singular band
  kScaledForJointLimit,  // a joint approaches its position limit
  kScaledForWall,        // motion toward a wall or keep-out box is ramped down
  kScaledForCollision,   // two robot links approach each other: ramped down
  kHaltJointLimit,       // a joint is at its limit margin: only releasing motion
  kHaltWall,             // at a wall or keep-out box: only motion back or along it
  kHaltCollision,        // two robot links at their stop clearance: only separating
  kHold,                 // no motion requested (disengaged, or engaged with nothing to do)
  kHaltStaleInput,       // no fresh hand frame for too long
  kHaltInvalidInput,     // NaN / Inf / absurd input rejected
  // the measured joint state jumped beyond what the joint speeds allow (or is not
  // finite): hold; resynchronised after consistent states, a fresh engage is needed.
  // Above invalid input (the robot's own state is in doubt, not one hand frame),
  // below link lost (a link with no state at all is the graver fault)
  kHaltInconsistentState,
  kHaltLinkLost,         // the robot link is down: hold; a fresh engage is needed
  kCount
};

inline constexpr int kNumSafetyCodes = static_cast<int>(SafetyCode::kCount);

// Stable snake_case name of a code, for reports and overlays.
constexpr std::string_view SafetyCodeName(SafetyCode c) {
  switch (c) {
    case SafetyCode::kOk: return "ok";
    case SafetyCode::kSoftening: return "softening";
    case SafetyCode::kScaledForSpeed: return "scaled_for_speed";
    case SafetyCode::kScaledForAcceleration: return "scaled_for_acceleration";
    case SafetyCode::kScaledForSingularity: return "scaled_for_singularity";
    case SafetyCode::kCrossingSingularity: return "crossing_singularity";
    case SafetyCode::kScaledForJointLimit: return "scaled_for_joint_limit";
    case SafetyCode::kScaledForWall: return "scaled_for_wall";
    case SafetyCode::kHaltJointLimit: return "halt_joint_limit";
    case SafetyCode::kScaledForCollision: return "scaled_for_collision";
    case SafetyCode::kHaltWall: return "halt_wall";
    case SafetyCode::kHaltCollision: return "halt_collision";
    case SafetyCode::kHold: return "hold";
    case SafetyCode::kHaltStaleInput: return "halt_stale_input";
    case SafetyCode::kHaltInvalidInput: return "halt_invalid_input";
    case SafetyCode::kHaltInconsistentState: return "halt_inconsistent_state";
    case SafetyCode::kHaltLinkLost: return "halt_link_lost";
    case SafetyCode::kCount: break;
  }
  return "unknown";
}

// The set of codes raised in one cycle plus the most severe one.
struct StepStatus {
  std::uint32_t raised = 0;  // bit i set <=> SafetyCode(i) raised
  SafetyCode worst = SafetyCode::kOk;

  // Raise a code this cycle. Real-time safe.
  constexpr void Raise(SafetyCode c) {
    raised |= 1u << static_cast<unsigned>(c);
    if (static_cast<int>(c) > static_cast<int>(worst)) worst = c;
  }
  constexpr bool Has(SafetyCode c) const {
    return (raised >> static_cast<unsigned>(c)) & 1u;
  }
  constexpr void Merge(const StepStatus& o) {
    for (int i = 0; i < kNumSafetyCodes; ++i)
      if ((o.raised >> i) & 1u) Raise(static_cast<SafetyCode>(i));
  }
};

}  // namespace handjog
