#include "safety/input_watchdog.h"

#include <cmath>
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

}  // namespace handjog::safety
