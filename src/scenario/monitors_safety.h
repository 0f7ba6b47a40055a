#pragma once
// Ground truth for the safety layer (issue 5), read from MuJoCo only: points of the
// robot against the virtual walls and the obstacles, contacts, joint ranges and
// speeds, singular bands, standstill. Used by the safety monitors of scenarios and
// by `handjog fuzz`.
//
// Expectation kinds (parameters, units in the names):
//   zone_clearance {max_penetration_mm: 1}   none of tcp, tool0, the two fingertips
//       (pad tip centres), the wrist centre (link_5) and the elbow (link_3) crosses a
//       vwall_* plane or enters an obstacle box geom by more than max_penetration_mm
//   no_self_contact {}   no contact between two robot geoms
//   singularity_crossing {joint, angle_deg, band_deg: 3, max_in_band_s: 0.5,
//       must_cross: true}   the joint passes through angle_deg (if must_cross), never
//       stays inside the band longer than max_in_band_s, and does not end in it
//   joint_speed_max {factor: 1.01, urdf: models/irb140.urdf}   every joint's speed
//       stays within factor x its URDF velocity limit
//   standstill {from_s, until_s (default: the end), max_radps: 1e-4}   every joint
//       slower than max_radps throughout [from_s, until_s]

#include <memory>
#include <string>
#include <vector>

#include "backend/sim/sim_backend.h"
#include "core/types.h"
#include "scenario/monitors.h"

namespace handjog::scenario {

// Ids and geometry of everything the safety ground truth looks at.
class SafetyGroundTruth {
 public:
  explicit SafetyGroundTruth(const backend::SimBackend& sim);

  struct Sample {
    double zone_penetration = 0.0;   // m, deepest point beyond a wall or into a box
    std::string zone_detail;         // which point and zone (only when > 0)
    double joint_excess = 0.0;       // rad, worst joint outside its MJCF range
    Vector6d joint_speed = Vector6d::Zero();  // |qvel| rad/s
    int obstacle_contacts = 0;       // robot geom touching a non-robot geom
    int self_contacts = 0;           // robot geom touching another robot geom
    std::string contact_detail;
    bool finite = true;              // qpos and qvel finite
  };
  // Measures the current state (the caller steps the physics). Names are only
  // filled when `names` is true.
  void Measure(const backend::SimBackend& sim, Sample* out, bool names) const;

  struct Point {
    std::string name;
    int site = -1, body = -1, geom = -1;  // one of them
  };
  const std::vector<Point>& points() const { return points_; }

 private:
  Vector3d PointPos(const mjData* d, const Point& p) const;

  std::vector<Point> points_;
  struct Plane {
    std::string name;
    Vector3d point, normal;
  };
  std::vector<Plane> planes_;
  std::vector<int> obstacle_boxes_;   // non-robot box geoms that collide
  std::array<int, kNumJoints> qpos_{}, dof_{};
  std::array<double, kNumJoints> lower_{}, upper_{};
};

// The monitors of the kinds above (rows of kKinds in monitors.cc).
void ValidateZoneClearance(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeZoneClearance(const ExpectationSpec& e, const MonitorContext& c);
void ValidateNoSelfContact(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeNoSelfContact(const ExpectationSpec& e, const MonitorContext& c);
void ValidateSingularityCrossing(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeSingularityCrossing(const ExpectationSpec& e, const MonitorContext& c);
void ValidateJointSpeedMax(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeJointSpeedMax(const ExpectationSpec& e, const MonitorContext& c);
void ValidateStandstill(const ExpectationSpec& e, const std::string& file);
std::unique_ptr<Monitor> MakeStandstill(const ExpectationSpec& e, const MonitorContext& c);

}  // namespace handjog::scenario
