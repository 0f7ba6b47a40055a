#pragma once
// Every expectation kind a scenario may list under `expect:`, with its parameters
// and what it demands: kExpectationKinds below is the one list. ValidateExpectation
// and MakeMonitor (monitors.h) look kinds up in it, and "unknown expectation" lists
// them in its order. A test checks that each row's parameters are exactly the keys
// its monitor accepts, in the order its "unknown key" message lists them.
//
// Parameters are written `key: default` (units in the names; a key without a
// default is required unless the text says otherwise). Windows [from_s, to_s] are
// simulated seconds; to_s defaults to the end of the run. Every monitor judges the
// twin's ground truth (MuJoCo), except engaged and menu_sequence, which judge what
// the stack reports where the control guide's promise IS that state. physics_ok (no
// MuJoCo warning, every qpos finite) is added to every scenario.

#include <string_view>

#include "scenario/monitors.h"
#include "scenario/monitors_teach.h"

namespace handjog::scenario {

// The monitors, by the file that holds them.
// monitors_cell.cc: the robot against the cell and its objects
extern const MonitorFactory kWallStopMonitor, kNoContactMonitor, kNoSelfContactMonitor,
    kPickAndPlaceMonitor;
// monitors_joint.cc: the arm's joints (qpos, qvel)
extern const MonitorFactory kJointRangeMonitor, kJointLimitStopMonitor, kJointJogMonitor,
    kSingularityCrossingMonitor, kJointSpeedMaxMonitor, kStandstillMonitor;
// monitors_tcp.cc: how a site (the TCP) moved
extern const MonitorFactory kTcpSpeedMaxMonitor, kMovedMonitor, kTcpTwistMonitor,
    kTcpStillMonitor, kTcpCircleMonitor, kSoftenerNoPeakMonitor, kAngularSpeedMaxMonitor;
// monitors_stack.cc: what the stack reports
extern const MonitorFactory kEngagedMonitor, kMenuSequenceMonitor;
// monitors_safety.cc: the whole robot body against the walls and obstacles
extern const MonitorFactory kZoneClearanceMonitor;
// monitors_teach.cc
inline constexpr MonitorFactory kTeachReplayMonitor{&ValidateTeachReplay, &MakeTeachReplay};
inline constexpr MonitorFactory kTeachPlayCompleteMonitor{&ValidateTeachPlayComplete,
                                                          &MakeTeachPlayComplete};

struct ExpectationKind {
  std::string_view name;
  std::string_view params;   // "key: default, ..." in the order the monitor reads them
  const MonitorFactory* factory;
};

inline constexpr ExpectationKind kExpectationKinds[] = {
    // the point never crosses plane vwall_<wall> (cell_ground_truth.h) by more than
    // max_penetration_mm and ends at rest (< 1 mm/s) within rest_within_mm of it
    {"wall_stop", "wall, point: tcp, max_penetration_mm: 0, rest_within_mm: 50",
     &kWallStopMonitor},
    // no contact between a robot geom and those geoms (every non-robot geom when
    // `with` is left out); the `allow` pairs [robot geom, geom] are grasps, not
    // collisions (the pads on the cube)
    {"no_contact", "with: [geoms], allow: [[robot geom, geom], ...]", &kNoContactMonitor},
    // every joint stays inside its MJCF range
    {"joint_range", "max_excess_deg: 0", &kJointRangeMonitor},
    // the joint ends at rest within margin_deg inside that limit (default: the
    // safety config's joint margin) and never passes it
    {"joint_limit_stop", "joint, side: lower|upper, margin_deg", &kJointLimitStopMonitor},
    // the linear speed of every listed site (mj_objectVelocity) never exceeds
    // max_mm_s at any physics step
    {"tcp_speed_max", "max_mm_s, sites: [tcp]", &kTcpSpeedMaxMonitor},
    // the point ends at least min_mm from where it started
    {"moved", "point: tcp, min_mm", &kMovedMonitor},
    // the mean TCP site velocity over the window (mj_objectVelocity, world frame,
    // sampled every physics step) matches: |mean - expected| <= tolerance_pct % of
    // |expected|, or <= zero_* when the expected part is zero (both parts default
    // to zero)
    {"tcp_twist",
     "from_s, to_s, linear_mm_s: [0, 0, 0], angular_deg_s: [0, 0, 0], tolerance_pct: 2, "
     "zero_mm_s: 0.5, zero_deg_s: 0.1",
     &kTcpTwistMonitor},
    // the TCP never moves farther than max_mm (and turns more than max_deg, if
    // given) from where it was at from_s (from_s: 0, to_s optional)
    {"tcp_still", "from_s: 0, to_s, max_mm, max_deg", &kTcpStillMonitor},
    // the TCP path in the window is a circle: least-squares fit radius within
    // tolerance_mm of radius_mm, every sample within tolerance_mm of the fitted
    // circle and of the plane, and at least min_arc_deg swept
    {"tcp_circle", "from_s, to_s, plane: xy|xz|yz, radius_mm, tolerance_mm, min_arc_deg: 360",
     &kTcpCircleMonitor},
    // the joint's qpos moves that way by at least min_deg over the window, its mean
    // qvel matches expect_deg_s (if given, signed), every other joint moves less
    // than others_max_deg
    {"joint_jog",
     "joint, from_s, to_s, direction: positive|negative, min_deg: 1, expect_deg_s, "
     "tolerance_pct: 2, others_max_deg: 0.05",
     &kJointJogMonitor},
    // the body is at least lift_mm above its start height throughout the held
    // window, and ends at rest (< 1 mm/s) within rest_tolerance_mm of its start height
    {"pick_and_place", "body: box, lift_mm, held_from_s, held_to_s, rest_tolerance_mm: 2",
     &kPickAndPlaceMonitor},
    // the TCP speed after reacquisition never exceeds the highest speed before the
    // loss by more than tolerance_pct %
    {"softener_no_peak", "pre_from_s, pre_to_s, post_from_s, post_to_s, tolerance_pct: 1",
     &kSoftenerNoPeakMonitor},
    // the stack reports engaged == value in every control cycle of the window
    // (from_s: 0, to_s optional)
    {"engaged", "from_s: 0, to_s, value: false", &kEngagedMonitor},
    // the menus the stack shows, each change listed once, are exactly these
    // (teleop::MenuName)
    {"menu_sequence", "menus: [main, linear, ...]", &kMenuSequenceMonitor},
    // the twin's TCP while the chosen recording (1 = the first) was being taught and
    // while it was then played back, sample by sample: the RMS distance is at most
    // max_rms_mm, the recording lasts at least min_record_s and the playback covers
    // all of it
    {"teach_replay", "max_rms_mm: 1.0, min_record_s: 1.0, recording: 1", &kTeachReplayMonitor},
    // a playback ran to its end (not stopped) and lasted at least min_played_s
    {"teach_play_complete", "min_played_s: 1.0", &kTeachPlayCompleteMonitor},
    // no robot geom crosses a wall or enters an obstacle by more than
    // max_penetration_mm at any physics step (whole bodies: SafetyGroundTruth in
    // monitors_safety.h); `allow` pairs [robot geom, zone geom] are grasps (the pads
    // on the cube). Figures: the least clearance seen (mm, negative = inside), its
    // time, and which geom and zone had it (labels)
    {"zone_clearance", "max_penetration_mm: 1, allow: [[robot geom, zone geom], ...]",
     &kZoneClearanceMonitor},
    // no contact between two robot geoms
    {"no_self_contact", "", &kNoSelfContactMonitor},
    // the joint passes through angle_deg (if must_cross), never stays inside the
    // band longer than max_in_band_s, and does not end in it
    {"singularity_crossing", "joint, angle_deg, band_deg: 3, max_in_band_s: 0.5, must_cross: true",
     &kSingularityCrossingMonitor},
    // every joint's speed stays within factor x its URDF velocity limit
    {"joint_speed_max", "factor: 1.01, urdf: models/irb140.urdf", &kJointSpeedMaxMonitor},
    // the angular speed of the site's body (mj_objectVelocity) never exceeds
    // max_deg_s at any physics step
    {"angular_speed_max", "max_deg_s, site: tcp", &kAngularSpeedMaxMonitor},
    // every joint slower than max_radps throughout [from_s, until_s] (until_s: the
    // end of the run when left out)
    {"standstill", "from_s, until_s, max_radps: 1e-4", &kStandstillMonitor},
};

}  // namespace handjog::scenario
