#pragma once
// SafetyFilter: every limit between a MotionRequest and the JointCommand sent to the
// robot, as a chain of small stages (each pure, each raising its status code):
//   input check -> softener -> Cartesian speed cap -> walls (TCP, with one-cycle
//   prediction) -> damped least squares IK (damping grows near a singularity) ->
//   singularity crossing (joints 3 and 5 never rest in their singular band) ->
//   zones (every shape of the robot's safety geometry vs every wall and keep-out
//   box, geometry.h) and self-collision (the same shapes, on links at least two
//   apart), each acting at the closest point through that point's Jacobian, so that
//   sliding stays free: a shape rigid with the tool gives up its approach by a TCP
//   translation along the zone normal (tool orientation and tangential motion
//   kept), any other by the least change of the joint velocity -> joint position
//   limits -> common joint speed scale -> acceleration bound -> final re-check of
//   the Cartesian caps (TCP and flange speed, tool angular speed; approached, never
//   stepped onto), walls, zones and self-collision by one common factor (safety
//   wins over smoothness) -> integration to a position reference.
// Frames and the TCP Jacobian are computed once per cycle and shared by the stages.
// Each stage is a function of the filter's model, state and scratch
// (filter_stages.h); this class holds the three and runs the stages in order.
// The filter always produces a command: a hold (no motion requested, invalid input)
// is a controlled stop along the path at the stop deceleration.
// Configure may allocate and throw; Filter is noexcept and allocation-free.

#include "core/motion.h"
#include "core/status.h"
#include "kinematics/robot_model.h"
#include "safety/filter_stages.h"
#include "safety/safety_config.h"

namespace handjog::safety {

class SafetyFilter {
 public:
  // The model and config are copied. `period_s` is the control period. Throws
  // InputError naming the config's origin and the key that is wrong.
  void Configure(const kinematics::RobotModel& model, const SafetyConfig& config,
                 double period_s);

  // Starts integrating from the measured state (call before the first Filter and
  // whenever the reference must be re-synchronised, e.g. on engage).
  void Reset(const RobotState& state) noexcept;

  // One cycle. `softener` in [0, 1] scales the request (tracking ramp-in).
  // Writes the command for this cycle and raises status codes into *status.
  void Filter(const MotionRequest& request, double softener, TimeNs now,
              JointCommand* command, StepStatus* status) noexcept;

  const FilterModel& filter_model() const { return model_; }
  const FilterState& state() const { return state_; }
  const FilterScratch& scratch() const { return scratch_; }
  const SafetyConfig& config() const { return model_.config; }
  const kinematics::RobotModel& model() const { return model_.robot; }
  // The reference the filter integrates (rad).
  const Vector6d& reference() const { return state_.q_ref; }
  // The TCP position of the reference (m, base frame), from the last cycle.
  Vector3d tcp_position() const { return scratch_.frames.tcp.translation(); }
  bool configured() const { return configured_; }
  // Smallest clearance (m) of the last cycle between the robot's shapes and the
  // walls/boxes, and between shapes of links at least two apart (+inf when there are
  // none). Pairs too far apart for their constraint to bind this cycle count with
  // their bounding spheres' distance (or the exact one where that was needed to
  // tell), a lower bound of their clearance; pairs a cycle left asleep
  // (UpdateConstraints) with that bound at the last full build less the motion
  // since, a weaker one. Exact wherever a constraint could bind.
  double zone_clearance() const { return scratch_.zone_clearance; }
  double self_clearance() const { return scratch_.self_clearance; }
  // Whether the gripper holds the object of graspable box b (config order): it
  // closed with an inner finger shape (grip: between) overlapping the box, and has
  // not opened.
  bool holding(int b) const { return state_.holding[static_cast<std::size_t>(b)]; }
  // The DLS damping used in the last twist cycle.
  double last_lambda() const { return scratch_.lambda; }
  // The zone and self-collision constraints of the last cycle.
  const JointConstraint* constraints() const { return scratch_.constraints.c.data(); }
  int num_constraints() const { return scratch_.constraints.n; }
  // Whether shape k (config order) is rigid with the tool, so that its zone
  // constraints are met by a TCP translation rather than a joint-space projection.
  bool shape_rigid_with_tool(int k) const { return model_.shape_tool[static_cast<std::size_t>(k)]; }
  // Shape k placed at the last cycle's reference (base frame). (Placed here: a cycle
  // places only the shapes of the pairs its build keeps awake.)
  PlacedShape placed(int k) const {
    const Shape& s = model_.config.shapes[static_cast<std::size_t>(k)];
    PlacedShape p;
    PlaceShape(s, LinkFrame(scratch_.frames, s.link), &p);
    return p;
  }
  // Damping for the smallest singular value sigma (filter_stages.h Damping).
  double Damping(double sigma) const noexcept { return safety::Damping(model_.config, sigma); }

 private:
  FilterModel model_;
  FilterState state_;
  FilterScratch scratch_;
  bool configured_ = false;
};

}  // namespace handjog::safety
