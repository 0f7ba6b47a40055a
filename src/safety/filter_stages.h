#pragma once
// The SafetyFilter's stages (safety_filter.h), Pinocchio's Model/Data split: an
// immutable FilterModel built at configure time, a FilterState carried from cycle to
// cycle, and a FilterScratch that one cycle fills and the next overwrites. Each stage
// is a free function of them, so tests call any stage alone with exact numbers;
// SafetyFilter::Filter is their sequence. All stages are noexcept and allocation-free.

#include <array>
#include <cstdint>
#include <vector>

#include "core/motion.h"
#include "core/status.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "safety/geometry.h"
#include "safety/limits.h"
#include "safety/safety_config.h"

namespace handjog::safety {

// Bounds of the pair lists a full constraint build records (FilterScratch::Cull).
inline constexpr std::size_t kMaxSelfRuns = (kNumJoints + 1) * kNumJoints / 2;  // pairs of links
inline constexpr std::size_t kMaxSelfPairs = kMaxShapes * (kMaxShapes - 1) / 2;

// What never changes after configure: the arm, the rules, and what follows from them.
struct FilterModel {
  kinematics::RobotModel robot;
  SafetyConfig config;
  double period_s = 0.004;                // s, the control period
  Vector6d joint_speed_limit = Vector6d::Zero();  // rad/s, URDF limit x joint_speed_scale
  double linear_cap = 0.0;     // m/s: the TCP and flange speed the filter commands at most
  double angular_cap = 0.0;    // rad/s: the tool's rotation it commands at most
  std::array<bool, kMaxShapes> shape_tool{};      // shape k rigid with the tool
  std::vector<std::array<int, 2>> self_pairs;     // shapes on links >= 2 apart
  // self_pairs in runs of one pair of links each (the order of the shapes kept
  // within a run): [first, end) and the two links, so a pair of links out of reach
  // skips its run at once
  struct SelfRun {
    int first = 0, end = 0, link_a = 0, link_b = 0;
  };
  std::vector<SelfRun> self_runs;
  // per link (index link + 1, 0: the base) a sphere holding its shapes, link frame
  // (zeroed by MakeFilterModel: `{}` leaves an Eigen vector uninitialised)
  std::array<Vector3d, kNumJoints + 1> link_centre;
  std::array<double, kNumJoints + 1> link_radius{};
  // per link (index link + 1) and joint i before it, a bound at every pose on the
  // distance from joint i's axis of any point in the link's sphere: the chain's
  // offsets from joint i's origin to the link's, and the sphere's reach from there.
  // sum_i |dq_i| lever[l][i] bounds how far any point of the link moves for a
  // change dq of the joints.
  std::array<std::array<double, kNumJoints>, kNumJoints + 1> lever{};
  std::size_t constraint_capacity = 0;    // every pair's constraint and tie points
};

// Builds the model. Throws InputError naming the safety config's origin and the key
// (or the stack setting) that is wrong. Not real-time.
FilterModel MakeFilterModel(const kinematics::RobotModel& robot, const SafetyConfig& config,
                            double period_s);

// What one cycle hands the next.
struct FilterState {
  Vector6d q_ref = Vector6d::Zero();     // rad, the reference the filter integrates
  Vector6d qd_prev = Vector6d::Zero();   // rad/s, the last cycle's commanded velocity
  double gripper_ref = 0.0;              // 0 open .. 1 closed
  std::array<bool, kMaxZones> holding{};  // per keep-out box (graspable ones only)
  std::array<int, kNumJoints> cross_dir{};   // direction of a crossing under way (0: none)
  std::array<bool, kNumJoints> blocked{};    // turnaround: the band acts as a limit
  std::array<int, kNumJoints> last_exit_dir{};
  std::array<long, kNumJoints> last_exit_cycle{};
  long cycle = 0;
};

// The zone and self-collision constraints of one cycle, sized once.
struct Constraints {
  std::vector<JointConstraint> c;
  std::vector<char> self;             // between two shapes of the robot
  std::vector<char> tool;             // of a shape rigid with the tool
  std::vector<Vector3d> normal;       // the zone normal (unit)
  int n = 0;
  void Reserve(std::size_t capacity);
  // Appends one; the capacity is an invariant (checked, aborts when broken).
  void Add(const Vector6d& g, double allowed, bool is_self, bool is_tool,
           const Vector3d& n_unit) noexcept;
};

// What one cycle computes and its stages share.
struct FilterScratch {
  kinematics::ChainFrames frames{};      // of the reference q_ref
  Matrix6d jac = Matrix6d::Zero();       // the TCP Jacobian there
  kinematics::JointScrews screws{};      // the joint axes there, for the constraints
  std::array<PlacedShape, kMaxShapes> placed{};
  // per wall, its normal's gradient rows for the link wall_rows_link[w] (-2: none
  // yet this build): the shapes of one link share them
  std::array<kinematics::PlaneGradient, kMaxZones> wall_rows{};
  std::array<int, kMaxZones> wall_rows_link{};
  Constraints constraints;
  double zone_clearance = 0.0;           // m, least shape-zone clearance seen
  double self_clearance = 0.0;           // m, least shape-shape clearance seen
  double lambda = 0.0;                   // the DLS damping of the last twist cycle
  // J J^T + lambda^2 I factored for the last twist cycle's Jacobian: a cycle that
  // keeps its build keeps it, and the translation columns solve with it too
  kinematics::DampedSolver dls;
  // what PrepareCycle last built the frames, the Jacobian and the constraints from
  // (everything of the state they depend on); `prepared` false: nothing to reuse
  struct Key {
    Vector6d q_ref = Vector6d::Zero();
    Vector6d qd_prev = Vector6d::Zero();
    bool open = false;
    std::array<bool, kMaxZones> holding{};
    bool operator==(const Key& o) const noexcept {
      return q_ref == o.q_ref && qd_prev == o.qd_prev && open == o.open && holding == o.holding;
    }
  };
  Key prepared_for;
  bool prepared = false;
  // What the last full build (BuildConstraints) found, for UpdateConstraints: the
  // pairs it saw within reach plus a skin (kCullSkin) stay "awake" and are built
  // every cycle; the others are asleep, each farther than its reach plus the skin,
  // until the arm's motion since (a bound from the joints' change, FilterModel::
  // lever) and the growth of the reach together exceed the skin. A Verlet list.
  struct Cull {
    bool valid = false;
    Vector6d q_ref = Vector6d::Zero();        // the reference it was made at
    bool open = false;                        // the grip rules it applied
    std::array<bool, kMaxZones> holding{};
    std::array<double, kNumJoints + 1> zone_far{};   // per link, its zone reach then
    std::array<double, kMaxSelfRuns> self_far{};     // per self run, its reach then
    std::array<std::uint32_t, kMaxShapes> zone_awake{};   // per shape: bit z, zone z awake
    std::array<bool, kMaxShapes> place{};                 // shape k has an awake pair
    std::array<bool, kMaxSelfRuns> run_awake{};
    std::array<bool, kMaxSelfPairs> self_awake{};
    // least clearance bound of the asleep pairs, per link (zones) and per run (self)
    std::array<double, kNumJoints + 1> zone_floor{};
    std::array<double, kMaxSelfRuns> run_floor{};
  };
  Cull cull;
};

// A fresh state at the measured robot state (the reference clamped into the joint
// ranges, nothing under way), its holding worked out, and the scratch at that pose.
void ResetState(const FilterModel& m, const RobotState& robot, FilterState* s,
                FilterScratch* x) noexcept;

// --- stages, in the order SafetyFilter::Filter runs them -------------------------

// Frames, the TCP Jacobian and the constraints at the reference. A state that is
// the last prepared one again in all they depend on (the reference and last
// velocity bitwise, the gripper's open flag and what it holds: a robot at rest, a
// hold) keeps what x has: the same inputs give the same values. Otherwise the
// constraints come from UpdateConstraints (the last full build's awake pairs). (So
// x must hold what PrepareCycle or ResetState left in it: clear x->prepared after
// editing it, and the next cycle builds everything afresh.)
void PrepareCycle(const FilterModel& m, const FilterState& s, FilterScratch* x) noexcept;

// The zone and self-collision constraints at the reference (frames in x): every
// shape against every wall and keep-out box (grip rules applied), and the shapes of
// links at least two apart, each at the closest point (and the points tied with it)
// through that point's Jacobian. Pairs whose constraint could not bind this cycle
// (farther apart than the ramp allows for the link's speed bound) are left out and
// count in the clearances with their bounding spheres' distance, or the exact one
// where the spheres could not tell. A zone pair with the same closest point and
// normal as one already constrained for the shape, and no less room (a finger over
// the table box, under the table guard plane), adds nothing and is left out too.
// It also records the cull for UpdateConstraints (x->cull).
void BuildConstraints(const FilterModel& m, const FilterState& s, FilterScratch* x) noexcept;

// The same constraints as BuildConstraints, bitwise, from the pairs the last full
// build left awake (x->cull), when the arm's motion since and the growth of each
// link's reach cannot have brought an asleep pair within reach; otherwise (or with
// no valid cull, or the grip rules changed) a full build. Only the shapes of awake
// pairs are placed (x->placed holds the others' last placement). The clearances of
// asleep pairs are their bounds at the full build less the motion since: still lower
// bounds, weaker than a full build's, and only above every reach (so a clearance at
// or below the stop distance is the full build's exactly).
void UpdateConstraints(const FilterModel& m, const FilterState& s, FilterScratch* x) noexcept;

// DLS damping for the smallest singular value sigma: 0 at or above
// singularity_sigma, then singularity_lambda sqrt(1 - (sigma / sigma0)^2).
double Damping(const SafetyConfig& c, double sigma) noexcept;

// The Cartesian caps on a requested twist (direction kept) and the TCP walls with
// the one-cycle prediction: motion along a wall stays free.
Vector6d CapTwist(const FilterModel& m, const FilterScratch& x, const Vector6d& twist,
                  StepStatus* status) noexcept;

// The singularity crosser: a joint inside its singular band keeps at least its
// crossing speed until out; a motion that turns at the band stops short of it; the
// other joints keep the twist as well as they can.
void CrossSingularities(const FilterModel& m, FilterState* s, const Matrix6d& jac,
                        const Vector6d& twist, double lambda, Vector6d* qd,
                        StepStatus* status) noexcept;

// The zone and self-collision constraints met by projection, so that sliding stays
// free: a shape rigid with the tool gives up its approach by a TCP translation along
// the zone normal (tool orientation and tangential motion kept), any other by the
// least change of qd.
void ProjectZones(const FilterModel& m, const FilterState& s, const FilterScratch& x,
                  double lambda, Vector6d* qd, StepStatus* status) noexcept;

// One common factor bringing every joint under its speed limit.
void LimitJointSpeeds(const FilterModel& m, Vector6d* qd, StepStatus* status) noexcept;

// Per joint, only the approach toward a position limit, ramped across the margin and
// never faster than the joint can brake at the acceleration bound before the stop.
void LimitJointPositions(const FilterModel& m, const FilterState& s, Vector6d* qd,
                         StepStatus* status) noexcept;

// The change of joint velocity bounded by joint_accel (one common factor).
void LimitJointAcceleration(const FilterModel& m, const FilterState& s, Vector6d* qd,
                            StepStatus* status) noexcept;

// What the joint motion really does: the TCP and flange speeds and the tool's
// rotation approach their caps (halving the headroom left by the last cycle), and
// the TCP walls, the zones and self-collision hold by one common factor.
void RecheckCartesian(const FilterModel& m, const FilterState& s, const FilterScratch& x,
                      Vector6d* qd, StepStatus* status) noexcept;

// A hold's controlled stop along the path at stop_accel (one common factor), the
// limits, caps and zones still applied.
void ControlledStop(const FilterModel& m, const FilterState& s, const FilterScratch& x,
                    Vector6d* qd, StepStatus* status) noexcept;

// Integrates qd to the position reference, never leaving the stop band of a limit,
// and writes the command (it starts at this cycle's reference). qd becomes what the
// reference really does.
void Integrate(const FilterModel& m, FilterState* s, Vector6d* qd,
               JointCommand* command) noexcept;

// The gripper reference: grab closes, release opens; on a change, which graspable
// objects it now holds.
void UpdateGripper(const FilterModel& m, const MotionRequest& request, const FilterScratch& x,
                   FilterState* s) noexcept;

// Which graspable objects a gripper in the state's gripper_ref holds at `frames`.
void UpdateHolding(const FilterModel& m, const kinematics::ChainFrames& frames,
                   FilterState* s) noexcept;

}  // namespace handjog::safety
