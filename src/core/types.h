#pragma once
// Fixed-size Eigen aliases and the simulated/wall time type used across handjog.
// Everything inside the stack is SI: metres, radians, seconds.

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace handjog {

inline constexpr int kNumJoints = 6;

using Vector3d = Eigen::Vector3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix3d = Eigen::Matrix3d;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Quaterniond = Eigen::Quaterniond;
using Isometry3d = Eigen::Isometry3d;

// Time in integer nanoseconds: exact, so a scenario is bit-identical run to run.
using TimeNs = std::int64_t;

inline constexpr TimeNs kNsPerSecond = 1'000'000'000;

// Seconds -> nanoseconds, rounded to the nearest nanosecond.
constexpr TimeNs SecondsToNs(double s) {
  return static_cast<TimeNs>(s * 1e9 + (s >= 0 ? 0.5 : -0.5));
}

// Nanoseconds -> seconds.
constexpr double NsToSeconds(TimeNs t) { return static_cast<double>(t) * 1e-9; }

}  // namespace handjog
