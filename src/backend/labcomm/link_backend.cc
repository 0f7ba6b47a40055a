#include "backend/labcomm/link_backend.h"

#include <cmath>

#include "core/errors.h"

namespace handjog::backend {

const char* WireContractName(WireContract w) {
  return w == WireContract::kLegacy ? "legacy" : "joint";
}

WireContract ParseWireContract(const std::string& name, const std::string& what) {
  if (name == "legacy") return WireContract::kLegacy;
  if (name == "joint") return WireContract::kJoint;
  throw InputError(what + ": '" + name + "' is not a wire contract (legacy or joint)");
}

labcomm::Version ParseLabcommVersion(const std::string& name, const std::string& what) {
  if (const auto v = labcomm::ParseVersionName(name)) return *v;
  throw InputError(what + ": '" + name + "' is not a LabComm version (2014, 2014-pre, 2013 or 2006)");
}

PeerConfig LinkBackend::MakePeerConfig(const LinkEndpoint& endpoint, const LinkOptions& o) {
  if (o.wire == WireContract::kLegacy && o.twist == nullptr)
    throw InputError("the legacy wire contract needs the controller's kinematics (TwistMap)");
  const labcomm::ProjectSamples& s = labcomm::Samples();
  PeerConfig c;
  c.endpoint = endpoint;
  c.version = o.version;
  c.type_bindings = o.type_bindings;
  c.timeout_s = o.timeout_s;
  c.send = o.wire == WireContract::kLegacy ? s.leap2extctrl : s.joint_reference;
  c.receive = o.wire == WireContract::kLegacy ? s.extctrl2leap : s.joint_state;
  return c;
}

LinkBackend::LinkBackend(const LinkEndpoint& endpoint, const LinkOptions& options)
    : options_(options), peer_(MakePeerConfig(endpoint, options)) {}

void LinkBackend::Absorb(const labcomm::Value& v) noexcept {
  RobotState s;
  if (options_.wire == WireContract::kLegacy) {
    labcomm::FromValue(v, &legacy_);
    for (int i = 0; i < kNumJoints; ++i) s.position[i] = legacy_.data[i];
    s.gripper = legacy_.data[6];
  } else {
    labcomm::FromValue(v, &joint_);
    for (int i = 0; i < kNumJoints; ++i) {
      s.position[i] = joint_.position[i];
      s.velocity[i] = joint_.velocity[i];
    }
    s.gripper = joint_.gripper;
    s.stamp = joint_.stamp_ns;
  }
  // a robot side that sends NaN or absurd values is not a robot to move
  bool finite = std::isfinite(s.gripper);
  for (int i = 0; i < kNumJoints; ++i)
    finite = finite && std::isfinite(s.position[i]) && std::isfinite(s.velocity[i]) &&
             std::abs(s.position[i]) < 100.0;
  if (!finite) {
    peer_.Drop("the robot side sent a non-finite or absurd joint state");
    return;
  }
  s.valid = true;
  state_ = s;
  state_connection_ = peer_.connections();
}

void LinkBackend::Drain() noexcept {
  while (const labcomm::Value* v = peer_.Next()) Absorb(*v);
}

RobotState LinkBackend::ReadState() noexcept {
  peer_.Poll();
  Drain();
  RobotState s = state_;
  s.valid = s.valid && peer_.state() == LinkState::kConnected &&
            state_connection_ == peer_.connections();
  return s;
}

bool LinkBackend::WaitState(double timeout_s) noexcept {
  const labcomm::Value* v = peer_.WaitNext(timeout_s);
  if (!v) return false;
  Absorb(*v);
  Drain();
  return true;
}

void LinkBackend::WriteCommand(const JointCommand& c) noexcept {
  if (peer_.state() != LinkState::kConnected) {
    peer_.Poll();
    return;
  }
  labcomm::Value& out = peer_.outgoing();
  if (options_.wire == WireContract::kJoint) {
    for (int i = 0; i < kNumJoints; ++i) {
      joint_.position[i] = c.position[i];
      joint_.velocity[i] = c.velocity[i];
    }
    joint_.gripper = c.gripper;
    joint_.sequence = ++sequence_;
    joint_.stamp_ns = c.stamp;
    labcomm::ToValue(joint_, &out);
  } else {
    labcomm::LegacySample s;
    int moving = 0, joint = -1;
    for (int i = 0; i < kNumJoints; ++i)
      if (c.velocity[i] != 0.0) {
        ++moving;
        joint = i;
      }
    if (moving == 1) {
      // joint jog: the one joint's velocity in its own slot
      s.jogbyjoint = joint + 1;
      s.data[joint] = c.velocity[joint];
    } else if (moving > 1) {
      // Cartesian: the twist the filtered joint motion makes at the reference
      const Vector6d t = options_.twist->Twist(c.position, c.velocity);
      for (int i = 0; i < 6; ++i) s.data[i] = t[i];
      s.jogbyjoint = 0;
    }
    s.data[6] = c.gripper >= 0.5 ? 1.0 : -1.0;
    labcomm::ToValue(s, &out);
  }
  peer_.Send(out);
}

std::unique_ptr<LinkBackend> MakeLinkBackend(const std::string& spec, const LinkOptions& options) {
  const std::string what = "--backend";
  LinkEndpoint e;
  if (spec == "labcomm") {
    e.host = "0.0.0.0";
  } else if (spec.rfind("labcomm:", 0) == 0) {
    e = ParseLinkEndpoint(spec.substr(8), what);
  } else {
    throw InputError(what + ": '" + spec +
                     "' is not a link (labcomm, labcomm:listen:PORT or labcomm:connect:HOST:PORT)");
  }
  return std::make_unique<LinkBackend>(e, options);
}

}  // namespace handjog::backend
