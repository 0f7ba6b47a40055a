#pragma once
// FakeEgmController: the controller's end of EGM for the PC-side tests, a UDP
// socket "connected" to the PC's port that sends EgmRobot feedback and reads the
// EgmSensor answers, made from the codec both ends share (egm/egm_codec.h). It is an
// ideal robot when asked: Follow() moves its joints to the reference it was sent.
// Made on another loopback host (127.0.0.2) it is a stranger with its own address.
// Send and receive are allocation-free after the first message (kept messages).

#include <array>
#include <cstdint>
#include <string>

#include "egm/egm.pb.h"
#include "egm/egm_codec.h"
#include "egm/udp_socket.h"

namespace handjog::testing {

class FakeEgmController {
 public:
  explicit FakeEgmController(std::uint16_t pc_port)
      : socket_(egm::UdpSocket::Connect({"127.0.0.1", pc_port})) {
    Init();
  }
  // A controller on another loopback host (e.g. "127.0.0.2": Linux answers all of
  // 127/8), sending to the PC on 127.0.0.1.
  FakeEgmController(std::uint16_t pc_port, const std::string& local_host)
      : socket_(egm::UdpSocket::Bind({local_host, 0})) {
    socket_.SetPeer(egm::ResolveUdpEndpoint({"127.0.0.1", pc_port}, "fake controller"));
    Init();
  }

  // What the next Send() says (seqno and tm advance by themselves).
  egm::EgmFeedback& feedback() { return feedback_; }
  // The port it sends from.
  std::uint16_t port() const { return socket_.port(); }

  // Sends one EgmRobot: the next seqno, tm 4 ms on.
  bool Send() {
    ++feedback_.seqno;
    feedback_.tm_ms += 4;
    egm::FillEgmRobot(feedback_, &robot_);
    return SendMessage(robot_);
  }
  // Sends any message's bytes (a hostile one, too).
  bool SendMessage(const google::protobuf::MessageLite& m) {
    const std::size_t n = egm::SerializeEgm(m, buf_.data(), buf_.size());
    return n > 0 && socket_.Send(buf_.data(), n);
  }
  bool SendBytes(const std::uint8_t* data, std::size_t size) { return socket_.Send(data, size); }

  // Waits up to timeout_s for one EgmSensor and reads it into reference(); false when
  // none came or it was refused (refusal() says why).
  bool Receive(double timeout_s) {
    if (!socket_.WaitReadable(timeout_s)) return false;
    std::size_t n = 0;
    if (socket_.Receive(buf_.data(), buf_.size(), &n) != egm::ReceiveResult::kDatagram) return false;
    ++received_;
    return egm::ReadEgmSensor(buf_.data(), n, &sensor_, &reference_, &refusal_);
  }
  // True when an EgmSensor (or anything) is waiting, without reading it.
  bool Pending(double timeout_s) { return socket_.WaitReadable(timeout_s); }

  // The ideal robot: the feedback becomes the last reference received.
  void Follow() { feedback_.position = reference_.position; }

  const egm::EgmReference& reference() const { return reference_; }
  const abb::egm::EgmSensor& sensor() const { return sensor_; }
  egm::EgmRefusal refusal() const { return refusal_; }
  int received() const { return received_; }

 private:
  void Init() {
    feedback_.motors = egm::MotorState::kOn;
    feedback_.mci = egm::MciState::kRunning;
    feedback_.rapid = egm::RapidState::kRunning;
  }

  egm::UdpSocket socket_;
  egm::EgmFeedback feedback_;
  egm::EgmReference reference_;
  egm::EgmRefusal refusal_{};
  abb::egm::EgmRobot robot_;
  abb::egm::EgmSensor sensor_;
  std::array<std::uint8_t, egm::kMaxEgmMessage> buf_{};
  int received_ = 0;
};

}  // namespace handjog::testing
