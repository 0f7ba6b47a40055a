#pragma once
// EgmBackend: the PC's end of ABB's Externally Guided Motion (EGM), joint mode. The
// controller (IRC5 option 689-1, OmniCore, or `handjog egm-sim`) sends an EgmRobot
// to the PC's UDP port every EGM cycle (4 ms at best) from its UdpUc device; the PC
// answers each one with an EgmSensor: planned.joints (deg) and speedRef.joints
// (deg/s) from the stack's JointCommand, the robot's seqno echoed in the header.
//
// Supervision of the feedback. Every waiting datagram is read; one that breaks a
// rule is refused, counted by reason (egm_codec.h's EgmRefusal) and never used: not
// a whole protobuf message, not an EgmRobot (an EgmSensor, mtype not DATA), larger
// than any EgmRobot (kMaxEgmMessage; a 64 KiB datagram), seqno not after the last
// accepted one (uint32 wrap-around allowed), a non-finite or absurd joint, not
// exactly 6 joints, or a joint farther from the last accepted feedback than
// max_speed x speed_tolerance x the time since it (at least one EGM cycle) allows:
// inconsistent feedback is held on, the state stays the last accepted one.
//
// Validity. ReadState is valid only while the newest accepted EgmRobot says motors
// on and MCI (EGM's motion) running, and one was accepted within timeout_s. Else it
// is invalid: the control stack holds and disengages (kHaltLinkLost) and motion
// resumes only after fresh valid feedback and a new clap. A stretch of silence
// starts a new session: the seqno and jump checks accept the next message whatever
// its seqno and pose (a restarted controller counts from 0 again). A valid state
// turning invalid counts as one link loss (links_lost(), reason()).
//
// The robot's address. The first accepted EgmRobot pins the robot: its host for the
// backend's life, its port for the session. Any later datagram from another host,
// or from another port during the session, is refused unread (foreign_peer): never
// used, never answered, and it pins nothing. A session ends with a silence (above),
// so a controller whose RAPID restarted may send its fresh handshake from a new port
// of the pinned host; it then pins that port. options.robot_host pins the host from
// the start (no first-come stranger can take the link), options.robot_port the port
// for good. In lockstep (timeout_s 0) a session never ends: the port stays pinned.
// This refuses a stranger that sends from its own address; a forged source address
// (UDP has no handshake) is only caught by the content checks above.
//
// Replies. WriteCommand answers the newest accepted EgmRobot once, always to the
// pinned robot, whoever spoke last.
//
// EGM carries no gripper: the state's gripper is the last gripper reference
// written (a cell drives its gripper over I/O). The state's velocity is the
// difference of consecutive accepted feedback over the controller's clock
// (header.tm), zero at a session's first message; stamp is header.tm in ns.
//
// Construction binds the socket (may allocate, throws); ReadState, WriteCommand and
// WaitState are noexcept and allocation-free after the first message of each shape
// (tests/backend/egm_allocation_test.cc).

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "backend/labcomm/extctrl_twin.h"
#include "backend/robot_backend.h"
#include "core/motion.h"
#include "egm/egm.pb.h"
#include "egm/egm_codec.h"
#include "egm/udp_socket.h"

namespace handjog::backend {

using egm::EgmRefusal;

struct EgmLinkOptions {
  // no EgmRobot this long -> lost; 0 never (lockstep). Above the controller's sample
  // rate (EGMActJoint \SampleRate, 4 ms by default)
  double timeout_s = 0.05;
  Vector6d max_speed = Irb140MaxJointSpeed();  // rad/s, feedback jump check (from extctrl_twin.h)
  double speed_tolerance = 2.0;
  // the robot's host (dotted IPv4) pinned from the start; "" pins the first accepted
  // EgmRobot's. A robot_port of 0 accepts any port for each new session
  std::string robot_host;
  std::uint16_t robot_port = 0;
};

// What the link looks like from the PC.
enum class EgmLinkState : std::uint8_t {
  kWaiting,     // no EgmRobot accepted yet
  kRunning,     // motors on, EGM running: the state is valid
  kMotorsOff,   // feedback flows, motors off (or undefined)
  kNotRunning,  // feedback flows, motors on, MCI not running (stopped, error, undefined)
  kSilent,      // no EgmRobot accepted for timeout_s
};
// "waiting", "running", "motors_off", "egm_not_running", "silent"
const char* EgmLinkStateName(EgmLinkState s);

class EgmBackend final : public RobotBackend {
 public:
  // ReadState and WaitState read at most this many datagrams per call (a flood waits).
  static constexpr int kMaxDatagramsPerRead = 256;

