#include "hand/trace_script.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string_view>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "config/yaml_reader.h"
#include "core/errors.h"

namespace handjog::hand {

namespace {

std::string Num(double x) { return FormatNumber(x); }

using config::LineOf;
using config::Quote;
using Parser = config::YamlReader;
using Fields = config::YamlFields;

const char* SideName(HandSide side) { return side == HandSide::kLeft ? "left" : "right"; }

// a time inside the trace, [0, duration]
double TimeIn(const Parser& p, const YAML::Node& n, const std::string& name, double duration_s) {
  const double v = p.Number(n, name);
  if (v < 0.0 || v > duration_s)
    p.Fail(n, name + " " + Num(v) + " is outside the trace's [0, " + Num(duration_s) + "]");
  return v;
}

// "left" | "right" | "both" (or only the first two)
std::array<bool, 2> ParseHands(const Parser& p, const YAML::Node& n, const std::string& name,
                               bool allow_both) {
  const std::string s = p.Name(n, name);
  if (s == "left") return {true, false};
  if (s == "right") return {false, true};
  if (s == "both" && allow_both) return {true, true};
  p.Fail(n, "unknown hand '" + s + "' (expected " +
                (allow_both ? "left, right or both" : "left or right") + ")");
}

FingerType ParseFinger(const Parser& p, const YAML::Node& n, bool allow_thumb = false) {
  const std::string s = p.Name(n, "finger");
  if (s == "thumb" && allow_thumb) return FingerType::kThumb;
  if (s == "index") return FingerType::kIndex;
  if (s == "middle") return FingerType::kMiddle;
  if (s == "ring") return FingerType::kRing;
  if (s == "pinky") return FingerType::kPinky;
  p.Fail(n, "unknown finger '" + s + "' (expected " +
                (allow_thumb ? "thumb, " : "") + "index, middle, ring or pinky)");
}

void ParseHand(const Parser& p, const YAML::Node& node, int key_line, HandSide side,
               double duration_s, HandScript* hand) {
  const std::string name = std::string(SideName(side)) + " hand";
  const Fields f(p, node, name, {"start", "keyframes"}, {"keyframes"}, key_line);
  hand->listed = true;

  // start pose at t = 0
  const Fields start(p, f.Require("start"), name + " start", {"palm_mm", "rpy_deg"});
  PoseKey key;
  key.palm_mm = p.Vec3(start.Require("palm_mm"), "palm_mm");
  if (const YAML::Node* r = start.Find("rpy_deg")) key.rpy_deg = p.Vec3(*r, "rpy_deg");
  hand->keys.push_back(key);

  // later keys: missing fields keep the previous pose
  const YAML::Node* keyframes = f.Find("keyframes");
  if (keyframes == nullptr || keyframes->IsNull()) return;
  if (!keyframes->IsSequence()) {
    p.Fail(*keyframes, "keyframes must be a list, not " + Quote(*keyframes));
  }
  for (const YAML::Node& k : *keyframes) {
    const Fields kf(p, k, "keyframe", {"t", "palm_mm", "rpy_deg", "ease"});
    const YAML::Node& tn = kf.Require("t");
    const double t = TimeIn(p, tn, "keyframe t", duration_s);
    const double prev = hand->keys.back().t_s;
    if (!(t > prev)) {
      p.Fail(tn, "keyframe t " + Num(t) + " is not after the previous keyframe (" + Num(prev) +
                     ")");
    }
    PoseKey next = hand->keys.back();
    next.t_s = t;
    next.ease = Ease::kLinear;
    if (const YAML::Node* n = kf.Find("palm_mm")) next.palm_mm = p.Vec3(*n, "palm_mm");
    if (const YAML::Node* n = kf.Find("rpy_deg")) next.rpy_deg = p.Vec3(*n, "rpy_deg");
    if (const YAML::Node* n = kf.Find("ease")) {
      const std::string e = p.Name(*n, "ease");
      if (e == "smooth") {
        next.ease = Ease::kSmooth;
      } else if (e != "linear") {
        p.Fail(*n, "unknown ease '" + e + "' (expected linear or smooth)");
      }
    }
    hand->keys.push_back(next);
  }
}

void ParseEvent(const Parser& p, const YAML::Node& node, TraceScript* script) {
  const double duration = script->duration_s;
  const Fields f(p, node, "event",
                 {"t", "until", "clap", "fist", "tap", "thumb_shift", "pinch", "lost", "jitter",
                  "spikes", "ghost_finger", "nan", "absurd", "swap_hands", "duplicate",
                  "reorder", "extra_hand", "malformed"},
                 {"clap", "swap_hands", "duplicate", "reorder", "malformed"});
  const YAML::Node& tn = f.Require("t");
  const double t = TimeIn(p, tn, "event t", duration);

  // exactly one kind per event
  constexpr std::string_view kKinds[] = {
      "clap",   "fist",       "tap",       "thumb_shift", "pinch",      "lost",
      "jitter", "spikes",     "ghost_finger", "nan",     "absurd",     "swap_hands",
      "duplicate", "reorder", "extra_hand", "malformed"};
  std::string_view kind;
  const YAML::Node* value = nullptr;
  for (const std::string_view k : kKinds) {
    const YAML::Node* n = f.Find(k);
    if (n == nullptr) continue;
    if (value != nullptr) {
      p.Fail(f.line(), "event has both '" + std::string(kind) + "' and '" + std::string(k) +
                           "'; give one kind per event");
    }
    kind = k;
    value = n;
  }
  if (value == nullptr) {
    p.Fail(f.line(),
           "event needs one of: clap, fist, tap, thumb_shift, pinch, lost, jitter, spikes, "
           "ghost_finger, nan, absurd, swap_hands, duplicate, reorder, extra_hand, malformed");
  }
  const YAML::Node* until = f.Find("until");
  const int line = LineOf(tn);

  // a listed hand for every hand an event names
  const auto require_listed = [&](const std::array<bool, 2>& hands, const YAML::Node& at) {
    for (int s = 0; s < 2; ++s) {
      if (hands[s] && !script->hands[s].listed) {
        p.Fail(at, std::string(kind) + " names the " + SideName(static_cast<HandSide>(s)) +
                       " hand, which is not in hands");
      }
    }
  };

  // clap and tap: instants with their own parameters
  if (kind == "clap" || kind == "tap") {
    if (until != nullptr) {
      p.Fail(*until, "'until' does not apply to a " + std::string(kind));
    }
    if (kind == "clap") {
      const Fields cf(p, *value, "clap", {"approach_s", "gap_mm"}, {}, f.KeyLine("clap"));
      Clap clap;
      clap.t_s = t;
      clap.line = line;
      if (const YAML::Node* n = cf.Find("approach_s")) {
        clap.approach_s = p.Positive(*n, "approach_s");
      }
      if (const YAML::Node* n = cf.Find("gap_mm")) clap.gap_mm = p.NonNegative(*n, "gap_mm");
      script->claps.push_back(clap);
      return;
    }
    const Fields tf(p, *value, "tap", {"hand", "finger", "duration_s"});
    StateEvent e;
    e.kind = EventKind::kTap;
    e.line = line;
    const YAML::Node& hn = tf.Require("hand");
    e.hands = ParseHands(p, hn, "hand", false);
    require_listed(e.hands, hn);
    e.finger = ParseFinger(p, tf.Require("finger"));
    double d = 0.15;
    if (const YAML::Node* n = tf.Find("duration_s")) d = p.Positive(*n, "duration_s");
    e.start_ns = SecondsToNs(t);
    e.end_ns = e.start_ns + SecondsToNs(d);
    script->events.push_back(e);
    return;
  }

  // frame artefacts at one instant: the frame at or after t
  if (kind == "duplicate" || kind == "reorder" || kind == "malformed") {
    if (until != nullptr) p.Fail(*until, "'until' does not apply to " + std::string(kind));
    (void)Fields(p, *value, std::string(kind), {}, {}, f.KeyLine(kind));
    StateEvent e;
    e.line = line;
    e.kind = kind == "duplicate" ? EventKind::kDuplicate
             : kind == "reorder" ? EventKind::kReorder
                                 : EventKind::kMalformed;
    e.start_ns = e.end_ns = SecondsToNs(t);
    script->events.push_back(e);
    return;
  }

  // artefacts with parameters, held on [t, until)
  if (kind == "jitter" || kind == "spikes" || kind == "ghost_finger" || kind == "extra_hand" ||
      kind == "swap_hands") {
    StateEvent e;
    e.line = line;
    if (until == nullptr) p.Fail(f.line(), std::string(kind) + " needs 'until'");
    const double u = TimeIn(p, *until, "until", duration);
    if (!(u > t)) p.Fail(*until, "until " + Num(u) + " is not after t " + Num(t));
    e.start_ns = SecondsToNs(t);
    e.end_ns = SecondsToNs(u);
    if (kind == "jitter") {
      const Fields jf(p, *value, "jitter", {"hand", "sigma_mm"});
      e.kind = EventKind::kJitter;
      const YAML::Node& hn = jf.Require("hand");
      e.hands = ParseHands(p, hn, "hand", true);
      require_listed(e.hands, hn);
      e.amount_mm = p.Positive(jf.Require("sigma_mm"), "sigma_mm");
    } else if (kind == "spikes") {
      const Fields sf(p, *value, "spikes", {"hand", "count", "magnitude_mm"});
      e.kind = EventKind::kSpikes;
      const YAML::Node& hn = sf.Require("hand");
      e.hands = ParseHands(p, hn, "hand", true);
      require_listed(e.hands, hn);
      e.count = 1;
      if (const YAML::Node* n = sf.Find("count")) e.count = p.Integer(*n, "count", 1, 100000);
      e.amount_mm = 100.0;
      if (const YAML::Node* n = sf.Find("magnitude_mm")) e.amount_mm = p.Positive(*n, "magnitude_mm");
    } else if (kind == "ghost_finger") {
      const Fields gf(p, *value, "ghost_finger", {"hand", "finger", "tip_mm"}, {}, f.KeyLine(kind));
      e.kind = EventKind::kGhostFinger;
      const YAML::Node& hn = gf.Require("hand");
      e.hands = ParseHands(p, hn, "hand", false);
      require_listed(e.hands, hn);
      e.finger = ParseFinger(p, gf.Require("finger"), true);
      e.point_mm = p.Vec3(gf.Require("tip_mm"), "tip_mm");
    } else if (kind == "extra_hand") {
      const Fields xf(p, *value, "extra_hand", {"palm_mm"}, {}, f.KeyLine(kind));
      e.kind = EventKind::kExtraHand;
      e.point_mm = p.Vec3(xf.Require("palm_mm"), "palm_mm");
    } else {
      (void)Fields(p, *value, "swap_hands", {}, {}, f.KeyLine(kind));
      e.kind = EventKind::kSwapHands;
    }
    script->events.push_back(e);
    return;
  }

  // the rest: a hand state held on [t, until) (nan and absurd: one frame without until)
  StateEvent e;
  e.line = line;
  if (kind == "fist") e.kind = EventKind::kFist;
  if (kind == "thumb_shift") e.kind = EventKind::kThumbShift;
  if (kind == "pinch") e.kind = EventKind::kPinch;
  if (kind == "lost") e.kind = EventKind::kLost;
  if (kind == "nan") e.kind = EventKind::kNan;
  if (kind == "absurd") e.kind = EventKind::kAbsurd;
  e.hands = ParseHands(p, *value, std::string(kind), true);
  require_listed(e.hands, *value);
  if (until == nullptr && (kind == "nan" || kind == "absurd")) {
    e.start_ns = e.end_ns = SecondsToNs(t);
    script->events.push_back(e);
    return;
  }
  if (until == nullptr) p.Fail(f.line(), std::string(kind) + " needs 'until'");
  const double u = TimeIn(p, *until, "until", duration);
  if (!(u > t)) p.Fail(*until, "until " + Num(u) + " is not after t " + Num(t));
  e.start_ns = SecondsToNs(t);
  e.end_ns = SecondsToNs(u);
  script->events.push_back(e);
}

// claps: both hands there and far enough apart, windows disjoint
void CheckClaps(const Parser& p, TraceScript* script) {
  std::stable_sort(script->claps.begin(), script->claps.end(),
                   [](const Clap& a, const Clap& b) { return a.t_s < b.t_s; });
  for (std::size_t i = 0; i < script->claps.size(); ++i) {
    const Clap& c = script->claps[i];
    const std::string at = "clap at t " + Num(c.t_s);
    for (int s = 0; s < 2; ++s) {
      const char* side = SideName(static_cast<HandSide>(s));
      if (!script->hands[s].listed) {
        p.Fail(c.line, at + " needs both hands, but the trace has no " + side + " hand");
      }
      const TimeNs t_ns = SecondsToNs(c.t_s);
      for (const StateEvent& e : script->events) {
        if (e.kind == EventKind::kLost && e.hands[s] && e.start_ns <= t_ns && t_ns < e.end_ns) {
          p.Fail(c.line, at + " needs both hands, but the " + side + " hand is lost then (line " +
                             std::to_string(e.line) + ")");
        }
      }
    }
    const double dist = (SamplePalm(script->hands[1], c.t_s).palm_mm -
                         SamplePalm(script->hands[0], c.t_s).palm_mm)
                            .norm();
    if (!(dist > c.gap_mm)) {
      p.Fail(c.line, at + ": the palms are " + Num(dist) + " mm apart, not more than gap_mm " +
                         Num(c.gap_mm));
    }
    if (i > 0) {
      const Clap& prev = script->claps[i - 1];
      if (c.t_s - c.approach_s < prev.t_s + prev.approach_s) {
        p.Fail(c.line, at + " overlaps the clap at t " + Num(prev.t_s) + " (line " +
                           std::to_string(prev.line) +
                           "): their approach windows must not overlap");
      }
    }
  }
}

}  // namespace

TraceScript ParseTraceScript(const std::string& yaml, const std::string& origin) {
  const Parser p(origin);
  TraceScript script;
  script.origin = origin;

  // the document
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    p.Fail(e.mark.is_null() ? 0 : e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) {
    p.Fail(std::max(1, LineOf(root)), "a trace must be a YAML mapping, not " + Quote(root));
  }
  const Fields top(p, root, "the trace",
                   {"version", "rate_hz", "duration_s", "seed", "noise", "hands", "events"},
                   {"noise", "hands", "events"});

  // header
  const YAML::Node& version = top.Require("version");
  const double v = p.Number(version, "version");
  if (v != 1.0) p.Fail(version, "version must be 1, not " + version.Scalar());
  const YAML::Node& duration = top.Require("duration_s");
  script.duration_s = p.Positive(duration, "duration_s");
  script.duration_line = LineOf(duration);
  if (const YAML::Node* n = top.Find("rate_hz")) script.rate_hz = p.Positive(*n, "rate_hz");
  if (const YAML::Node* n = top.Find("seed")) {
    const std::string s = n->IsScalar() ? n->Scalar() : std::string();
    const auto r = std::from_chars(s.data(), s.data() + s.size(), script.seed);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
      p.Fail(*n, "seed must be a non-negative integer, not " + Quote(*n));
    }
  }
  if (const YAML::Node* n = top.Find("noise")) {
    const Fields nf(p, *n, "noise", {"position_mm"}, {}, top.KeyLine("noise"));
    if (const YAML::Node* s = nf.Find("position_mm")) {
      script.noise_position_mm = p.NonNegative(*s, "position_mm");
    }
  }

