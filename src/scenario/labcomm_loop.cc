#include "scenario/labcomm_loop.h"

#include <stdexcept>

#include "kinematics/kinematics.h"

namespace handjog::scenario {
namespace {

// lockstep: the other end answers at once; this only bounds a broken link
constexpr double kLockstepTimeoutS = 5.0;

}  // namespace

Vector6d KinematicsTwistMap::Twist(const Vector6d& q, const Vector6d& qd) const noexcept {
  return kinematics::TcpJacobian(robot_, q) * qd;
}

LabcommLoop::LabcommLoop(backend::SimBackend& twin, const kinematics::RobotModel& robot,
                         labcomm::Version version, backend::WireContract wire, double period_s)
    : twist_(robot) {
  // the controller is the server, as the lab PC was; timeouts off: lockstep
  // blocks for each sample, so a wall-clock silence means nothing here
  backend::LinkOptions lo;
  lo.version = version;
  lo.wire = wire;
  lo.twist = &twist_;
  lo.timeout_s = 0.0;
  lo.type_bindings = version == labcomm::Version::k2014Pre;
  controller_ = std::make_unique<backend::LinkBackend>(backend::LinkEndpoint{true, "127.0.0.1", 0}, lo);
  backend::TwinOptions to;
  to.endpoint = backend::LinkEndpoint{false, "127.0.0.1", controller_->port()};
  to.version = version;
  to.wire = wire;
  to.period_s = period_s;
  to.timeout_s = 0.0;
  robot_side_ = std::make_unique<backend::ExtctrlTwin>(twin, to);
  for (int i = 0; i < 500; ++i) {
    robot_side_->Poll();
    if (controller_->WaitConnected(0.004) && robot_side_->state() == backend::LinkState::kConnected)
      return;
  }
  throw std::runtime_error("cannot connect the loopback LabComm link (port " +
                           std::to_string(controller_->port()) + ")");
}

void LabcommLoop::DeliverCommand() {
  if (!error_.empty()) return;
  if (!robot_side_->ReceiveCommand(kLockstepTimeoutS))
    error_ = std::string("the robot side received no command: ") + robot_side_->peer().reason();
}

void LabcommLoop::DeliverState() {
  if (!error_.empty()) return;
  robot_side_->SendState();
  if (!controller_->WaitState(kLockstepTimeoutS))
    error_ = std::string("the controller received no state: ") + controller_->reason();
}

LoopLink LabcommLoop::link() {
  LoopLink l;
  l.controller = controller_.get();
  l.deliver_command = [this] { DeliverCommand(); };
  l.deliver_state = [this] { DeliverState(); };
  return l;
}

}  // namespace handjog::scenario
