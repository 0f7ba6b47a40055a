#pragma once
// The samples the project exchanges, declared once as LabComm .lc text (the
// original thesis' file plus the joint contract) and typed views of them.
// Conversions between the typed views and Values are real-time safe when the
// Value was made by MakeValue for that sample's type.

#include <array>
#include <cstdint>

#include "labcomm/types.h"

namespace handjog::labcomm {

// The .lc source of every sample below.
inline constexpr const char* kSamplesLc = R"lc(
// legacy contract: the original samples, unchanged (control guide, "LabComm samples")
sample struct { double data[7]; int jogbyjoint; } leap2extctrl;
sample struct { double data[7]; int jogbyjoint; } extctrl2leap;
// joint contract: a joint reference for a robot side that only passes signals on,
// and the measured joint state it returns
sample struct {
  double position[6];   // rad
  double velocity[6];   // rad/s
  double gripper;       // 0 open .. 1 closed
  long sequence;        // increments by one per control cycle
  long stamp_ns;        // the controller's time of the command
} joint_reference;
sample struct {
  double position[6];   // rad, measured
  double velocity[6];   // rad/s, measured
  double gripper;       // 0 open .. 1 closed, measured
  long sequence;        // the last joint_reference sequence applied
  long stamp_ns;        // the robot side's time of the measurement
} joint_state;
)lc";

// The parsed declarations (parsed once, immutable).
struct ProjectSamples {
  SampleDecl leap2extctrl;
  SampleDecl extctrl2leap;
  SampleDecl joint_reference;
  SampleDecl joint_state;
};
const ProjectSamples& Samples();

// leap2extctrl / extctrl2leap: data[0..5] the 6 DOF command or feedback, data[6]
// the gripper, jogbyjoint the mode (0 Cartesian, 1..6 that joint, -1 imitation).
struct LegacySample {
  std::array<double, 7> data{};
  std::int32_t jogbyjoint = 0;
};

// joint_reference / joint_state.
struct JointSample {
  std::array<double, 6> position{};
  std::array<double, 6> velocity{};
  double gripper = 0.0;
  std::int64_t sequence = 0;
  std::int64_t stamp_ns = 0;
};

// Typed view -> Value (made by MakeValue of the matching declaration).
void ToValue(const LegacySample& s, Value* v) noexcept;
void ToValue(const JointSample& s, Value* v) noexcept;
// Value (decoded under the matching declaration) -> typed view.
void FromValue(const Value& v, LegacySample* s) noexcept;
void FromValue(const Value& v, JointSample* s) noexcept;

}  // namespace handjog::labcomm
