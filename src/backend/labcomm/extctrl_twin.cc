#include "backend/labcomm/extctrl_twin.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <algorithm>
#include <thread>

#include "core/errors.h"

namespace handjog::backend {
namespace {

PeerConfig TwinPeerConfig(const TwinOptions& o) {
  const labcomm::ProjectSamples& s = labcomm::Samples();
  PeerConfig c;
  c.endpoint = o.endpoint;
  c.version = o.version;
  c.type_bindings = o.type_bindings;
  c.timeout_s = o.timeout_s;
  c.send = o.wire == WireContract::kLegacy ? s.extctrl2leap : s.joint_state;
  c.receive = o.wire == WireContract::kLegacy ? s.leap2extctrl : s.joint_reference;
  return c;
}

}  // namespace

const char* RefusalName(Refusal r) {
  switch (r) {
    case Refusal::kNonFinite: return "non_finite";
    case Refusal::kOutOfRange: return "out_of_range";
    case Refusal::kTooFast: return "too_fast";
    case Refusal::kCount: break;
  }
  return "unknown";
}

Vector6d Irb140MaxJointSpeed() {
  Vector6d deg_s;
  deg_s << 250, 250, 260, 360, 360, 450;
  return deg_s * (M_PI / 180.0);
}

std::int64_t ExtctrlTwin::refused() const {
  std::int64_t n = 0;
  for (const auto& r : refused_) n += r.load(std::memory_order_relaxed);
  return n;
}

ExtctrlTwin::ExtctrlTwin(SimBackend& sim, const TwinOptions& options)
    : sim_(sim), options_(options), peer_(TwinPeerConfig(options)) {
  if (!(options.period_s > 0.0)) throw InputError("extctrl-sim: the control period must be positive");
  const mjModel* m = sim.model();
  for (int i = 0; i < kNumJoints; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, ("joint_" + std::to_string(i + 1)).c_str());
    if (j < 0) throw InputError("extctrl-sim: the model has no joint_" + std::to_string(i + 1));
    qpos_adr_[i] = m->jnt_qposadr[j];
    dof_adr_[i] = m->jnt_dofadr[j];
    limited_[i] = m->jnt_limited[j] != 0;
    lower_[i] = m->jnt_range[2 * j];
    upper_[i] = m->jnt_range[2 * j + 1];
    if (!(options.max_speed[i] > 0.0) || !std::isfinite(options.max_speed[i]))
      throw InputError("extctrl-sim: the top speed of joint " + std::to_string(i + 1) +
                       " must be positive and finite");
  }
  if (!(options.speed_tolerance >= 1.0) || !std::isfinite(options.speed_tolerance))
    throw InputError("extctrl-sim: the speed tolerance must be at least 1 and finite");
  kin_ = mj_makeData(m);
  jacp_.assign(3 * static_cast<std::size_t>(m->nv), 0.0);
  jacr_.assign(3 * static_cast<std::size_t>(m->nv), 0.0);
  Resync();
}

ExtctrlTwin::~ExtctrlTwin() {
  if (kin_) mj_deleteData(kin_);
}

void ExtctrlTwin::Resync() noexcept {
  const RobotState s = sim_.ReadState();
  q_ref_ = s.position;
  accepted_ = s.position;
  gripper_ref_ = s.gripper >= 0.5 ? 1.0 : 0.0;
  last_command_.gripper = gripper_ref_;
  holding_ = false;
}

bool ExtctrlTwin::Supervise(const Vector6d& position, const Vector6d& velocity, bool finite,
                            Refusal* why) noexcept {
  for (int i = 0; i < kNumJoints; ++i)
    finite = finite && std::isfinite(position[i]) && std::isfinite(velocity[i]);
  if (!finite) {
    *why = Refusal::kNonFinite;
    std::snprintf(last_refusal_, sizeof(last_refusal_), "a non-finite joint reference");
    return false;
  }
  for (int i = 0; i < kNumJoints; ++i)
    if (limited_[i] && !(position[i] >= lower_[i] && position[i] <= upper_[i])) {
      *why = Refusal::kOutOfRange;
      std::snprintf(last_refusal_, sizeof(last_refusal_),
                    "joint %d at %g rad is outside its range %.4g..%.4g", i + 1, position[i], lower_[i],
                    upper_[i]);
      return false;
    }
  for (int i = 0; i < kNumJoints; ++i) {
    const double limit = options_.max_speed[i] * options_.speed_tolerance;
    const double step_speed = std::abs(position[i] - accepted_[i]) / options_.period_s;
    if (std::abs(velocity[i]) > limit || step_speed > limit) {
      *why = Refusal::kTooFast;
      std::snprintf(last_refusal_, sizeof(last_refusal_),
                    "joint %d at %.3g rad/s (velocity %.3g, step %.3g rad in %.3g s) exceeds %.3g rad/s", i + 1,
                    std::max(std::abs(velocity[i]), step_speed), velocity[i], position[i] - accepted_[i],
                    options_.period_s, limit);
      return false;
    }
  }
  return true;
}

