#include "egm/egm_codec.h"

namespace handjog::egm {
namespace {

using abb::egm::EgmHeader;

// Sets a repeated double field to exactly six values, reusing its capacity.
void SetSix(google::protobuf::RepeatedField<double>* field, const Vector6d& v, double scale) noexcept {
  if (field->size() != kNumJoints) {
    field->Clear();
    for (int i = 0; i < kNumJoints; ++i) field->Add(0.0);
  }
  for (int i = 0; i < kNumJoints; ++i) field->Set(i, v[i] * scale);
}

// Reads six wire joints (deg, or deg/s) into SI; the refusal when they are not six
// sane values. `check_range` for positions only.
bool ReadSix(const google::protobuf::RepeatedField<double>& field, bool check_range, Vector6d* out,
             EgmRefusal* why) noexcept {
  if (field.size() != kNumJoints) {
    *why = EgmRefusal::kWrongCount;
    return false;
  }
  for (int i = 0; i < kNumJoints; ++i) {
    const double v = RadFromDeg(field.Get(i));
    if (!std::isfinite(v)) {
      *why = EgmRefusal::kNonFinite;
      return false;
    }
    (*out)[i] = v;
  }
  // a separate pass, so a NaN anywhere is reported as such before a range
  if (check_range) {
    for (int i = 0; i < kNumJoints; ++i) {
      if (std::abs((*out)[i]) > kAbsurdJointRad) {
        *why = EgmRefusal::kOutOfRange;
        return false;
      }
    }
  }
  return true;
}

void FillHeader(std::uint32_t seqno, std::uint32_t tm_ms, EgmHeader::MessageType type,
                EgmHeader* h) noexcept {
  h->set_seqno(seqno);
  h->set_tm(tm_ms);
  h->set_mtype(type);
}

}  // namespace

const char* EgmRefusalName(EgmRefusal r) noexcept {
  switch (r) {
    case EgmRefusal::kTruncated: return "truncated";
    case EgmRefusal::kNotEgmRobot: return "not_egm_robot";
    case EgmRefusal::kNotEgmSensor: return "not_egm_sensor";
    case EgmRefusal::kOversized: return "oversized";
    case EgmRefusal::kSeqBackwards: return "seq_backwards";
    case EgmRefusal::kNonFinite: return "non_finite";
    case EgmRefusal::kOutOfRange: return "out_of_range";
    case EgmRefusal::kWrongCount: return "wrong_count";
    case EgmRefusal::kJointJump: return "joint_jump";
    case EgmRefusal::kForeignPeer: return "foreign_peer";
    case EgmRefusal::kCount: break;
  }
  return "unknown";
}

const char* MotorStateName(MotorState s) noexcept {
  switch (s) {
    case MotorState::kOn: return "on";
    case MotorState::kOff: return "off";
    case MotorState::kUndefined: break;
  }
  return "undefined";
}

const char* MciStateName(MciState s) noexcept {
  switch (s) {
    case MciState::kError: return "error";
    case MciState::kStopped: return "stopped";
    case MciState::kRunning: return "running";
    case MciState::kUndefined: break;
  }
  return "undefined";
}

const char* RapidStateName(RapidState s) noexcept {
  switch (s) {
    case RapidState::kStopped: return "stopped";
    case RapidState::kRunning: return "running";
    case RapidState::kUndefined: break;
  }
  return "undefined";
}

bool ReadEgmRobot(const std::uint8_t* data, std::size_t size, abb::egm::EgmRobot* msg,
                  EgmFeedback* out, EgmRefusal* why) noexcept {
  // size first: a hostile giant is never handed to the parser
  if (size > kMaxEgmMessage) {
    *why = EgmRefusal::kOversized;
    return false;
  }
  if (!msg->ParseFromArray(data, static_cast<int>(size))) {
    *why = EgmRefusal::kTruncated;
    return false;
  }
  // the controller's data, not a sensor's message (an EgmSensor parses as an
  // EgmRobot: its planned lands in feedBack; its mtype gives it away)
  if (!msg->has_header() || msg->header().mtype() != EgmHeader::MSGTYPE_DATA) {
    *why = EgmRefusal::kNotEgmRobot;
    return false;
  }
  EgmFeedback f;
  f.seqno = msg->header().seqno();
  f.tm_ms = msg->header().tm();
  if (!msg->has_feedback() || !msg->feedback().has_joints()) {
    *why = EgmRefusal::kWrongCount;
    return false;
  }
  if (!ReadSix(msg->feedback().joints().joints(), true, &f.position, why)) return false;
  // planned is information only: kept when sane, never a reason to refuse
  if (msg->has_planned() && msg->planned().has_joints()) {
    EgmRefusal ignored{};
    f.has_planned = ReadSix(msg->planned().joints().joints(), true, &f.planned, &ignored);
    if (!f.has_planned) f.planned.setZero();
  }
  if (msg->has_motorstate()) f.motors = static_cast<MotorState>(msg->motorstate().state());
  if (msg->has_mcistate()) f.mci = static_cast<MciState>(msg->mcistate().state());
  if (msg->has_rapidexecstate()) f.rapid = static_cast<RapidState>(msg->rapidexecstate().state());
  f.convergence_met = msg->mciconvergencemet();
  f.utilization_rate = msg->utilizationrate();
  *out = f;
  return true;
}

void FillEgmSensor(const JointCommand& command, std::uint32_t seqno, std::uint32_t tm_ms,
                   abb::egm::EgmSensor* msg) noexcept {
  FillHeader(seqno, tm_ms, EgmHeader::MSGTYPE_CORRECTION, msg->mutable_header());
  SetSix(msg->mutable_planned()->mutable_joints()->mutable_joints(), command.position, kDegPerRad);
  SetSix(msg->mutable_speedref()->mutable_joints()->mutable_joints(), command.velocity, kDegPerRad);
}

void FillEgmRobot(const EgmFeedback& f, abb::egm::EgmRobot* msg) noexcept {
  FillHeader(f.seqno, f.tm_ms, EgmHeader::MSGTYPE_DATA, msg->mutable_header());
  SetSix(msg->mutable_feedback()->mutable_joints()->mutable_joints(), f.position, kDegPerRad);
  if (f.has_planned) {
    SetSix(msg->mutable_planned()->mutable_joints()->mutable_joints(), f.planned, kDegPerRad);
  } else {
    // proto2 clears a sub-message in place: it stays allocated for the next planned
    msg->clear_planned();
  }
  msg->mutable_motorstate()->set_state(
      static_cast<abb::egm::EgmMotorState::MotorStateType>(f.motors));
  msg->mutable_mcistate()->set_state(static_cast<abb::egm::EgmMCIState::MCIStateType>(f.mci));
  msg->mutable_rapidexecstate()->set_state(
      static_cast<abb::egm::EgmRapidCtrlExecState::RapidCtrlExecStateType>(f.rapid));
  msg->set_mciconvergencemet(f.convergence_met);
  msg->set_utilizationrate(f.utilization_rate);
}

bool ReadEgmSensor(const std::uint8_t* data, std::size_t size, abb::egm::EgmSensor* msg,
                   EgmReference* out, EgmRefusal* why) noexcept {
  if (size > kMaxEgmMessage) {
    *why = EgmRefusal::kOversized;
    return false;
  }
  if (!msg->ParseFromArray(data, static_cast<int>(size))) {
    *why = EgmRefusal::kTruncated;
    return false;
  }
  if (!msg->has_header() || msg->header().mtype() != EgmHeader::MSGTYPE_CORRECTION) {
    *why = EgmRefusal::kNotEgmSensor;
    return false;
  }
  EgmReference r;
  r.seqno = msg->header().seqno();
  r.tm_ms = msg->header().tm();
  if (!msg->has_planned() || !msg->planned().has_joints()) {
    *why = EgmRefusal::kWrongCount;
    return false;
  }
  if (!ReadSix(msg->planned().joints().joints(), true, &r.position, why)) return false;
  if (msg->has_speedref() && msg->speedref().has_joints()) {
    if (!ReadSix(msg->speedref().joints().joints(), false, &r.velocity, why)) return false;
    r.has_velocity = true;
  }
  *out = r;
  return true;
}

std::size_t SerializeEgm(const google::protobuf::MessageLite& msg, std::uint8_t* buf,
                         std::size_t capacity) noexcept {
  const std::size_t n = msg.ByteSizeLong();
  if (n > capacity) return 0;
  if (!msg.SerializeWithCachedSizesToArray(buf)) return 0;
  return n;
}

}  // namespace handjog::egm
