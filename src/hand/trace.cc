#include "hand/trace.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "hand/hand_geometry.h"
#include "hand/leap_json.h"
#include "hand/leap_recording.h"
#include "hand/trace_script.h"

namespace handjog::hand {

namespace {

// more frames than this is a typo in duration_s or rate_hz, not a trace
constexpr std::int64_t kMaxFrames = 2'000'000;

// an absurd frame moves the hand this far up (mm): 3 m above the device
constexpr double kAbsurdShiftMm = 3000.0;

// standard normal deviates from mt19937_64 by Box-Muller, so a seed gives the same
// numbers with every standard library
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : engine_(seed) {}

  double Next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // two uniforms in (0, 1) from the top 53 bits
    const double u1 = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1p-53;
    const double u2 = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double phi = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(phi);
    has_spare_ = true;
    return r * std::cos(phi);
  }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

double Smoothstep(double x) { return x * x * (3.0 - 2.0 * x); }
double SmoothstepSlope(double x) { return 6.0 * x * (1.0 - x); }

// moves both palms toward their midpoint for a clap whose window holds t_s: each
// palm goes w * d toward the other (d = right - left), w = a(t) (1 - gap / |d|) / 2,
// a rising by smoothstep to 1 at the clap and falling back; velocities get the
// exact derivative of that displacement
void ApplyClap(const Clap& clap, double t_s, PalmSample* left, PalmSample* right) {
  const double a_s = clap.approach_s;
  if (!(std::fabs(t_s - clap.t_s) < a_s)) return;

  // the profile a(t) and its time derivative
  double a = 1.0;
  double da = 0.0;
  if (t_s <= clap.t_s) {
    const double x = (t_s - (clap.t_s - a_s)) / a_s;
    a = Smoothstep(x);
    da = SmoothstepSlope(x) / a_s;
  } else {
    const double x = (clap.t_s + a_s - t_s) / a_s;
    a = Smoothstep(x);
    da = -SmoothstepSlope(x) / a_s;
  }

  // w(t) and its derivative from the palms' keyframed paths
  const Vector3d d = right->palm_mm - left->palm_mm;
  const Vector3d dd = right->velocity_mm_s - left->velocity_mm_s;
  const double n = d.norm();
  const double f = 0.5 * (1.0 - clap.gap_mm / n);
  const double df = 0.5 * clap.gap_mm * d.dot(dd) / (n * n * n);
  const double w = a * f;
  const double dw = da * f + a * df;

  // symmetric displacement toward the midpoint
  const Vector3d shift = w * d;
  const Vector3d shift_rate = dw * d + w * dd;
  left->palm_mm += shift;
  left->velocity_mm_s += shift_rate;
  right->palm_mm -= shift;
  right->velocity_mm_s -= shift_rate;
}

// the first frame k with timestamp >= t_ns (count when there is none)
std::size_t FirstFrameAt(TimeNs t_ns, double rate_hz, std::size_t count) {
  const auto ts = [rate_hz](std::size_t k) {
    return SecondsToNs(static_cast<double>(k) / rate_hz);
  };
  double guess = std::ceil(NsToSeconds(t_ns) * rate_hz - 1e-6);
  std::size_t k = guess <= 0.0 ? 0 : static_cast<std::size_t>(std::min(guess, 1e12));
  while (k > 0 && ts(k - 1) >= t_ns) --k;
  while (k < count && ts(k) < t_ns) ++k;
  return std::min(k, count);
}

// a spike: one frame's hand displaced by offset_mm
struct Spike {
  std::size_t frame = 0;
  int side = 0;
  Vector3d offset_mm = Vector3d::Zero();
};

void Shift(Hand* hand, const Vector3d& offset_mm) {
  const Vector3d d = offset_mm / 1000.0;
  hand->palm_position += d;
  for (Finger& f : hand->fingers) f.tip_position += d;
}

// the frame's JSON with a third (right) hand at palm_mm, id 3
std::string WithExtraHand(const HandFrame& frame, double rate_hz, const Vector3d& palm_mm) {
  nlohmann::json j = nlohmann::json::parse(FrameToLeapJson(frame, rate_hz));
  HandFrame ghost;
  BuildHand(HandSide::kRight, palm_mm, Vector3d::Zero(), Matrix3d::Identity(), HandState{},
            &ghost.right());
  ghost.right().id = 3;
  const nlohmann::json g = nlohmann::json::parse(FrameToLeapJson(ghost, rate_hz));
  j["hands"].push_back(g["hands"][0]);
  for (const auto& p : g["pointables"]) j["pointables"].push_back(p);
  return j.dump();
}

Trace Expand(const TraceScript& script, double rate_hz) {
  Trace trace;
  trace.source = script.origin;
  trace.rate_hz = rate_hz;
  trace.duration_s = script.duration_s;

  // frames k = 0 .. floor(duration * rate); a millionth of a frame absorbs rounding
  const double last = std::floor(script.duration_s * rate_hz + 1e-6);
  if (!(last < static_cast<double>(kMaxFrames))) {
    throw InputError(script.origin, script.duration_line,
                     "duration_s " + FormatNumber(script.duration_s) + " at " +
                         FormatNumber(rate_hz) + " Hz gives more than " +
                         std::to_string(kMaxFrames) + " frames");
  }
  const auto count = static_cast<std::size_t>(last) + 1;
  trace.frames.resize(count);

  NormalSource noise(script.seed);
  const double sigma = script.noise_position_mm;
  const bool both_listed = script.hands[0].listed && script.hands[1].listed;

  // artefacts draw from streams of their own, so adding one leaves the noise alone
  constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ull;
  NormalSource jitter_noise(script.seed ^ kGolden);
  const std::size_t n_events = script.events.size();
  std::vector<std::size_t> at_frame(n_events);  // instant events: their one frame
  std::vector<Spike> spikes;
  for (std::size_t i = 0; i < n_events; ++i) {
    const StateEvent& e = script.events[i];
    at_frame[i] = FirstFrameAt(e.start_ns, rate_hz, count);
    if (e.kind != EventKind::kSpikes) continue;
    // `count` frames per hand drawn uniformly from the window, each a random direction
    const std::size_t first = at_frame[i];
    const std::size_t end = FirstFrameAt(e.end_ns, rate_hz, count);
    if (end <= first) continue;
    std::mt19937_64 pick(script.seed + kGolden * (i + 1));
    NormalSource dir(pick());
    for (int s = 0; s < 2; ++s) {
      if (!e.hands[s]) continue;
      for (int c = 0; c < e.count; ++c) {
        Spike spike;
        spike.frame = first + static_cast<std::size_t>(pick() % (end - first));
        spike.side = s;
        Vector3d d(dir.Next(), dir.Next(), dir.Next());
        spike.offset_mm = d.normalized() * e.amount_mm;
        spikes.push_back(spike);
      }
    }
  }
  const auto holds = [&](std::size_t i, std::size_t k, TimeNs ts) {
    const StateEvent& e = script.events[i];
    return e.start_ns == e.end_ns ? k == at_frame[i] : (e.start_ns <= ts && ts < e.end_ns);
  };

  for (std::size_t k = 0; k < count; ++k) {
    HandFrame& frame = trace.frames[k];
    const double t = static_cast<double>(k) / rate_hz;
    frame.id = static_cast<std::int64_t>(k) + 1;
    frame.timestamp = SecondsToNs(t);

    // keyframed palms, then claps pulling them together
    std::array<PalmSample, 2> palm;
    for (int s = 0; s < 2; ++s) palm[s] = SamplePalm(script.hands[s], t);
    if (both_listed) {
      for (const Clap& c : script.claps) ApplyClap(c, t, &palm[0], &palm[1]);
    }

    // hand states from the events holding at this timestamp
    std::array<HandState, 2> state{};
    std::array<bool, 2> lost{};
    for (const StateEvent& e : script.events) {
      if (frame.timestamp < e.start_ns || frame.timestamp >= e.end_ns) continue;
      for (int s = 0; s < 2; ++s) {
        if (!e.hands[s]) continue;
        switch (e.kind) {
          case EventKind::kFist: state[s].fist = true; break;
          case EventKind::kTap: state[s].tap[static_cast<int>(e.finger)] = true; break;
          case EventKind::kThumbShift: state[s].thumb_shift = true; break;
          case EventKind::kPinch: state[s].pinch = true; break;
          case EventKind::kLost: lost[s] = true; break;
          default: break;  // artefacts: applied after the hand is built
        }
      }
    }

    // the hands, with seeded noise on palm and fingertips (mm, per coordinate)
    for (int s = 0; s < 2; ++s) {
      if (!script.hands[s].listed || lost[s]) continue;
      Hand& hand = frame.hands[s];
      BuildHand(static_cast<HandSide>(s), palm[s].palm_mm, palm[s].velocity_mm_s,
                RotationFromRpyDeg(palm[s].rpy_deg), state[s], &hand);
      if (sigma > 0.0) {
        const auto jitter = [&noise, sigma]() -> Vector3d {
          const double x = noise.Next();
          const double y = noise.Next();
          const double z = noise.Next();
          return Vector3d(x, y, z) * (sigma / 1000.0);
        };
        hand.palm_position += jitter();
        for (Finger& f : hand.fingers) f.tip_position += jitter();
      }

      // sensor artefacts on this hand, in the file's order
      for (std::size_t i = 0; i < n_events; ++i) {
        const StateEvent& e = script.events[i];
        if (!e.hands[s] || !holds(i, k, frame.timestamp)) continue;
        switch (e.kind) {
          case EventKind::kGhostFinger: {
            Finger& f = hand.fingers[static_cast<int>(e.finger)];
            f.tip_position = e.point_mm / 1000.0;
            f.direction = (f.tip_position - hand.palm_position).normalized();
            f.extended = true;
            break;
          }
          case EventKind::kJitter: {
            const double j = e.amount_mm / 1000.0;
            const auto draw = [&jitter_noise, j]() -> Vector3d {
              const double x = jitter_noise.Next();
              const double y = jitter_noise.Next();
              const double z = jitter_noise.Next();
              return Vector3d(x, y, z) * j;
            };
            hand.palm_position += draw();
            for (Finger& f : hand.fingers) f.tip_position += draw();
            break;
          }
          case EventKind::kAbsurd: Shift(&hand, Vector3d(0.0, kAbsurdShiftMm, 0.0)); break;
          case EventKind::kNan:
            hand.palm_position = Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
            break;
          default: break;
        }
      }
      for (const Spike& spike : spikes)
        if (spike.frame == k && spike.side == s) Shift(&hand, spike.offset_mm);
    }

    // left and right labels exchanged
    for (std::size_t i = 0; i < n_events; ++i) {
      if (script.events[i].kind == EventKind::kSwapHands && holds(i, k, frame.timestamp)) {
        std::swap(frame.hands[0], frame.hands[1]);
        break;
      }
    }
  }

  // frame artefacts: what goes on the wire, in which order
  const auto instant = [&](EventKind kind, std::size_t k) {
    for (std::size_t i = 0; i < n_events; ++i)
      if (script.events[i].kind == kind && at_frame[i] == k) return true;
    return false;
  };
  std::vector<HandFrame> built = std::move(trace.frames);
  const auto extra_hand = [&](std::size_t k) -> const StateEvent* {
    for (std::size_t i = 0; i < n_events; ++i)
      if (script.events[i].kind == EventKind::kExtraHand && holds(i, k, built[k].timestamp))
        return &script.events[i];
    return nullptr;
  };
  trace.frames.clear();
  trace.frames.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const HandFrame& frame = built[k];
    if (instant(EventKind::kMalformed, k)) {
      const std::string json = FrameToLeapJson(frame, rate_hz);
      trace.wire_only.push_back({trace.frames.size(), json.substr(0, json.size() / 2)});
      continue;
    }
    if (const StateEvent* e = extra_hand(k); e != nullptr && frame.both_present()) {
      trace.wire_only.push_back({trace.frames.size(), WithExtraHand(frame, rate_hz, e->point_mm)});
      continue;
    }
    if (instant(EventKind::kReorder, k) && k + 1 < count) {
      trace.frames.push_back(built[k + 1]);
      trace.frames.push_back(frame);
      ++k;
      continue;
    }
    trace.frames.push_back(frame);
    if (instant(EventKind::kDuplicate, k)) trace.frames.push_back(frame);
  }
  return trace;
}

}  // namespace

Trace LoadTraceString(const std::string& yaml, const std::string& origin, double rate_hz) {
  const TraceScript script = ParseTraceScript(yaml, origin);
  const double rate = rate_hz > 0.0 ? rate_hz : script.rate_hz;
  if (!std::isfinite(rate)) throw InputError(origin, 0, "rate_hz must be finite");
  return Expand(script, rate);
}

Trace LoadTraceFile(const std::string& path, double rate_hz) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, 0, "cannot read trace file: it is a directory");
  }
  if (IsRecordingPath(path)) return LoadRecordingFile(path).trace;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path, 0, std::string("cannot read trace file: ") + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "cannot read trace file");
  return LoadTraceString(text.str(), path, rate_hz);
}

}  // namespace handjog::hand