  // hands before events: events name hands
  if (const YAML::Node* n = top.Find("hands")) {
    const Fields hf(p, *n, "hands", {"left", "right"}, {"left", "right"}, top.KeyLine("hands"));
    if (const YAML::Node* h = hf.Find("left")) {
      ParseHand(p, *h, hf.KeyLine("left"), HandSide::kLeft, script.duration_s, &script.hands[0]);
    }
    if (const YAML::Node* h = hf.Find("right")) {
      ParseHand(p, *h, hf.KeyLine("right"), HandSide::kRight, script.duration_s,
                &script.hands[1]);
    }
  }
  if (const YAML::Node* n = top.Find("events")) {
    if (!n->IsNull()) {
      if (!n->IsSequence()) p.Fail(*n, "events must be a list, not " + Quote(*n));
      for (const YAML::Node& e : *n) ParseEvent(p, e, &script);
    }
  }
  CheckClaps(p, &script);
  return script;
}

PalmSample SamplePalm(const HandScript& hand, double t_s) {
  PalmSample out;
  if (hand.keys.empty()) return out;

  // hold the last pose after the last key
  const auto next = std::upper_bound(hand.keys.begin(), hand.keys.end(), t_s,
                                     [](double t, const PoseKey& k) { return t < k.t_s; });
  if (next == hand.keys.end()) {
    out.palm_mm = hand.keys.back().palm_mm;
    out.rpy_deg = hand.keys.back().rpy_deg;
    return out;
  }
  if (next == hand.keys.begin()) {
    out.palm_mm = next->palm_mm;
    out.rpy_deg = next->rpy_deg;
    return out;
  }

  // inside [a.t, b.t): s = ease(u), pose = (1 - s) a + s b, exact at both ends
  const PoseKey& a = *(next - 1);
  const PoseKey& b = *next;
  const double dt = b.t_s - a.t_s;
  const double u = (t_s - a.t_s) / dt;
  double s = u;
  double ds_du = 1.0;
  if (b.ease == Ease::kSmooth) {
    s = u * u * (3.0 - 2.0 * u);
    ds_du = 6.0 * u * (1.0 - u);
  }
  out.palm_mm = (1.0 - s) * a.palm_mm + s * b.palm_mm;
  out.velocity_mm_s = (b.palm_mm - a.palm_mm) * (ds_du / dt);
  out.rpy_deg = (1.0 - s) * a.rpy_deg + s * b.rpy_deg;
  return out;
}

}  // namespace handjog::hand