  // Binds the PC's UDP port (EnvironmentError when it cannot; InputError for options
  // out of range or a robot_host that is no IPv4 address). Configure-time.
  EgmBackend(const egm::UdpAddress& local, const EgmLinkOptions& options);

  // Drains every waiting datagram; the newest accepted state (see Validity above).
  RobotState ReadState() noexcept override;
  // One EgmSensor answering the newest accepted EgmRobot, if not answered yet.
  void WriteCommand(const JointCommand& command) noexcept override;
  // Lockstep: blocks up to timeout_s for the next accepted EgmRobot. True when one came.
  bool WaitState(double timeout_s) noexcept;

  // The bound port (the OS's choice for port 0).
  std::uint16_t port() const;
  // The address bound, as given (port 0 stays 0 here; see port()).
  const egm::UdpAddress& local() const { return local_; }
  // True when a valid state turned invalid during the session (silence, motors off,
  // EGM stopped), even if it came back; links_lost() counts those.
  bool link_was_lost() const { return losses_ > 0; }
  int links_lost() const { return losses_; }
  // Datagrams refused, by reason and in total.
  std::int64_t refused(EgmRefusal r) const { return refused_[static_cast<int>(r)]; }
  std::int64_t refused() const;
  // The last refusal or loss, for logs ("" before any).
  const char* reason() const { return reason_.data(); }

  EgmLinkState state() const { return link_state_; }
  // Datagrams read, EgmRobots accepted, EgmSensors sent.
  std::int64_t received() const { return received_; }
  std::int64_t accepted() const { return accepted_; }
  std::int64_t replies() const { return replies_; }
  // The newest accepted EgmRobot (planned, states, utilization), SI.
  const egm::EgmFeedback& feedback() const { return last_; }
  // The pinned robot's address as "a.b.c.d:port" ("" before any accepted EgmRobot).
  // Allocates.
  std::string peer_text() const { return socket_.peer_text(); }
  // True once a robot host is pinned (by options.robot_host or the first EgmRobot).
  bool robot_pinned() const { return host_pinned_; }
  const EgmLinkOptions& options() const { return options_; }

 private:
  void Drain(std::int64_t now_ns) noexcept;
  // True when `from` may be the robot: the pinned host, and port during a session.
  bool FromRobot(const egm::UdpEndpoint& from) const noexcept;
  // Reads one datagram of `size` bytes from the robot's address: accepted (true, and
  // `from` pinned) or refused and counted.
  bool Absorb(std::size_t size, const egm::UdpEndpoint& from, std::int64_t now_ns) noexcept;
  void Refuse(EgmRefusal why) noexcept;
  // A silence of timeout_s ends the session.
  void CheckSilence(std::int64_t now_ns) noexcept;
  // Validity from the newest accepted state; counts a valid -> invalid turn.
  bool UpdateValidity() noexcept;

  EgmLinkOptions options_;
  egm::UdpAddress local_;
  egm::UdpSocket socket_;
  std::vector<std::uint8_t> rx_;                         // kMaxDatagram, made once
  std::array<std::uint8_t, egm::kMaxEgmMessage> tx_{};
  abb::egm::EgmRobot robot_msg_;                         // parsed into, kept
  abb::egm::EgmSensor sensor_msg_;                       // filled, kept
  egm::EgmFeedback incoming_{};
  egm::EgmFeedback last_{};                              // the newest accepted
  RobotState state_{};
  bool have_last_ = false;                               // a session is on
  std::int64_t last_accept_ns_ = 0;                      // steady clock
  bool answered_ = true;                                 // the newest accepted was answered
  egm::UdpEndpoint robot_{};                             // the pinned robot's address
  bool host_pinned_ = false;                             // robot_.ip is the robot's
  bool port_pinned_ = false;                             // robot_.port is, this session
  bool valid_ = false;                                   // the last ReadState's validity
  EgmLinkState link_state_ = EgmLinkState::kWaiting;
  int losses_ = 0;
  std::int64_t received_ = 0, accepted_ = 0, replies_ = 0;
  std::array<std::int64_t, egm::kNumEgmRefusals> refused_{};
  std::array<char, 160> reason_{};
  double gripper_ = 0.0;                                 // the last gripper reference
  std::int64_t origin_ns_ = 0;                           // steady clock at construction
};

// Parses a --backend value and binds: "egm" (0.0.0.0:6510), "egm:PORT",
// "egm:HOST:PORT". Throws InputError("--backend: ...") for a bad spec,
// EnvironmentError when the port cannot be bound.
std::unique_ptr<EgmBackend> MakeEgmBackend(const std::string& spec, const EgmLinkOptions& options);

}  // namespace handjog::backend
