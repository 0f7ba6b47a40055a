#pragma once
// Ground truth for the safety layer (issues 5 and 14), read from MuJoCo only: the
// whole robot body against the virtual walls and the obstacles. Never the
// controller's shapes or the safety config's geometry. Used by the zone_clearance
// monitor (expectation_kinds.h), by the start-state check, by the recorder's wall
// series and by `handjog fuzz`.
//
// What "the robot" and "a zone" are, from the MJCF alone:
//   robot geoms   every collision geom of the robot (SimBackend::IsRobotGeom,
//                 contype or conaffinity non-zero), exactly (geom_distance.h),
//                 except the geoms that cannot move in the cell: those of a body
//                 welded to the world (base_link) and those whose every joint up
//                 the chain is a hinge about the geom's own symmetry axis through
//                 its centre (link_1's column, coaxial with joint_1, reaches below
//                 the table guard z = 0.22 by design). They are where the robot
//                 stands, not a motion; link_1_shoulder is off the axis and judged.
//   zones         every virtual wall (CellGroundTruth: vwall_<name>) as an infinite
//                 plane, and every collidable geom that is not the robot's (table,
//                 cabinet, the cube, back_wall, floor): boxes as boxes, plane geoms
//                 as the half-space below their local z.

#include <memory>
#include <string>
#include <vector>

#include "backend/sim/sim_backend.h"
#include "core/types.h"
#include "scenario/cell_ground_truth.h"
#include "scenario/geom_distance.h"
#include "scenario/monitors.h"

namespace handjog::scenario {

// The robot's geoms and the cell's zones, resolved from the model once; distances
// measured from mjData at every call.
class SafetyGroundTruth {
 public:
  // Throws InputError naming `file` when a robot geom or a zone has a type the
  // distances do not cover (robot: sphere, capsule, cylinder, box; zone: box, plane).
  explicit SafetyGroundTruth(const backend::SimBackend& sim, const std::string& file = "");

  struct Zone {
    std::string name;     // wall: "table" (of vwall_table); obstacle: its geom name
    int geom = -1;        // MuJoCo geom id
    bool wall = false;
    bool moves = false;   // on a body not welded to the world (the cube)
    GeomShape shape;      // where it was at construction (walls, furniture: always)
  };

  // The least signed distance (m) between a judged robot geom and a zone.
  struct Clearance {
    double distance = 0.0;
    int geom = -1;   // MuJoCo geom id of the robot geom (-1: no pair below the bound)
    int zone = -1;   // index into zones()
    Vector3d point = Vector3d::Zero();  // world, on the robot geom
  };
  // The nearest robot geom / zone pair closer than `below` (distance = below and
  // geom = -1 when none is). Pairs are culled by bounding spheres, so a small bound
  // makes the call cheap. `skip`, if given, has judged().size() x zones().size()
  // entries (row per judged geom): non-zero skips the pair. Real-time safe; one
  // thread at a time per object (it keeps the moving zones' poses as scratch).
  Clearance Nearest(const mjData* d, double below, const char* skip = nullptr) const;

  // For each wall (zones()[0 .. num_walls()), the signed distance of the nearest
  // judged robot geom (m) and that geom's index in judged(). Real-time safe.
  void WallClearances(const mjData* d, double* distance, int* geom) const;

  // The shape of geom g now (robot geoms and zones).
  GeomShape ShapeOf(const mjData* d, int g) const;

  // The joints and walls it was built on.
  const CellGroundTruth& cell() const { return cell_; }
  const std::vector<int>& judged() const { return judged_; }      // robot geom ids
  const std::vector<int>& fixed() const { return fixed_; }        // exempt robot geoms
  const std::vector<Zone>& zones() const { return zones_; }       // walls first
  int num_walls() const { return num_walls_; }
  const std::string& GeomName(int g) const { return names_[g]; }
  // index of geom g in judged() or zones(), -1 if it is not one
  int JudgedIndex(int g) const;
  int ZoneIndex(int g) const;

  // True for a robot geom that cannot move relative to the cell (see above).
  static bool FixedInCell(const mjModel* m, const mjData* d, int g);

 private:
  const mjModel* model_ = nullptr;
  CellGroundTruth cell_;
  std::vector<std::string> names_;   // every geom's name (or "geom N")
  std::vector<int> judged_, fixed_;
  std::vector<double> rbound_;       // per judged geom, m
  std::vector<Zone> zones_;
  mutable std::vector<GeomShape> zone_now_;  // scratch: each zone where it is now
  int num_walls_ = 0;
};

// Refuses a start state that is already unsafe, before anything moves, checking in
// this order: a joint of joint_1..joint_6 outside its MJCF range (or not finite);
// a judged robot geom inside or touching an obstacle (the deepest, exact); a MuJoCo
// contact (dist <= 0) between a robot geom that can move and a cell geom; a judged
// robot geom beyond a wall (the deepest). Throws InputError naming `file` (may be
// empty) with one line, e.g. "start_pose_deg: joint 2 at 115.0 deg is outside its
// range [-90.0, 110.0] by 5.0 deg", "start pose: link_3 touches table (1.2 mm
// deep)", "start pose: link_2 is 14.0 mm beyond wall table". No exception for a
// gripper closed on the cube: Reset puts closed fingers at opening 0, inside it. `pose_key` names the pose in
// the joint message (the scenario's start_pose_deg, the command line's --from-deg).
// Call after SimBackend::Reset (it reads the forward-computed state).
void CheckStartState(const backend::SimBackend& sim, const std::string& file,
                     const std::string& pose_key = "start_pose_deg");

}  // namespace handjog::scenario
