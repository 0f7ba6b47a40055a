#pragma once
// LinkBackend: the controller's end of the LabComm link to a robot side (the lab's
// ExtCtrl, or `handjog extctrl-sim`). Every WriteCommand sends one command sample;
// ReadState returns the newest feedback sample. Two wire contracts:
//
//  - joint (default): joint_reference {position[6], velocity[6], gripper, sequence,
//    stamp_ns} out, joint_state back. The robot side only passes signals on.
//  - legacy: leap2extctrl {data[7], jogbyjoint} exactly as the original, carrying
//    the safety-filtered command: when at most one joint moves, jogbyjoint = that
//    joint (1..6) with its velocity (rad/s) in data[joint-1] and zeros elsewhere;
//    otherwise jogbyjoint = 0 with the TCP twist J(q_ref) * qd_ref (m/s, rad/s, base
//    frame) in data[0..5], which the robot side turns back into joint velocities
//    with its own Jacobian and integrates once per control period. data[6] is the
//    gripper reference as a command every cycle: +1 grab (closed), -1 release.
//    extctrl2leap brings back data[0..5] = measured joint positions (rad) and
//    data[6] = measured gripper (0 open .. 1 closed); it carries no velocity.
//
// Link loss (peer closed, silent past the timeout, protocol error) makes ReadState
// invalid: the control stack then holds and disengages (kHaltLinkLost) until a new
// connection brings a state and the user claps again.

#include <cstdint>
#include <memory>
#include <string>

#include "backend/labcomm/labcomm_peer.h"
#include "backend/robot_backend.h"
#include "core/types.h"
#include "labcomm/codec.h"
#include "labcomm/samples.h"

namespace handjog::backend {

enum class WireContract : std::uint8_t { kLegacy, kJoint };
const char* WireContractName(WireContract w);
// "legacy" | "joint"; throws InputError("<what>: ...") otherwise.
WireContract ParseWireContract(const std::string& name, const std::string& what);
// "2014" | "2014-pre" | "2013" | "2006"; throws InputError("<what>: ...") otherwise.
labcomm::Version ParseLabcommVersion(const std::string& name, const std::string& what);

// The controller's kinematics, for the legacy contract's Cartesian samples.
class TwistMap {
 public:
  virtual ~TwistMap() = default;
  // TCP twist [v; w] (base frame) of joint velocity qd at joint position q.
  virtual Vector6d Twist(const Vector6d& q, const Vector6d& qd) const noexcept = 0;
};

struct LinkOptions {
  labcomm::Version version = labcomm::Version::k2014;
  WireContract wire = WireContract::kJoint;
  bool type_bindings = false;
  // legacy contract only; must outlive the backend
  const TwistMap* twist = nullptr;
  // connected but no feedback this long -> lost; 0 never (lockstep runs)
  double timeout_s = 0.05;
};

class LinkBackend final : public RobotBackend {
 public:
  // Opens the endpoint (listening: binds now). Throws InputError.
  LinkBackend(const LinkEndpoint& endpoint, const LinkOptions& options);

  // Polls the link; the newest feedback. valid only while connected and after the
  // first feedback sample of the current connection.
  RobotState ReadState() noexcept override;
  // Sends the command sample (dropped while not connected).
  void WriteCommand(const JointCommand& command) noexcept override;

  // Blocks up to timeout_s for the next feedback sample (lockstep use).
  bool WaitState(double timeout_s) noexcept;
  // Blocks up to timeout_s for a connection.
  bool WaitConnected(double timeout_s) noexcept { return peer_.WaitConnected(timeout_s); }

  LinkState state() const { return peer_.state(); }
  const char* reason() const { return peer_.reason(); }
  // True when an established connection was lost during the session (even if a
  // new one came back): what `run` can turn into its verdict; links_lost() counts.
  bool link_was_lost() const { return peer_.losses() > 0; }
  int links_lost() const { return peer_.losses(); }
  std::uint16_t port() const { return peer_.port(); }
  LabcommPeer& peer() { return peer_; }
  const LinkOptions& options() const { return options_; }

 private:
  static PeerConfig MakePeerConfig(const LinkEndpoint& endpoint, const LinkOptions& options);
  void Absorb(const labcomm::Value& v) noexcept;
  void Drain() noexcept;

  LinkOptions options_;
  LabcommPeer peer_;
  RobotState state_{};
  int state_connection_ = -1;     // connection the state came from
  std::int64_t sequence_ = 0;
  labcomm::LegacySample legacy_{};
  labcomm::JointSample joint_{};
};

// Parses a --backend value: "labcomm" (listen on 9513), "labcomm:listen:PORT",
// "labcomm:listen:HOST:PORT" or "labcomm:connect:HOST:PORT", and opens the link.
// Throws InputError("--backend: ...") for a bad spec or a port that cannot be bound.
std::unique_ptr<LinkBackend> MakeLinkBackend(const std::string& spec, const LinkOptions& options);

}  // namespace handjog::backend
