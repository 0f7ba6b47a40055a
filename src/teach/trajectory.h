#pragma once
// Trajectory operations on actions: the safe joint-space approach (and the blends
// of built actions), time scaling, composition from a build SPEC, validation
// against the robot's limits and the cell's safety config, and segmentation at
// motion pauses and gripper events. Configure-time code: allocates, may throw.

#include <functional>
#include <string>
#include <vector>

#include "kinematics/robot_model.h"
#include "safety/safety_config.h"
#include "teach/action.h"

namespace handjog::teach {

// Speed limits every planned motion (approach, blend) keeps: a fraction of the
// safety config's joint speed (URDF limit x joint_speed_scale), of its joint
// acceleration and of its Cartesian TCP speed cap.
struct MotionLimits {
  Vector6d joint_speed = Vector6d::Zero();  // rad/s
  double joint_accel = 0.0;                  // rad/s^2
  double tcp_speed = 0.0;                    // m/s
};
MotionLimits PlanningLimits(const kinematics::RobotModel& model,
                            const safety::SafetyConfig& safety, double fraction = 0.5);

// A smooth (quintic, zero velocity and acceleration at both ends) joint
// interpolation from q0 to q1, sampled every period_s, holding `gripper`. Its
// duration is the least multiple of the period for which every joint speed, joint
// acceleration and the TCP speed (by FK of the samples) stays within `limits`.
// Includes both end points; a single sample when q0 == q1. Throws InputError for a
// pose that is not finite or a blend longer than the cap of one action (action.h).
std::vector<ActionSample> JointBlend(const kinematics::RobotModel& model, const Vector6d& q0,
                                     const Vector6d& q1, double gripper,
                                     const MotionLimits& limits, double period_s);

// The action replayed `scale` times faster (0.5: half speed), resampled at its own
// period (linear interpolation of q, gripper held from the earlier sample, qd
// rebuilt from the resampled positions). Throws InputError unless 0 < scale <= 4.
Action TimeScaled(const Action& action, double scale);

// One item of a build SPEC: an action repeated `repeats` times, or a rest.
struct BuildItem {
  std::string name;        // empty for a rest
  int repeats = 1;         // 1..1000
  double rest_s = 0.0;     // a rest's duration (s), 0 < rest_s <= kMaxActionSeconds
};
// SPEC: comma-separated items, NAME or NAME*N (repeat) or rest:SECONDS, e.g.
// "pick,wave*3,rest:1.5,place". Throws InputError("build spec \"...\": item K ...").
std::vector<BuildItem> ParseBuildSpec(const std::string& spec);

// Composes the items in order: each action's samples as recorded, a JointBlend
// from the end of one piece to the start of the next (also between repeats), a rest
// holds the pose (zero velocity). `load` returns the named action (throws when
// missing). Every action must share `period_s`. The result's name/created/... are
// left for the caller. Throws InputError as soon as the result grows over the cap of
// one action (action.h), before the rest of it is composed.
Action Compose(const std::vector<BuildItem>& items,
               const std::function<Action(const std::string&)>& load,
               const kinematics::RobotModel& model, const MotionLimits& limits,
               double period_s);

// Checks every sample: joint position limits (inside the safety stop band), joint
// speeds (from qd and from the positions' differences) against the URDF limit x
// joint_speed_scale, the TCP speed against the Cartesian cap, and by FK the TCP and
// every shape of the robot's safety geometry against each wall and keep-out box
// (the grip rules applied) and against each other (links at least two apart).
// Returns one line per kind
// of violation found (empty: valid), each naming the first sample and time.
// kMotion checks only the samples' own motion (joint positions, joint and TCP
// speeds, gripper): what `play` refuses before it starts, since no robot can follow
// such a file, while the walls, keep-out boxes and self-contact are what the
// playback's safety filter holds and the twin's ground truth judges.
enum class Validation { kFull, kMotion };
std::vector<std::string> ValidateAction(const Action& action, const kinematics::RobotModel& model,
                                        const safety::SafetyConfig& safety,
                                        Validation scope = Validation::kFull);

struct SegmentParams {
  // rad/s: a pause is when every joint is slower than this, narrowed to where they
  // are slower than a tenth of it, for longer than min_pause_s
  double pause_speed = 0.02;
  double min_pause_s = 0.30;
  double gripper_step = 0.5;   // a gripper event: the gripper crosses this level
  double min_segment_s = 0.2;  // shorter pieces merge into their neighbour
};

// A segmentation: the cut times and the pieces [begin, end] (sample indices,
// inclusive; consecutive pieces share their boundary sample).
struct Segmentation {
  std::vector<double> boundaries_s;
  struct Piece {
    std::size_t begin = 0, end = 0;
    std::string reason;        // what ends it: "pause", "gripper", "end"
  };
  std::vector<Piece> pieces;
};

// Splits at motion pauses and gripper events. A pause in which the gripper changes
// becomes a piece of its own (grasp/release), cut at the pause's start and end; a
// plain pause is cut at its middle; a gripper change while moving is cut where it
// happens. Pauses at the very start or end do not cut.
Segmentation Segment(const Action& action, const SegmentParams& params = {});
// The piece as an action of its own (t from 0), name NAME_segK (K from 1).
Action PieceOf(const Action& action, const Segmentation::Piece& piece, int k);

}  // namespace handjog::teach
