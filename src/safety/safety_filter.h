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
// The filter always produces a command: a hold (no motion requested, invalid input)
// is a controlled stop along the path at the stop deceleration.
// Configure may allocate and throw; Filter is noexcept and allocation-free.

#include <array>
#include <vector>

#include "core/motion.h"
#include "core/status.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "safety/limits.h"
#include "safety/safety_config.h"

namespace handjog::safety {

class SafetyFilter {
 public:
  // The model and config are copied. `period_s` is the control period.
  void Configure(const kinematics::RobotModel& model, const SafetyConfig& config,
                 double period_s);

  // Starts integrating from the measured state (call before the first Filter and
  // whenever the reference must be re-synchronised, e.g. on engage).
  void Reset(const RobotState& state) noexcept;

  // One cycle. `softener` in [0, 1] scales the request (tracking ramp-in).
  // Writes the command for this cycle and raises status codes into *status.
  void Filter(const MotionRequest& request, double softener, TimeNs now,
              JointCommand* command, StepStatus* status) noexcept;

  const SafetyConfig& config() const { return config_; }
  const kinematics::RobotModel& model() const { return model_; }
  // The reference the filter integrates (rad).
  const Vector6d& reference() const { return q_ref_; }
  // The TCP position of the reference (m, base frame), from the last cycle.
  Vector3d tcp_position() const { return frames_.tcp.translation(); }
  bool configured() const { return configured_; }
  // Smallest clearance (m) of the last cycle between the robot's shapes and the
  // walls/boxes, and between shapes of links at least two apart (+inf when there are
  // none). Pairs too far apart for their constraint to bind this cycle count with
  // their bounding spheres' distance, a lower bound of their clearance.
  double zone_clearance() const { return zone_clearance_; }
  double self_clearance() const { return self_clearance_; }
  // Whether the gripper holds the object of graspable box b (config order): it
  // closed with an inner finger shape (grip: between) overlapping the box, and has
  // not opened.
  bool holding(int b) const { return holding_[static_cast<std::size_t>(b)]; }
  // The DLS damping used in the last twist cycle.
  double last_lambda() const { return last_lambda_; }

  // The pieces of the chain, public so that tests can check each stage alone.
  // Damping for the smallest singular value sigma: 0 above singularity_sigma, then
  // lambda_max * sqrt(1 - (sigma / sigma0)^2).
  double Damping(double sigma) const noexcept;
  // Builds the zone and self-collision constraints at the current reference;
  // returns how many.
  int BuildConstraints() noexcept;
  const JointConstraint* constraints() const { return constraints_.data(); }
  int num_constraints() const { return num_constraints_; }
  // Whether shape k (config order) is rigid with the tool, so that its zone
  // constraints are met by a TCP translation rather than a joint-space projection.
  bool shape_rigid_with_tool(int k) const { return shape_tool_[static_cast<std::size_t>(k)]; }
  // Shape k placed at the last cycle's reference (base frame).
  const PlacedShape& placed(int k) const { return placed_[static_cast<std::size_t>(k)]; }
 private:
  // Joint-space stages shared by twist and joint requests.
  void LimitJoints(Vector6d* qd, StepStatus* status) const noexcept;
  // `jac` is the TCP Jacobian of this cycle's reference (shared with the DLS stage).
  void RecheckCartesian(const Matrix6d& jac, Vector6d* qd, StepStatus* status) const noexcept;
  void Cross(const Matrix6d& jac, const Vector6d& twist, double lambda, Vector6d* qd,
             StepStatus* status) noexcept;
  // On a change of the gripper reference: which graspable objects it now holds.
  void UpdateHolding() noexcept;
  void AddConstraint(const Vector6d& g, double allowed, bool self, bool tool,
                     const Vector3d& normal) noexcept;
  // The zone constraint of shape k at point p (base frame) along the zone normal.
  void AddZoneConstraint(int k, const Vector3d& p, const Vector3d& normal, double distance) noexcept;
  // Joint velocities of unit TCP translations along base x, y, z with the tool's
  // orientation kept (damped least squares; joints crossing a singular band held).
  Eigen::Matrix<double, 6, 3> TranslationColumns(const Matrix6d& jac, double lambda) const noexcept;
  // The change of qd that removes one unit (m/s) of constraint i's approach.
  Vector6d CorrectionDirection(const Eigen::Matrix<double, 6, 3>& shift, int i) const noexcept;

  kinematics::RobotModel model_;
  SafetyConfig config_;
  double period_s_ = 0.004;
  Vector6d joint_speed_limit_ = Vector6d::Zero();
  double linear_cap_ = 0.0;    // m/s: the TCP and flange speed the filter commands at most
  double angular_cap_ = 0.0;   // rad/s: the tool's rotation it commands at most
  Vector6d q_ref_ = Vector6d::Zero();
  Vector6d qd_prev_ = Vector6d::Zero();   // the last cycle's commanded velocity
  double gripper_ref_ = 0.0;
  std::array<bool, kMaxZones> holding_{};   // per keep-out box (graspable ones only)
  kinematics::ChainFrames frames_{};
  bool configured_ = false;
  // the constraints of one cycle, sized at Configure for every pair and tie point
  std::vector<JointConstraint> constraints_;
  std::vector<char> constraint_self_;
  std::vector<char> constraint_tool_;        // a shape rigid with the tool
  std::vector<Vector3d> constraint_normal_;  // the zone normal (unit)
  std::array<bool, kMaxShapes> shape_tool_{};              // per shape, from Configure
  std::array<PlacedShape, kMaxShapes> placed_{};           // per shape, this cycle
  std::vector<std::array<int, 2>> self_pairs_;             // shapes on links >= 2 apart
  // per link (index link + 1, 0: the base) a sphere holding its shapes, link frame
  std::array<Vector3d, kNumJoints + 1> link_centre_{};
  std::array<double, kNumJoints + 1> link_radius_{};
  int num_constraints_ = 0;
  std::array<int, kNumJoints> cross_dir_{};   // direction of a crossing under way (0: none)
  std::array<bool, kNumJoints> blocked_{};    // turnaround: the band acts as a limit
  std::array<int, kNumJoints> last_exit_dir_{};
  std::array<long, kNumJoints> last_exit_cycle_{};
  long cycle_ = 0;
  double zone_clearance_ = 0.0;
  double self_clearance_ = 0.0;
  double last_lambda_ = 0.0;
};

}  // namespace handjog::safety
