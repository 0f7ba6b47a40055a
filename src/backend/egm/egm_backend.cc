#include "backend/egm/egm_backend.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/errors.h"

namespace handjog::backend {
namespace {

std::int64_t SteadyNs() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// "a.b.c.d" of a host-order IPv4 address, without allocating
void IpText(std::uint32_t ip, char (&out)[16]) noexcept {
  std::snprintf(out, sizeof out, "%u.%u.%u.%u", ip >> 24, (ip >> 16) & 255u, (ip >> 8) & 255u, ip & 255u);
}

}  // namespace

const char* EgmLinkStateName(EgmLinkState s) {
  switch (s) {
    case EgmLinkState::kWaiting: return "waiting";
    case EgmLinkState::kRunning: return "running";
    case EgmLinkState::kMotorsOff: return "motors_off";
    case EgmLinkState::kNotRunning: return "egm_not_running";
    case EgmLinkState::kSilent: return "silent";
  }
  return "unknown";
}

EgmBackend::EgmBackend(const egm::UdpAddress& local, const EgmLinkOptions& options)
    : options_(options), local_(local), socket_(egm::UdpSocket::Bind(local)), rx_(egm::kMaxDatagram),
      origin_ns_(SteadyNs()) {
  if (!(options_.timeout_s >= 0.0) || !std::isfinite(options_.timeout_s))
    throw InputError("egm: timeout_s must be finite and >= 0");
  if (!(options_.speed_tolerance > 0.0) || !options_.max_speed.allFinite() ||
      (options_.max_speed.array() <= 0.0).any())
    throw InputError("egm: max_speed and speed_tolerance must be positive");
  if (!options_.robot_host.empty()) {
    robot_ = egm::ResolveUdpEndpoint({options_.robot_host, options_.robot_port}, "egm: robot");
    host_pinned_ = true;
    port_pinned_ = options_.robot_port != 0;
  } else if (options_.robot_port != 0) {
    throw InputError("egm: a robot port needs the robot's host");
  }
}

std::uint16_t EgmBackend::port() const { return socket_.port(); }

std::int64_t EgmBackend::refused() const {
  std::int64_t n = 0;
  for (const std::int64_t r : refused_) n += r;
  return n;
}

void EgmBackend::Refuse(EgmRefusal why) noexcept {
  ++refused_[static_cast<int>(why)];
  std::snprintf(reason_.data(), reason_.size(), "refused an EGM datagram: %s",
                egm::EgmRefusalName(why));
}

bool EgmBackend::FromRobot(const egm::UdpEndpoint& from) const noexcept {
  if (host_pinned_ && from.ip != robot_.ip) return false;
  return !port_pinned_ || from.port == robot_.port;
}

bool EgmBackend::Absorb(std::size_t size, const egm::UdpEndpoint& from, std::int64_t now_ns) noexcept {
  EgmRefusal why{};
  if (!egm::ReadEgmRobot(rx_.data(), size, &robot_msg_, &incoming_, &why)) {
    Refuse(why);
    return false;
  }
  const egm::EgmFeedback& f = incoming_;
  if (have_last_) {
    // the controller counts up; a repeat or an older message is not news
    if (!egm::SeqAfter(f.seqno, last_.seqno)) {
      Refuse(EgmRefusal::kSeqBackwards);
      return false;
    }
    // no joint moves faster than its top speed (with the tolerance) since the last
    // accepted feedback; messages read in a burst count one EGM cycle each
    const double dt = std::max(static_cast<double>(now_ns - last_accept_ns_) * 1e-9, egm::kEgmCycleS);
    for (int i = 0; i < kNumJoints; ++i) {
      const double step = std::abs(f.position[i] - last_.position[i]);
      const double limit = options_.max_speed[i] * options_.speed_tolerance * dt;
      if (step > limit) {
        ++refused_[static_cast<int>(EgmRefusal::kJointJump)];
        std::snprintf(reason_.data(), reason_.size(),
                      "refused an EGM datagram: joint_jump (joint %d moved %.4f rad in %.1f ms, "
                      "limit %.4f)",
                      i + 1, step, dt * 1e3, limit);
        return false;
      }
    }
  }
  // accepted: the newest state
  RobotState s;
  s.position = f.position;
  const std::uint32_t dtm = f.tm_ms - last_.tm_ms;
  if (have_last_ && dtm > 0 && dtm < 0x80000000u)
    s.velocity = (f.position - last_.position) / (static_cast<double>(dtm) * 1e-3);
  s.gripper = gripper_;
  s.stamp = static_cast<TimeNs>(f.tm_ms) * 1'000'000;
  s.valid = true;
  state_ = s;
  last_ = f;
  have_last_ = true;
  last_accept_ns_ = now_ns;
  answered_ = false;
  ++accepted_;
  // the robot: pinned, and the one answered
  if (!host_pinned_ || !port_pinned_ || robot_ != from) {
    robot_ = from;
    host_pinned_ = port_pinned_ = true;
    socket_.SetPeer(from);
  }
  return true;
}

void EgmBackend::Drain(std::int64_t now_ns) noexcept {
  // a silence ends the session before anything new is judged against it
  CheckSilence(now_ns);
  // bounded, so a flood cannot hold the control cycle: the rest waits for the next
  // call (and a flood that buries the robot's messages ends in silence, a hold)
  for (int i = 0; i < kMaxDatagramsPerRead; ++i) {
    std::size_t n = 0;
    egm::UdpEndpoint from{};
    const egm::ReceiveResult r = socket_.Receive(rx_.data(), rx_.size(), &n, &from);
    if (r == egm::ReceiveResult::kNone) return;
    if (r == egm::ReceiveResult::kError) continue;  // e.g. an ICMP error for an old reply
    ++received_;
    // a stranger's datagram is not even parsed
    if (!FromRobot(from)) {
      ++refused_[static_cast<int>(EgmRefusal::kForeignPeer)];
      char from_ip[16], robot_ip[16];
      IpText(from.ip, from_ip);
      IpText(robot_.ip, robot_ip);
      if (port_pinned_)
        std::snprintf(reason_.data(), reason_.size(),
                      "refused an EGM datagram: foreign_peer (from %s:%u; the robot is %s:%u)", from_ip,
                      static_cast<unsigned>(from.port), robot_ip, static_cast<unsigned>(robot_.port));
      else
        std::snprintf(reason_.data(), reason_.size(),
                      "refused an EGM datagram: foreign_peer (from %s:%u; the robot is %s, any port)",
                      from_ip, static_cast<unsigned>(from.port), robot_ip);
      continue;
    }
    if (r == egm::ReceiveResult::kTruncated) {
      Refuse(EgmRefusal::kOversized);
      continue;
    }
    Absorb(n, from, now_ns);
  }
}

void EgmBackend::CheckSilence(std::int64_t now_ns) noexcept {
  if (!have_last_ || options_.timeout_s <= 0.0) return;
  if (static_cast<double>(now_ns - last_accept_ns_) * 1e-9 <= options_.timeout_s) return;
  // the session is over: the next message starts a new one, and an old one is
  // not answered any more
  have_last_ = false;
  answered_ = true;
  link_state_ = EgmLinkState::kSilent;
  // a restarted RAPID may send from a new port of the same host
  if (options_.robot_port == 0) port_pinned_ = false;
  if (valid_) {
    ++losses_;
    valid_ = false;
  }
  std::snprintf(reason_.data(), reason_.size(), "no EgmRobot for %.0f ms",
                options_.timeout_s * 1e3);
}

bool EgmBackend::UpdateValidity() noexcept {
  bool valid = false;
  if (have_last_) {
    if (last_.motors != egm::MotorState::kOn) {
      link_state_ = EgmLinkState::kMotorsOff;
    } else if (last_.mci != egm::MciState::kRunning) {
      link_state_ = EgmLinkState::kNotRunning;
    } else {
      link_state_ = EgmLinkState::kRunning;
      valid = true;
    }
  }
  if (valid_ && !valid) {
    ++losses_;
    if (link_state_ == EgmLinkState::kMotorsOff)
      std::snprintf(reason_.data(), reason_.size(), "the robot reports motors %s",
                    egm::MotorStateName(last_.motors));
    else if (link_state_ == EgmLinkState::kNotRunning)
      std::snprintf(reason_.data(), reason_.size(), "the robot reports EGM %s (mciState), RAPID %s",
                    egm::MciStateName(last_.mci), egm::RapidStateName(last_.rapid));
  }
  valid_ = valid;
  return valid;
}

RobotState EgmBackend::ReadState() noexcept {
  Drain(SteadyNs());
  CheckSilence(SteadyNs());
  RobotState s = state_;
  s.gripper = gripper_;
  s.valid = UpdateValidity();
  return s;
}

bool EgmBackend::WaitState(double timeout_s) noexcept {
  const std::int64_t deadline = SteadyNs() + static_cast<std::int64_t>(std::max(timeout_s, 0.0) * 1e9);
  const std::int64_t before = accepted_;
  for (;;) {
    Drain(SteadyNs());
    if (accepted_ != before) return true;
    const std::int64_t left = deadline - SteadyNs();
    if (left <= 0) return false;
    socket_.WaitReadable(static_cast<double>(left) * 1e-9);
  }
}

void EgmBackend::WriteCommand(const JointCommand& command) noexcept {
  gripper_ = command.gripper;
  if (answered_) return;
  // header.tm is the sender's clock: ms since this backend was made
  const auto tm_ms = static_cast<std::uint32_t>((SteadyNs() - origin_ns_) / 1'000'000);
  egm::FillEgmSensor(command, last_.seqno, tm_ms, &sensor_msg_);
  const std::size_t n = egm::SerializeEgm(sensor_msg_, tx_.data(), tx_.size());
  if (n > 0 && socket_.Send(tx_.data(), n)) ++replies_;
  answered_ = true;
}

std::unique_ptr<EgmBackend> MakeEgmBackend(const std::string& spec, const EgmLinkOptions& options) {
  const std::string what = "--backend";
  egm::UdpAddress local;
  local.host = "0.0.0.0";
  if (spec == "egm") {
    // every interface, EGM's first port
  } else if (spec.rfind("egm:", 0) == 0) {
    const std::string rest = spec.substr(4);
    if (rest.empty()) throw InputError(what + ": 'egm:' needs a port (egm:PORT or egm:HOST:PORT)");
    local = egm::ParseUdpAddress(rest, what + " " + spec);
    if (rest.find(':') == std::string::npos) local.host = "0.0.0.0";
  } else {
    throw InputError(what + ": '" + spec + "' is not an EGM endpoint (egm, egm:PORT or egm:HOST:PORT)");
  }
  return std::make_unique<EgmBackend>(local, options);
}

}  // namespace handjog::backend
