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
#include "hand/trace.h"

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

// A point over the tracker (mm): anything past 2 m is no hand a tracker sees, and
// far past what the mapping and the filters were made for.
constexpr double kMaxPointMm = 2000.0;
// An orientation (deg): a turn or two either way is as far as a script needs.
constexpr double kMaxAngleDeg = 720.0;

Vector3d Bounded(const Parser& p, const YAML::Node& n, const std::string& name, double max_abs,
                 const char* unit) {
  const Vector3d v = p.Vec3(n, name);
  if (v.cwiseAbs().maxCoeff() > max_abs)
    p.Fail(n, name + " [" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + "] is outside +-" +
                  Num(max_abs) + " " + unit);
  return v;
}
Vector3d PointMm(const Parser& p, const YAML::Node& n, const std::string& name) {
  return Bounded(p, n, name, kMaxPointMm, "mm");
}
Vector3d AnglesDeg(const Parser& p, const YAML::Node& n, const std::string& name) {
  return Bounded(p, n, name, kMaxAngleDeg, "deg");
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
  key.palm_mm = PointMm(p, start.Require("palm_mm"), "palm_mm");
  if (const YAML::Node* r = start.Find("rpy_deg")) key.rpy_deg = AnglesDeg(p, *r, "rpy_deg");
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
    if (const YAML::Node* n = kf.Find("palm_mm")) next.palm_mm = PointMm(p, *n, "palm_mm");
    if (const YAML::Node* n = kf.Find("rpy_deg")) next.rpy_deg = AnglesDeg(p, *n, "rpy_deg");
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

// How an event kind takes its time.
enum class Timing : std::uint8_t {
  kClap,          // an instant with its approach window, kept in TraceScript::claps
  kInstant,       // an instant of its own length ('until' does not apply)
  kFrame,         // the one frame at or after t ('until' does not apply)
  kHeld,          // [t, until): 'until' required, read before the kind's value
  kState,         // [t, until): 'until' required, read after the hands it names
  kStateOrFrame,  // as kState, or the one frame at or after t without 'until'
};

// What a kind's value is read with.
struct EventArgs {
  const Parser& p;
  const Fields& f;         // the event's mapping
  TraceScript* script;
  std::string_view key;    // the kind's key
  double t = 0.0;          // s
  int line = 0;
};

// a listed hand for every hand an event names
void RequireListed(const EventArgs& a, const std::array<bool, 2>& hands, const YAML::Node& at) {
  for (int s = 0; s < 2; ++s) {
    if (hands[s] && !a.script->hands[s].listed) {
      a.p.Fail(at, std::string(a.key) + " names the " + SideName(static_cast<HandSide>(s)) +
                       " hand, which is not in hands");
    }
  }
}

void ParseClap(const EventArgs& a, const YAML::Node& value, StateEvent*) {
  const Fields cf(a.p, value, "clap", {"approach_s", "gap_mm"}, {}, a.f.KeyLine("clap"));
  Clap clap;
  clap.t_s = a.t;
  clap.line = a.line;
  if (const YAML::Node* n = cf.Find("approach_s")) clap.approach_s = a.p.Positive(*n, "approach_s");
  if (const YAML::Node* n = cf.Find("gap_mm")) clap.gap_mm = a.p.NonNegative(*n, "gap_mm");
  a.script->claps.push_back(clap);
}

void ParseTap(const EventArgs& a, const YAML::Node& value, StateEvent* e) {
  const Fields tf(a.p, value, "tap", {"hand", "finger", "duration_s"});
  const YAML::Node& hn = tf.Require("hand");
  e->hands = ParseHands(a.p, hn, "hand", false);
  RequireListed(a, e->hands, hn);
  e->finger = ParseFinger(a.p, tf.Require("finger"));
  double d = 0.15;
  if (const YAML::Node* n = tf.Find("duration_s")) d = a.p.Positive(*n, "duration_s");
  e->start_ns = SecondsToNs(a.t);
  e->end_ns = e->start_ns + SecondsToNs(d);
}

// a kind without parameters: an empty value
void ParseNoValue(const EventArgs& a, const YAML::Node& value, StateEvent*) {
  (void)Fields(a.p, value, std::string(a.key), {}, {}, a.f.KeyLine(a.key));
}

void ParseJitter(const EventArgs& a, const YAML::Node& value, StateEvent* e) {
  const Fields jf(a.p, value, "jitter", {"hand", "sigma_mm"});
  const YAML::Node& hn = jf.Require("hand");
  e->hands = ParseHands(a.p, hn, "hand", true);
  RequireListed(a, e->hands, hn);
  e->amount_mm = a.p.Positive(jf.Require("sigma_mm"), "sigma_mm");
}

void ParseSpikes(const EventArgs& a, const YAML::Node& value, StateEvent* e) {
  const Fields sf(a.p, value, "spikes", {"hand", "count", "magnitude_mm"});
  const YAML::Node& hn = sf.Require("hand");
  e->hands = ParseHands(a.p, hn, "hand", true);
  RequireListed(a, e->hands, hn);
  e->count = 1;
  if (const YAML::Node* n = sf.Find("count")) e->count = a.p.Integer(*n, "count", 1, 100000);
  e->amount_mm = 100.0;
  if (const YAML::Node* n = sf.Find("magnitude_mm"))
    e->amount_mm = a.p.Positive(*n, "magnitude_mm");
}

void ParseGhostFinger(const EventArgs& a, const YAML::Node& value, StateEvent* e) {
  const Fields gf(a.p, value, "ghost_finger", {"hand", "finger", "tip_mm"}, {}, a.f.KeyLine(a.key));
  const YAML::Node& hn = gf.Require("hand");
  e->hands = ParseHands(a.p, hn, "hand", false);
  RequireListed(a, e->hands, hn);
  e->finger = ParseFinger(a.p, gf.Require("finger"), true);
  e->point_mm = PointMm(a.p, gf.Require("tip_mm"), "tip_mm");
}

void ParseExtraHand(const EventArgs& a, const YAML::Node& value, StateEvent* e) {
  const Fields xf(a.p, value, "extra_hand", {"palm_mm"}, {}, a.f.KeyLine(a.key));
  e->point_mm = PointMm(a.p, xf.Require("palm_mm"), "palm_mm");
}

// a hand state's value: the hands it holds for (left, right or both)
void ParseStateHands(const EventArgs& a, const YAML::Node& value, StateEvent* e) {
  e->hands = ParseHands(a.p, value, std::string(a.key), true);
  RequireListed(a, e->hands, value);
}

struct EventKindRow {
  std::string_view key;
  EventKind kind;        // of the StateEvent (a clap is none: kept apart)
  Timing timing;
  void (*parse)(const EventArgs& a, const YAML::Node& value, StateEvent* e);
};

// every event kind, in the order messages list them (traces/README.md)
constexpr EventKindRow kEventKinds[] = {
    {"clap", EventKind::kFist, Timing::kClap, ParseClap},
    {"fist", EventKind::kFist, Timing::kState, ParseStateHands},
    {"tap", EventKind::kTap, Timing::kInstant, ParseTap},
    {"thumb_shift", EventKind::kThumbShift, Timing::kState, ParseStateHands},
    {"pinch", EventKind::kPinch, Timing::kState, ParseStateHands},
    {"lost", EventKind::kLost, Timing::kState, ParseStateHands},
    {"jitter", EventKind::kJitter, Timing::kHeld, ParseJitter},
    {"spikes", EventKind::kSpikes, Timing::kHeld, ParseSpikes},
    {"ghost_finger", EventKind::kGhostFinger, Timing::kHeld, ParseGhostFinger},
    {"nan", EventKind::kNan, Timing::kStateOrFrame, ParseStateHands},
    {"absurd", EventKind::kAbsurd, Timing::kStateOrFrame, ParseStateHands},
    {"swap_hands", EventKind::kSwapHands, Timing::kHeld, ParseNoValue},
    {"duplicate", EventKind::kDuplicate, Timing::kFrame, ParseNoValue},
    {"reorder", EventKind::kReorder, Timing::kFrame, ParseNoValue},
    {"extra_hand", EventKind::kExtraHand, Timing::kHeld, ParseExtraHand},
    {"malformed", EventKind::kMalformed, Timing::kFrame, ParseNoValue},
};

// [t, until) of an event that needs 'until'
void ReadUntil(const EventArgs& a, const YAML::Node* until, StateEvent* e) {
  if (until == nullptr) a.p.Fail(a.f.line(), std::string(a.key) + " needs 'until'");
  const double u = TimeIn(a.p, *until, "until", a.script->duration_s);
  if (!(u > a.t)) a.p.Fail(*until, "until " + Num(u) + " is not after t " + Num(a.t));
  e->start_ns = SecondsToNs(a.t);
  e->end_ns = SecondsToNs(u);
}

void ParseEvent(const Parser& p, const YAML::Node& node, TraceScript* script) {
  // t, until and kEventKinds' keys in its order (tests/hand/trace_errors_test.cc
  // checks both messages), then the kinds whose value may be left empty
  const Fields f(p, node, "event",
                 {"t", "until", "clap", "fist", "tap", "thumb_shift", "pinch", "lost", "jitter",
                  "spikes", "ghost_finger", "nan", "absurd", "swap_hands", "duplicate",
                  "reorder", "extra_hand", "malformed"},
                 {"clap", "swap_hands", "duplicate", "reorder", "malformed"});
  const YAML::Node& tn = f.Require("t");
  const double t = TimeIn(p, tn, "event t", script->duration_s);

  // exactly one kind per event
  const EventKindRow* row = nullptr;
  const YAML::Node* value = nullptr;
  for (const EventKindRow& k : kEventKinds) {
    const YAML::Node* n = f.Find(k.key);
    if (n == nullptr) continue;
    if (value != nullptr) {
      p.Fail(f.line(), "event has both '" + std::string(row->key) + "' and '" + std::string(k.key) +
                           "'; give one kind per event");
    }
    row = &k;
    value = n;
  }
  if (value == nullptr) {
    std::string kinds;
    for (const EventKindRow& k : kEventKinds)
      kinds += (kinds.empty() ? "" : ", ") + std::string(k.key);
    p.Fail(f.line(), "event needs one of: " + kinds);
  }
  const YAML::Node* until = f.Find("until");
  const EventArgs args{p, f, script, row->key, t, LineOf(tn)};

  // when it holds: what 'until' means for the kind, before its value
  StateEvent e;
  e.kind = row->kind;
  e.line = args.line;
  const std::string key(row->key);
  switch (row->timing) {
    case Timing::kClap:
    case Timing::kInstant:
      if (until != nullptr) p.Fail(*until, "'until' does not apply to a " + key);
      break;
    case Timing::kFrame:
      if (until != nullptr) p.Fail(*until, "'until' does not apply to " + key);
      e.start_ns = e.end_ns = SecondsToNs(t);
      break;
    case Timing::kHeld:
      ReadUntil(args, until, &e);
      break;
    case Timing::kState:
    case Timing::kStateOrFrame:
      break;
  }
  // the kind's own value
  row->parse(args, *value, &e);
  if (row->timing == Timing::kClap) return;
  // hand states: 'until' after the hands (nan and absurd: one frame without it)
  if (row->timing == Timing::kStateOrFrame && until == nullptr) {
    e.start_ns = e.end_ns = SecondsToNs(t);
  } else if (row->timing == Timing::kState || row->timing == Timing::kStateOrFrame) {
    ReadUntil(args, until, &e);
  }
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
  if (script.duration_s > kMaxTraceDurationS)
    p.Fail(duration, "duration_s " + Num(script.duration_s) + " is longer than the " +
                         Num(kMaxTraceDurationS) + " s a trace may last");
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
