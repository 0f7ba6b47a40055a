#include "gesture/clap_recognizer.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace handjog::gesture {
namespace {

void Require(bool ok, const char* name, const char* what, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("ClapConfig.") + name + " must be " + what +
                                ", got " + std::to_string(value));
  }
}

}  // namespace

void ValidateClapConfig(const ClapConfig& c) {
  const char* kPositive = "a positive finite number";
  Require(std::isfinite(c.speed_threshold_mps) && c.speed_threshold_mps > 0.0,
          "speed_threshold_mps", kPositive, c.speed_threshold_mps);
  Require(std::isfinite(c.distance_threshold_m) && c.distance_threshold_m > 0.0,
          "distance_threshold_m", kPositive, c.distance_threshold_m);
  Require(std::isfinite(c.window_s) && c.window_s > 0.0, "window_s", kPositive, c.window_s);
  Require(std::isfinite(c.refractory_s) && c.refractory_s >= 0.0, "refractory_s",
          "a non-negative finite number", c.refractory_s);
}

void ClapRecognizer::Configure(const ClapConfig& config) {
  ValidateClapConfig(config);
  config_ = config;
  window_ns_ = SecondsToNs(config.window_s);
  refractory_ns_ = SecondsToNs(config.refractory_s);
  Reset();
}

void ClapRecognizer::Reset() noexcept {
  state_ = State::kWatching;
  armed_at_ = 0;
  has_clapped_ = false;
  last_clap_ = 0;
}

bool ClapRecognizer::Update(const HandFrame& frame) noexcept {
  const TimeNs t = frame.timestamp;
  // a clap needs both hands: losing one disarms
  if (!frame.both_present()) {
    state_ = State::kWatching;
    return false;
  }
  // refractory: one clap, one event
  if (has_clapped_ && t - last_clap_ < refractory_ns_) {
    state_ = State::kWatching;
    return false;
  }
  const Hand& l = frame.left();
  const Hand& r = frame.right();
  const double speed = l.palm_velocity.norm() + r.palm_velocity.norm();
  const double distance = (l.palm_position - r.palm_position).norm();

  // an armed recogniser that waited too long goes back to watching
  if (state_ == State::kArmed && t - armed_at_ > window_ns_) state_ = State::kWatching;
  // watching: arm on fast combined motion
  if (state_ == State::kWatching && speed > config_.speed_threshold_mps) {
    state_ = State::kArmed;
    armed_at_ = t;
  }
  // armed: contact within the window is a clap
  if (state_ == State::kArmed && distance < config_.distance_threshold_m) {
    state_ = State::kWatching;
    has_clapped_ = true;
    last_clap_ = t;
    return true;
  }
  return false;
}

}  // namespace handjog::gesture
