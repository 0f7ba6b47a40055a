#include "hand/leap_frame_parser.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace handjog::hand {

namespace {

using Json = nlohmann::json;

// a rejected message: thrown inside the parser only, caught by Parse
struct Reject {
  LeapDrop reason;
  std::string detail;
};

[[noreturn]] void Drop(LeapDrop reason, std::string detail) {
  throw Reject{reason, std::move(detail)};
}

const Json& Require(const Json& obj, const char* key, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) Drop(LeapDrop::kMissingField, where + key + " is missing");
  return *it;
}

const Json* Optional(const Json& obj, const char* key) {
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

// a finite number; null is what JavaScript's JSON.stringify writes for NaN
double Number(const Json& j, const std::string& what) {
  if (j.is_null()) Drop(LeapDrop::kNonFinite, what + " is null (a NaN)");
  if (!j.is_number()) Drop(LeapDrop::kWrongType, what + " is not a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) Drop(LeapDrop::kNonFinite, what + " is not finite");
  return v;
}

// an integral number (ids, timestamps) that fits in int64
std::int64_t Integer(const Json& j, const std::string& what) {
  if (j.is_number_integer()) return j.get<std::int64_t>();
  if (j.is_number_unsigned()) {
    const auto u = j.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
      Drop(LeapDrop::kAbsurd, what + " is too large");
    return static_cast<std::int64_t>(u);
  }
  const double v = Number(j, what);
  if (v != std::floor(v)) Drop(LeapDrop::kWrongType, what + " is not an integer");
  if (!(std::fabs(v) < 9.0e18)) Drop(LeapDrop::kAbsurd, what + " is too large");
  return static_cast<std::int64_t>(v);
}

Vector3d Triple(const Json& j, const std::string& what) {
  if (j.is_null()) Drop(LeapDrop::kNonFinite, what + " is null (a NaN)");
  if (!j.is_array() || j.size() != 3) Drop(LeapDrop::kWrongType, what + " is not [x, y, z]");
  return Vector3d(Number(j[0], what + "[0]"), Number(j[1], what + "[1]"),
                  Number(j[2], what + "[2]"));
}

// a position in mm within 2 m of the device, returned in m
Vector3d Position(const Json& j, const std::string& what) {
  const Vector3d mm = Triple(j, what);
  if (!(mm.norm() <= kLeapMaxDistanceMm))
    Drop(LeapDrop::kAbsurd, what + " is " + std::to_string(mm.norm()) +
                                " mm from the device (more than 2 m)");
  return mm / 1000.0;
}

double Strength(const Json& j, const std::string& what) {
  const double v = Number(j, what);
  if (v < 0.0 || v > 1.0) Drop(LeapDrop::kAbsurd, what + " is outside [0, 1]");
  return v;
}

bool Boolean(const Json& j, const std::string& what) {
  if (!j.is_boolean()) Drop(LeapDrop::kWrongType, what + " is not true or false");
  return j.get<bool>();
}

// a parse error at a NaN / Infinity token is a non-finite number, not garbage
bool HasNonFiniteToken(std::string_view text) {
  for (const std::string_view token : {"NaN", "Infinity", "inf", "nan"}) {
    for (std::size_t at = text.find(token); at != std::string_view::npos;
         at = text.find(token, at + 1)) {
      // preceded (after blanks) by a character that starts a value
      std::size_t i = at;
      while (i > 0 && (text[i - 1] == ' ' || text[i - 1] == '-' || text[i - 1] == '+')) --i;
      if (i > 0 && (text[i - 1] == ':' || text[i - 1] == ',' || text[i - 1] == '['))
        return true;
    }
  }
  return false;
}

}  // namespace

const char* LeapDropName(LeapDrop reason) {
  switch (reason) {
    case LeapDrop::kMalformedJson: return "malformed_json";
    case LeapDrop::kMissingField: return "missing_field";
    case LeapDrop::kWrongType: return "wrong_type";
    case LeapDrop::kNonFinite: return "non_finite";
    case LeapDrop::kAbsurd: return "absurd";
    case LeapDrop::kRepeated: return "repeated";
    case LeapDrop::kOutOfOrder: return "out_of_order";
    case LeapDrop::kTooManyHands: return "too_many_hands";
    case LeapDrop::kInconsistent: return "inconsistent";
  }
  return "unknown";
}

long LeapFrameParser::dropped() const {
  long n = 0;
  for (const long d : drops_) n += d;
  return n;
}

void LeapFrameParser::Reset() {
  has_last_ = false;
  last_id_ = 0;
  last_timestamp_us_ = 0;
  last_ = LeapFrame{};
  time_visible_unit_ = 0;
}

LeapParseResult LeapFrameParser::Parse(std::string_view message, LeapFrame* out) {
  LeapParseResult result;
  try {
    // one JSON object
    Json j;
    try {
      j = Json::parse(message.begin(), message.end());
    } catch (const Json::out_of_range& e) {
      if (e.id == 406) Drop(LeapDrop::kNonFinite, "a number too large for a double");
      Drop(LeapDrop::kMalformedJson, e.what());
    } catch (const Json::exception& e) {
      if (HasNonFiniteToken(message)) Drop(LeapDrop::kNonFinite, "a NaN or Infinity token");
      Drop(LeapDrop::kMalformedJson, e.what());
    }
    if (!j.is_object()) Drop(LeapDrop::kMalformedJson, "the message is not a JSON object");

    // the version message and device events are not frames
    if (const Json* v = Optional(j, "version"); v != nullptr && !j.contains("hands")) {
      result.kind = LeapMessageKind::kVersion;
      result.version = static_cast<int>(Integer(*v, "version"));
      if (const Json* s = Optional(j, "serviceVersion"); s != nullptr && s->is_string())
        result.service_version = s->get<std::string>();
      return result;
    }
    if (j.contains("event") && !j.contains("hands")) {
      result.kind = LeapMessageKind::kEvent;
      return result;
    }

    // the frame's header: ids and timestamps strictly increase
    LeapFrame f;
    const std::int64_t id = Integer(Require(j, "id", ""), "id");
    const std::int64_t ts_us = Integer(Require(j, "timestamp", ""), "timestamp");
    const Json& hands = Require(j, "hands", "");
    const Json& pointables = Require(j, "pointables", "");
    if (!hands.is_array()) Drop(LeapDrop::kWrongType, "hands is not a list");
    if (!pointables.is_array()) Drop(LeapDrop::kWrongType, "pointables is not a list");
    if (const Json* r = Optional(j, "currentFrameRate")) {
      f.frame_rate_hz = Number(*r, "currentFrameRate");
    }
    if (hands.size() > 2)
      Drop(LeapDrop::kTooManyHands, std::to_string(hands.size()) + " hands (at most 2)");
    if (std::fabs(static_cast<double>(ts_us)) > 9.0e12)  // ~104 days of us in ns
      Drop(LeapDrop::kAbsurd, "timestamp " + std::to_string(ts_us) + " us is out of range");
    f.frame.id = id;
    f.frame.timestamp = ts_us * 1000;

    // the hands, each in the slot its type names
    std::array<std::int32_t, 2> hand_ids{};
    for (std::size_t i = 0; i < hands.size(); ++i) {
      const Json& h = hands[i];
      const std::string at = "hands[" + std::to_string(i) + "].";
      if (!h.is_object()) Drop(LeapDrop::kWrongType, at.substr(0, at.size() - 1) + " is not an object");
      const Json& type = Require(h, "type", at);
      if (!type.is_string()) Drop(LeapDrop::kWrongType, at + "type is not a string");
      const std::string& ts = type.get_ref<const std::string&>();
      int s = -1;
      if (ts == "left") s = static_cast<int>(HandSide::kLeft);
      if (ts == "right") s = static_cast<int>(HandSide::kRight);
      if (s < 0) Drop(LeapDrop::kInconsistent, at + "type '" + ts + "' is not left or right");
      Hand& hand = f.frame.hands[s];
      if (hand.present) Drop(LeapDrop::kInconsistent, "two " + ts + " hands");
      const std::int64_t hid = Integer(Require(h, "id", at), at + "id");
      if (hid < std::numeric_limits<std::int32_t>::min() ||
          hid > std::numeric_limits<std::int32_t>::max())
        Drop(LeapDrop::kAbsurd, at + "id is out of range");
      hand.present = true;
      hand.id = static_cast<std::int32_t>(hid);
      hand_ids[s] = hand.id;
      hand.palm_position = Position(Require(h, "palmPosition", at), at + "palmPosition");
      hand.palm_normal = Triple(Require(h, "palmNormal", at), at + "palmNormal");
      hand.direction = Triple(Require(h, "direction", at), at + "direction");
      hand.grab_strength = Strength(Require(h, "grabStrength", at), at + "grabStrength");
      hand.pinch_strength = Strength(Require(h, "pinchStrength", at), at + "pinchStrength");
      if (const Json* c = Optional(h, "confidence")) {
        hand.confidence = Strength(*c, at + "confidence");
      }
      if (const Json* v = Optional(h, "palmVelocity")) {
        hand.palm_velocity = Triple(*v, at + "palmVelocity") / 1000.0;
        f.palm_velocity_given[s] = true;
      }
      if (const Json* tv = Optional(h, "timeVisible")) {
        const double v = Number(*tv, at + "timeVisible");
        if (v < 0.0) Drop(LeapDrop::kAbsurd, at + "timeVisible is negative");
        f.time_visible_s[s] = v;  // unit settled below
      }
    }
    if (f.frame.both_present() && hand_ids[0] == hand_ids[1])
      Drop(LeapDrop::kInconsistent, "both hands have id " + std::to_string(hand_ids[0]));

    // the fingers: each hand's five, once each
    std::array<std::array<bool, kFingersPerHand>, 2> seen{};
    std::array<std::array<bool, kFingersPerHand>, 2> tip_velocity_given{};
    for (std::size_t i = 0; i < pointables.size(); ++i) {
      const Json& p = pointables[i];
      const std::string at = "pointables[" + std::to_string(i) + "].";
      if (!p.is_object()) Drop(LeapDrop::kWrongType, at.substr(0, at.size() - 1) + " is not an object");
      const std::int64_t hid = Integer(Require(p, "handId", at), at + "handId");
      int s = -1;
      for (int k = 0; k < 2; ++k)
        if (f.frame.hands[k].present && hid == hand_ids[k]) s = k;
      if (s < 0) Drop(LeapDrop::kInconsistent, at + "handId " + std::to_string(hid) + " is no listed hand");
      const std::int64_t type = Integer(Require(p, "type", at), at + "type");
      if (type < 0 || type >= kFingersPerHand)
        Drop(LeapDrop::kInconsistent, at + "type " + std::to_string(type) + " is not 0..4");
      if (seen[s][type]) Drop(LeapDrop::kInconsistent, at + "finger type " + std::to_string(type) + " twice");
      seen[s][type] = true;
      Finger& finger = f.frame.hands[s].fingers[type];
      finger.tip_position = Position(Require(p, "tipPosition", at), at + "tipPosition");
      finger.direction = Triple(Require(p, "direction", at), at + "direction");
      finger.extended = Boolean(Require(p, "extended", at), at + "extended");
      if (const Json* v = Optional(p, "tipVelocity")) {
        f.tip_velocity[s][type] = Triple(*v, at + "tipVelocity") / 1000.0;
        tip_velocity_given[s][type] = true;
      }
    }
    for (int s = 0; s < 2; ++s) {
      if (!f.frame.hands[s].present) continue;
      for (int k = 0; k < kFingersPerHand; ++k)
        if (!seen[s][k])
          Drop(LeapDrop::kMissingField, std::string(s == 0 ? "left" : "right") +
                                            " hand has no pointable of type " + std::to_string(k));
    }

    // strictly increasing against the last accepted frame (checked last: a frame
    // that fails any other check must not count as out of order)
    if (has_last_) {
      if (id == last_id_) Drop(LeapDrop::kRepeated, "id " + std::to_string(id) + " repeated");
      if (id < last_id_)
        Drop(LeapDrop::kOutOfOrder, "id " + std::to_string(id) + " after " + std::to_string(last_id_));
      if (ts_us == last_timestamp_us_)
        Drop(LeapDrop::kRepeated, "timestamp " + std::to_string(ts_us) + " repeated");
      if (ts_us < last_timestamp_us_)
        Drop(LeapDrop::kOutOfOrder, "timestamp " + std::to_string(ts_us) + " after " +
                                        std::to_string(last_timestamp_us_));
    }

    // what the message left out, by differences against the last accepted frame
    const double dt = has_last_ ? NsToSeconds(f.frame.timestamp - last_.frame.timestamp) : 0.0;
    for (int s = 0; s < 2; ++s) {
      Hand& hand = f.frame.hands[s];
      if (!hand.present) continue;
      const Hand& prev = last_.frame.hands[s];
      const bool same = has_last_ && prev.present && prev.id == hand.id && dt > 0.0;
      if (!f.palm_velocity_given[s] && same)
        hand.palm_velocity = (hand.palm_position - prev.palm_position) / dt;
      for (int k = 0; k < kFingersPerHand; ++k) {
        if (!tip_velocity_given[s][k] && same)
          f.tip_velocity[s][k] = (hand.fingers[k].tip_position - prev.fingers[k].tip_position) / dt;
      }

      // timeVisible: seconds, or microseconds when it grows a million times faster
      // than the clock or is too large for seconds
      double& tv = f.time_visible_s[s];
      if (tv < 0.0) continue;
      if (time_visible_unit_ == 0) {
        const double prev_tv = last_.time_visible_s[s];
        if (tv > 1.0e5) {
          time_visible_unit_ = 2;
        } else if (same && prev_tv >= 0.0 && tv > prev_tv) {
          const double rate = (tv - prev_tv) / dt;
          if (rate > 1.0e3) time_visible_unit_ = 2;
          if (rate > 0.1 && rate < 10.0) time_visible_unit_ = 1;
        }
      }
      if (time_visible_unit_ == 2) tv *= 1e-6;
    }
    // the raw value of the last frame stays comparable with the next one
    LeapFrame kept = f;
    if (time_visible_unit_ == 2)
      for (int s = 0; s < 2; ++s)
        if (kept.time_visible_s[s] >= 0.0) kept.time_visible_s[s] *= 1e6;

    has_last_ = true;
    last_id_ = id;
    last_timestamp_us_ = ts_us;
    last_ = kept;
    ++frames_;
    *out = f;
    result.kind = LeapMessageKind::kFrame;
    return result;
  } catch (const Reject& r) {
    result.kind = LeapMessageKind::kDropped;
    result.drop = r.reason;
    result.detail = r.detail;
  } catch (const Json::exception& e) {
    // a type nlohmann refuses that the checks above missed
    result.kind = LeapMessageKind::kDropped;
    result.drop = LeapDrop::kWrongType;
    result.detail = e.what();
  }
  ++drops_[static_cast<int>(result.drop)];
  return result;
}

}  // namespace handjog::hand
