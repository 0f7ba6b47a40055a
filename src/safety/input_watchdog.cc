#include "safety/input_watchdog.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>

namespace handjog::safety {

void ValidateInputWatchdogConfig(const InputWatchdogConfig& c) {
  if (!(c.stale_input_s > 0.0) || !std::isfinite(c.stale_input_s))
    throw std::invalid_argument("stale_input_s must be positive and finite");
  if (!(c.softener_s >= 0.0) || !std::isfinite(c.softener_s))
    throw std::invalid_argument("softener_s must be non-negative and finite");
}

double SoftenerRamp(TimeNs since_back, double softener_s) noexcept {
  const double t = NsToSeconds(since_back);
  if (softener_s <= 0.0 || t >= softener_s) return 1.0;
  return t / softener_s;
}

void InputWatchdog::Configure(const InputWatchdogConfig& config) {
  ValidateInputWatchdogConfig(config);
  config_ = config;
  stale_ns_ = SecondsToNs(config.stale_input_s);
  Start(0, false);
}

void InputWatchdog::Start(TimeNs now, bool state_valid) noexcept {
  verdict_ = InputVerdict{};
  last_fresh_ = now;
  was_tracking_ = false;
  tracked_before_ = false;
  ramp_start_ = 0;
  link_lost_ = !state_valid;
  verdict_.link_lost = link_lost_;
}

const InputVerdict& InputWatchdog::Update(TimeNs now, bool frame_fresh, bool hands_tracked,
                                          bool state_valid) noexcept {
  InputVerdict& v = verdict_;
  // the robot link: lost while the state is invalid, back on the first valid one
  v.link_back = state_valid && link_lost_;
  link_lost_ = !state_valid;
  v.link_lost = link_lost_;
  // stale input: no fresh frame for longer than the limit
  if (frame_fresh) last_fresh_ = now;
  v.stale = InputStale(last_fresh_, now, stale_ns_);
  // the softener: a ramp starts when tracking comes back after it was lost
  v.tracking = hands_tracked && !v.stale;
  if (v.tracking && !was_tracking_ && tracked_before_) {
    v.ramping = true;
    ramp_start_ = now;
  }
  if (v.tracking) tracked_before_ = true;
  was_tracking_ = v.tracking;
  v.softener = 1.0;
  if (v.ramping) {
    const TimeNs since = now - ramp_start_;
    v.ramping = config_.softener_s > 0.0 && NsToSeconds(since) < config_.softener_s;
    v.softener = SoftenerRamp(since, config_.softener_s);
  }
  return v;
}

void ValidateStateCheckConfig(const StateCheckConfig& c) {
  if (!(c.jump_tolerance >= 1.0) || !std::isfinite(c.jump_tolerance))
    throw std::invalid_argument("jump_tolerance must be at least 1 and finite");
  if (c.resync_samples < 1) throw std::invalid_argument("resync_samples must be at least 1");
}

void StateConsistency::Configure(const Vector6d& max_speed, double period_s, const StateCheckConfig& config) {
  ValidateStateCheckConfig(config);
  for (int i = 0; i < kNumJoints; ++i)
    if (!(max_speed[i] > 0.0) || !std::isfinite(max_speed[i]))
      throw std::invalid_argument("the top speed of joint " + std::to_string(i + 1) +
                                  " must be positive and finite");
  if (!(period_s > 0.0)) throw std::invalid_argument("period_s must be positive");
  config_ = config;
  max_speed_ = max_speed;
  period_s_ = period_s;
  Start(RobotState{}, 0);
}

void StateConsistency::Start(const RobotState& state, TimeNs now) noexcept {
  verdict_ = StateVerdict{};
  have_last_ = state.valid && state.position.allFinite();
  last_ = state.position;
  last_time_ = now;
  consistent_ = 0;
}

const StateVerdict& StateConsistency::Update(TimeNs now, const RobotState& state) noexcept {
  StateVerdict& v = verdict_;
  v.resync = false;
  if (!state.valid) {
    // no state to judge: link loss holds; its return is the new baseline
    v.inconsistent = false;
    have_last_ = false;
    consistent_ = 0;
    return v;
  }
  bool jump = !state.position.allFinite();
  if (!jump && have_last_ && state.position != last_) {
    const double dt = std::max(NsToSeconds(now - last_time_), period_s_);
    for (int i = 0; i < kNumJoints; ++i) {
      const double allowed = config_.jump_tolerance * max_speed_[i] * dt;
      const double ratio = std::abs(state.position[i] - last_[i]) / allowed;
      if (ratio > 1.0) {
        jump = true;
        worst_ratio_ = std::max(worst_ratio_, ratio);
      }
    }
  }
  if (jump) {
    if (!v.inconsistent) ++faults_;
    v.inconsistent = true;
    consistent_ = 0;
  } else if (v.inconsistent && ++consistent_ >= config_.resync_samples) {
    v.inconsistent = false;
    v.resync = true;
    consistent_ = 0;
  }
  // the next state is judged against this one (a non-finite one leaves no baseline)
  if (!state.position.allFinite()) {
    have_last_ = false;
  } else if (!have_last_ || state.position != last_) {
    last_ = state.position;
    last_time_ = now;
    have_last_ = true;
  }
  return v;
}

}  // namespace handjog::safety
