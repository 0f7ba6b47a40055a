#pragma once
// Ground truth for the teleoperation modes (issue 4): how the TCP, the joints and the
// box really moved in MuJoCo, plus two monitors of the stack's own reported state
// (engagement and menu), used where the control guide's promise IS that state.
// Windows [from_s, to_s] are simulated seconds; to_s defaults to the end of the run.
//
// Expectation kinds (parameters, units in the names):
//   tcp_twist {from_s, to_s, linear_mm_s: [3], angular_deg_s: [3], tolerance_pct: 2,
//       zero_mm_s: 0.5, zero_deg_s: 0.1}   the mean TCP site velocity over the window
//       (MuJoCo mj_objectVelocity, world frame, sampled every physics step) matches:
//       |mean - expected| <= tolerance_pct % of |expected|, or <= zero_* when the
//       expected part is zero (both parts default to zero)
//   tcp_still {from_s, to_s, max_mm, max_deg}   the TCP never moves farther than max_mm
//       (and turns more than max_deg, if given) from where it was at from_s
//   tcp_circle {from_s, to_s, plane: xy|xz|yz, radius_mm, tolerance_mm, min_arc_deg}
//       the TCP path in the window is a circle: least-squares fit radius within
//       tolerance_mm of radius_mm, every sample within tolerance_mm of the fitted
//       circle and of the plane, and at least min_arc_deg swept
//   joint_jog {joint, from_s, to_s, direction: positive|negative, min_deg: 1,
//       expect_deg_s, tolerance_pct: 2, others_max_deg: 0.05}   the joint's qpos moves
//       that way by at least min_deg over the window, its mean qvel matches
//       expect_deg_s (if given, signed), every other joint moves less than
//       others_max_deg
//   pick_and_place {body: box, lift_mm, held_from_s, held_to_s, rest_tolerance_mm: 2}
//       the body is at least lift_mm above its start height throughout the held
//       window, and ends at rest (< 1 mm/s) within rest_tolerance_mm of its start height
//   softener_no_peak {pre_from_s, pre_to_s, post_from_s, post_to_s, tolerance_pct: 1}
//       the TCP speed after reacquisition never exceeds the highest speed before the
//       loss by more than tolerance_pct %
//   engaged {from_s, to_s, value: false}   the stack reports engaged == value in every
//       control cycle of the window
//   menu_sequence {menus: [main, linear, ...]}   the menus the stack shows, each change
//       listed once, are exactly these (teleop::MenuName)

#include <memory>
#include <string>

#include "scenario/monitors.h"

namespace handjog::scenario {

void ValidateTcpTwist(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeTcpTwist(const ExpectationSpec& e, const MonitorContext& c);
void ValidateTcpStill(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeTcpStill(const ExpectationSpec& e, const MonitorContext& c);
void ValidateTcpCircle(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeTcpCircle(const ExpectationSpec& e, const MonitorContext& c);
void ValidateJointJog(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeJointJog(const ExpectationSpec& e, const MonitorContext& c);
void ValidatePickAndPlace(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakePickAndPlace(const ExpectationSpec& e, const MonitorContext& c);
void ValidateSoftenerNoPeak(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeSoftenerNoPeak(const ExpectationSpec& e, const MonitorContext& c);
void ValidateEngaged(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeEngaged(const ExpectationSpec& e, const MonitorContext& c);
void ValidateMenuSequence(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeMenuSequence(const ExpectationSpec& e, const MonitorContext& c);

}  // namespace handjog::scenario