void ExtctrlTwin::Refuse(Refusal why) noexcept {
  refused_[static_cast<int>(why)].fetch_add(1, std::memory_order_relaxed);
  holding_ = true;
  // hold where the last accepted reference led, at standstill, inside the ranges
  JointCommand c;
  for (int i = 0; i < kNumJoints; ++i)
    c.position[i] = limited_[i] ? std::clamp(q_ref_[i], lower_[i], upper_[i]) : q_ref_[i];
  c.velocity = Vector6d::Zero();
  c.gripper = last_command_.gripper;
  c.stamp = sim_.time();
  q_ref_ = c.position;
  sim_.WriteCommand(c);
  last_command_ = c;
}

Vector6d ExtctrlTwin::JointVelocityOfTwist(const Vector6d& twist) noexcept {
  // the twin's own Jacobian of the TCP at the integrated reference
  const mjModel* m = sim_.model();
  for (int i = 0; i < m->nq; ++i) kin_->qpos[i] = sim_.data()->qpos[i];
  for (int i = 0; i < kNumJoints; ++i) kin_->qpos[qpos_adr_[i]] = q_ref_[i];
  mj_kinematics(m, kin_);
  mj_comPos(m, kin_);
  mj_jacSite(m, kin_, jacp_.data(), jacr_.data(), sim_.tcp_site());
  Matrix6d j;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < kNumJoints; ++c) {
      j(r, c) = jacp_[static_cast<std::size_t>(r * m->nv + dof_adr_[c])];
      j(r + 3, c) = jacr_[static_cast<std::size_t>(r * m->nv + dof_adr_[c])];
    }
  // damped least squares with a damping far below any regular singular value
  constexpr double kLambda = 1e-6;
  const Matrix6d jjt = j * j.transpose() + kLambda * kLambda * Matrix6d::Identity();
  return j.transpose() * jjt.ldlt().solve(twist);
}

void ExtctrlTwin::Apply(const labcomm::Value& v) noexcept {
  if (peer_.connections() != connection_) {
    connection_ = peer_.connections();
    Resync();
  }
  JointCommand c;
  Refusal why = Refusal::kNonFinite;
  if (options_.wire == WireContract::kJoint) {
    labcomm::FromValue(v, &joint_);
    for (int i = 0; i < kNumJoints; ++i) {
      c.position[i] = joint_.position[i];
      c.velocity[i] = joint_.velocity[i];
    }
    if (!Supervise(c.position, c.velocity, std::isfinite(joint_.gripper), &why)) {
      Refuse(why);
      return;
    }
    c.gripper = std::clamp(joint_.gripper, 0.0, 1.0);
    last_sequence_ = joint_.sequence;
    accepted_ = c.position;
    q_ref_ = c.position + c.velocity * options_.period_s;
  } else {
    labcomm::FromValue(v, &legacy_);
    bool finite = true;
    for (double x : legacy_.data) finite = finite && std::isfinite(x);
    Vector6d qd = Vector6d::Zero();
    const int k = legacy_.jogbyjoint;
    if (!finite) {
      qd.setConstant(NAN);
    } else if (k >= 1 && k <= kNumJoints) {
      qd[k - 1] = legacy_.data[k - 1];
    } else if (k == 0 || k == -1) {
      Vector6d twist;
      for (int i = 0; i < 6; ++i) twist[i] = legacy_.data[i];
      if (twist.squaredNorm() > 0.0) qd = JointVelocityOfTwist(twist);
    } else {
      peer_.Drop("leap2extctrl.jogbyjoint is outside -1..6");
      return;
    }
    // the reference this command leads to after one period, from the integrated one
    accepted_ = q_ref_;
    if (!Supervise(q_ref_ + qd * options_.period_s, qd, true, &why)) {
      Refuse(why);
      return;
    }
    if (legacy_.data[6] > 0.5) gripper_ref_ = 1.0;
    if (legacy_.data[6] < -0.5) gripper_ref_ = 0.0;
    // the reference starts here and reaches q_ref + qd * T after one period
    c.position = q_ref_;
    c.velocity = qd;
    c.gripper = gripper_ref_;
    q_ref_ += qd * options_.period_s;
  }
  holding_ = false;
  c.stamp = sim_.time();
  sim_.WriteCommand(c);
  last_command_ = c;
  commands_.fetch_add(1, std::memory_order_relaxed);
}

