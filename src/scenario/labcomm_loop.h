#pragma once
// A scenario's closed loop over a LabComm link: the controller's LinkBackend
// listens on a loopback port chosen by the OS, the robot side (ExtctrlTwin, what
// `handjog extctrl-sim` runs) connects to it in front of the scenario's twin, and
// every control cycle moves one command and one feedback sample across real TCP in
// lockstep on the simulated clock. Monitors keep judging the twin's MuJoCo ground
// truth; only the controller's view of the robot now comes over the wire.

#include <memory>
#include <string>

#include "backend/labcomm/extctrl_twin.h"
#include "backend/labcomm/link_backend.h"
#include "backend/sim/sim_backend.h"
#include "kinematics/robot_model.h"
#include "scenario/closed_loop.h"

namespace handjog::scenario {

// The controller's URDF kinematics as the legacy contract's TwistMap.
class KinematicsTwistMap final : public backend::TwistMap {
 public:
  explicit KinematicsTwistMap(const kinematics::RobotModel& robot) : robot_(robot) {}
  Vector6d Twist(const Vector6d& q, const Vector6d& qd) const noexcept override;

 private:
  const kinematics::RobotModel& robot_;
};

class LabcommLoop {
 public:
  // Opens both ends on 127.0.0.1 and connects them (bounded wait). `twin` must be
  // reset; `robot` and `twin` must outlive this. Throws std::runtime_error when
  // the loopback link cannot be made.
  LabcommLoop(backend::SimBackend& twin, const kinematics::RobotModel& robot,
              labcomm::Version version, backend::WireContract wire, double period_s);

  // The link for RunClosedLoop; valid while this object lives.
  LoopLink link();
  // Empty while every sample crossed; otherwise what broke.
  const std::string& error() const { return error_; }
  backend::LinkBackend& controller() { return *controller_; }
  backend::ExtctrlTwin& robot_side() { return *robot_side_; }

 private:
  void DeliverCommand();
  void DeliverState();

  KinematicsTwistMap twist_;
  std::unique_ptr<backend::LinkBackend> controller_;
  std::unique_ptr<backend::ExtctrlTwin> robot_side_;
  std::string error_;
};

}  // namespace handjog::scenario