int ExtctrlTwin::Poll() noexcept {
  peer_.Poll();
  int n = 0;
  while (const labcomm::Value* v = peer_.Next()) {
    Apply(*v);
    ++n;
  }
  return n;
}

bool ExtctrlTwin::ReceiveCommand(double timeout_s) noexcept {
  const labcomm::Value* v = peer_.WaitNext(timeout_s);
  if (!v) return false;
  Apply(*v);
  return true;
}

void ExtctrlTwin::SendState() noexcept {
  if (peer_.state() != LinkState::kConnected) return;
  const RobotState s = sim_.ReadState();
  labcomm::Value& out = peer_.outgoing();
  if (options_.wire == WireContract::kLegacy) {
    for (int i = 0; i < kNumJoints; ++i) legacy_.data[i] = s.position[i];
    legacy_.data[6] = s.gripper;
    legacy_.jogbyjoint = 0;
    labcomm::ToValue(legacy_, &out);
  } else {
    labcomm::JointSample j;
    for (int i = 0; i < kNumJoints; ++i) {
      j.position[i] = s.position[i];
      j.velocity[i] = s.velocity[i];
    }
    j.gripper = s.gripper;
    j.sequence = last_sequence_;
    j.stamp_ns = s.stamp;
    labcomm::ToValue(j, &out);
  }
  peer_.Send(out);
}

int ExtctrlTwin::Run(const std::atomic<bool>& stop, std::FILE* log) {
  using Clock = std::chrono::steady_clock;
  const TimeNs period = SecondsToNs(options_.period_s);
  const Clock::time_point start = Clock::now();
  const TimeNs t0 = sim_.time();
  TimeNs next_feedback = t0;
  LinkState last = peer_.state();
  if (log)
    std::fprintf(log, "extctrl-sim: %s %s:%u (LabComm %s, %s contract)\n",
                 options_.endpoint.listen ? "listening on" : "connecting to",
                 options_.endpoint.host.c_str(), peer_.port(), labcomm::VersionName(options_.version),
                 WireContractName(options_.wire));
  bool was_holding = false;
  while (!stop.load(std::memory_order_relaxed)) {
    Poll();
    if (holding_ != was_holding) {
      was_holding = holding_;
      if (log) {
        if (holding_)
          std::fprintf(log, "extctrl-sim: reference refused (%s); holding the last accepted one\n",
                       last_refusal_);
        else
          std::fprintf(log, "extctrl-sim: references accepted again (%lld refused so far)\n",
                       static_cast<long long>(refused()));
        std::fflush(log);
      }
    }
    if (peer_.state() != last) {
      last = peer_.state();
      if (log) {
        if (last == LinkState::kLost)
          std::fprintf(log, "extctrl-sim: link lost: %s; holding\n", peer_.reason());
        else
          std::fprintf(log, "extctrl-sim: link %s\n", LinkStateName(last));
        std::fflush(log);
      }
    }
    if (sim_.time() >= next_feedback) {
      SendState();
      next_feedback += period;
    }
    sim_.Step();
    // pace physics to the wall clock by absolute deadlines
    const Clock::time_point deadline =
        start + std::chrono::nanoseconds(sim_.time() - t0);
    std::this_thread::sleep_until(deadline);
  }
  return peer_.connections();
}

}  // namespace handjog::backend
