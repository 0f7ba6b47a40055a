// LeapFrameParser: every drop reason with its exact detail, version and event
// messages, velocities by differences when the optional fields are absent,
// timeVisible in seconds or microseconds, and a round trip with FrameToLeapJson.
#include "hand/leap_frame_parser.h"

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/files.h"
#include "hand/leap_json.h"
#include "hand/trace.h"

namespace handjog::hand {
namespace {

using Json = nlohmann::json;

const std::string kTraces = handjog::testing::kRoot + "/traces/";

// frame `k` of every_primitive.yaml (both hands from k = 0) as a JSON object
Json FrameJson(std::size_t k) {
  static const Trace trace = LoadTraceFile(kTraces + "every_primitive.yaml");
  return Json::parse(FrameToLeapJson(trace.frames.at(k), 200.0));
}

// parses one message with a fresh parser (or `parser`), expecting a drop
struct Dropped {
  LeapDrop reason;
  std::string detail;
};
Dropped DropOf(const std::string& message, LeapFrameParser* parser = nullptr) {
  LeapFrameParser fresh;
  LeapFrameParser& p = parser ? *parser : fresh;
  LeapFrame out;
  const LeapParseResult r = p.Parse(message, &out);
  EXPECT_EQ(r.kind, LeapMessageKind::kDropped) << message;
  return {r.drop, r.detail};
}

#define EXPECT_DROP(message, reason_, detail_)         \
  do {                                                 \
    const Dropped d_ = DropOf(message);                \
    EXPECT_EQ(d_.reason, LeapDrop::reason_);           \
    EXPECT_EQ(d_.detail, detail_);                     \
  } while (0)

TEST(LeapFrameParserTest, ReadsAFrameWrittenByFrameToLeapJson) {
  const Trace trace = LoadTraceFile(kTraces + "every_primitive.yaml");
  const HandFrame& in = trace.frames[805];
  LeapFrameParser parser;
  LeapFrame out;
  const LeapParseResult r = parser.Parse(FrameToLeapJson(in, 200.0), &out);
  ASSERT_EQ(r.kind, LeapMessageKind::kFrame) << r.detail;
  EXPECT_EQ(out.frame.id, in.id);
  EXPECT_EQ(out.frame.timestamp, in.timestamp);  // 4.025 s: whole microseconds
  EXPECT_EQ(out.frame_rate_hz, 200.0);
  for (int s = 0; s < 2; ++s) {
    const Hand& a = in.hands[s];
    const Hand& b = out.frame.hands[s];
    ASSERT_TRUE(b.present);
    EXPECT_EQ(b.id, a.id);
    EXPECT_TRUE(out.palm_velocity_given[s]);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(b.palm_position[i], a.palm_position[i], 1e-12);  // 1e-9 mm
      EXPECT_NEAR(b.palm_velocity[i], a.palm_velocity[i], 1e-12);
      EXPECT_EQ(b.palm_normal[i], a.palm_normal[i] + 0.0);
      EXPECT_EQ(b.direction[i], a.direction[i] + 0.0);
    }
    EXPECT_EQ(b.grab_strength, a.grab_strength);
    EXPECT_EQ(b.pinch_strength, a.pinch_strength);
    for (int f = 0; f < kFingersPerHand; ++f) {
      EXPECT_EQ(b.fingers[f].extended, a.fingers[f].extended);
      EXPECT_NEAR((b.fingers[f].tip_position - a.fingers[f].tip_position).norm(), 0.0, 1e-12);
    }
  }
  EXPECT_EQ(parser.frames(), 1);
  EXPECT_EQ(parser.dropped(), 0);
}

TEST(LeapFrameParserTest, VersionAndEventMessages) {
  LeapFrameParser parser;
  LeapFrame out;
  LeapParseResult r = parser.Parse(R"({"serviceVersion": "2.3.1+33747", "version": 6})", &out);
  EXPECT_EQ(r.kind, LeapMessageKind::kVersion);
  EXPECT_EQ(r.version, 6);
  EXPECT_EQ(r.service_version, "2.3.1+33747");
  r = parser.Parse(R"({"event": {"type": "deviceEvent", "state": {"attached": true}}})", &out);
  EXPECT_EQ(r.kind, LeapMessageKind::kEvent);
  EXPECT_EQ(parser.frames(), 0);
  EXPECT_EQ(parser.dropped(), 0);
}

TEST(LeapFrameParserTest, MalformedJson) {
  const Dropped cut = DropOf(R"({"id": 1, "timestamp": 5)");
  EXPECT_EQ(cut.reason, LeapDrop::kMalformedJson);
  EXPECT_NE(cut.detail.find("parse error"), std::string::npos) << cut.detail;
  EXPECT_DROP("[1, 2, 3]", kMalformedJson, "the message is not a JSON object");
  EXPECT_DROP("", kMalformedJson, DropOf("").detail);
  EXPECT_EQ(DropOf("").reason, LeapDrop::kMalformedJson);
}

TEST(LeapFrameParserTest, MissingFields) {
  Json j = FrameJson(0);
  j.erase("timestamp");
  EXPECT_DROP(j.dump(), kMissingField, "timestamp is missing");
  j = FrameJson(0);
  j["hands"][1].erase("palmPosition");
  EXPECT_DROP(j.dump(), kMissingField, "hands[1].palmPosition is missing");
  j = FrameJson(0);
  j["pointables"][3].erase("extended");
  EXPECT_DROP(j.dump(), kMissingField, "pointables[3].extended is missing");
  // a hand without all five fingers
  j = FrameJson(0);
  j["pointables"].erase(j["pointables"].begin() + 7);  // right hand (second), type 2
  EXPECT_DROP(j.dump(), kMissingField, "right hand has no pointable of type 2");
}

TEST(LeapFrameParserTest, WrongTypes) {
  Json j = FrameJson(0);
  j["hands"] = "none";
  EXPECT_DROP(j.dump(), kWrongType, "hands is not a list");
  j = FrameJson(0);
  j["id"] = 1.5;
  EXPECT_DROP(j.dump(), kWrongType, "id is not an integer");
  j = FrameJson(0);
  j["hands"][0]["palmNormal"] = Json::array({0, -1});
  EXPECT_DROP(j.dump(), kWrongType, "hands[0].palmNormal is not [x, y, z]");
  j = FrameJson(0);
  j["hands"][0]["grabStrength"] = "0.5";
  EXPECT_DROP(j.dump(), kWrongType, "hands[0].grabStrength is not a number");
  j = FrameJson(0);
  j["pointables"][0]["extended"] = 1;
  EXPECT_DROP(j.dump(), kWrongType, "pointables[0].extended is not true or false");
  j = FrameJson(0);
  j["hands"][1]["type"] = 2;
  EXPECT_DROP(j.dump(), kWrongType, "hands[1].type is not a string");
}

TEST(LeapFrameParserTest, NonFinite) {
  // JavaScript writes NaN as null; other writers write the bare token
  Json j = FrameJson(0);
  j["hands"][0]["palmPosition"][1] = nullptr;
  EXPECT_DROP(j.dump(), kNonFinite, "hands[0].palmPosition[1] is null (a NaN)");
  std::string s = FrameJson(0).dump();
  const std::size_t at = s.find("\"palmPosition\":[") + 16;
  const std::string nan_text = s.substr(0, at) + "NaN" + s.substr(s.find(',', at));
  EXPECT_DROP(nan_text, kNonFinite, "a NaN or Infinity token");
  const std::string inf_text = s.substr(0, at) + "-Infinity" + s.substr(s.find(',', at));
  EXPECT_DROP(inf_text, kNonFinite, "a NaN or Infinity token");
  // a number too large for a double
  const std::string huge = s.substr(0, at) + "1e999" + s.substr(s.find(',', at));
  EXPECT_DROP(huge, kNonFinite, "a number too large for a double");
}

TEST(LeapFrameParserTest, AbsurdValues) {
  Json j = FrameJson(0);
  j["hands"][1]["palmPosition"] = Json::array({0.0, 2001.0, 0.0});
  EXPECT_DROP(j.dump(), kAbsurd,
              "hands[1].palmPosition is 2001.000000 mm from the device (more than 2 m)");
  j = FrameJson(0);
  j["pointables"][9]["tipPosition"] = Json::array({0.0, 0.0, -2500.0});
  EXPECT_DROP(j.dump(), kAbsurd,
              "pointables[9].tipPosition is 2500.000000 mm from the device (more than 2 m)");
  j = FrameJson(0);
  j["hands"][0]["pinchStrength"] = 1.5;
  EXPECT_DROP(j.dump(), kAbsurd, "hands[0].pinchStrength is outside [0, 1]");
  // exactly 2 m is still sane
  j = FrameJson(0);
  j["hands"][1]["palmPosition"] = Json::array({0.0, 2000.0, 0.0});
  LeapFrameParser p;
  LeapFrame out;
  EXPECT_EQ(p.Parse(j.dump(), &out).kind, LeapMessageKind::kFrame);
}

TEST(LeapFrameParserTest, RepeatedAndOutOfOrderIdsAndTimestamps) {
  LeapFrameParser p;
  LeapFrame out;
  ASSERT_EQ(p.Parse(FrameJson(10).dump(), &out).kind, LeapMessageKind::kFrame);  // id 11
  Dropped d = DropOf(FrameJson(10).dump(), &p);
  EXPECT_EQ(d.reason, LeapDrop::kRepeated);
  EXPECT_EQ(d.detail, "id 11 repeated");
  d = DropOf(FrameJson(9).dump(), &p);
  EXPECT_EQ(d.reason, LeapDrop::kOutOfOrder);
  EXPECT_EQ(d.detail, "id 10 after 11");
  Json j = FrameJson(11);
  j["timestamp"] = 50000;  // frame 10's timestamp (50 ms) with a new id
  d = DropOf(j.dump(), &p);
  EXPECT_EQ(d.reason, LeapDrop::kRepeated);
  EXPECT_EQ(d.detail, "timestamp 50000 repeated");
  j["timestamp"] = 49000;
  d = DropOf(j.dump(), &p);
  EXPECT_EQ(d.reason, LeapDrop::kOutOfOrder);
  EXPECT_EQ(d.detail, "timestamp 49000 after 50000");
  // a dropped frame does not move the reference; the next good one passes
  EXPECT_EQ(p.Parse(FrameJson(11).dump(), &out).kind, LeapMessageKind::kFrame);
  EXPECT_EQ(p.drops()[static_cast<int>(LeapDrop::kRepeated)], 2);
  EXPECT_EQ(p.drops()[static_cast<int>(LeapDrop::kOutOfOrder)], 2);
  // a new connection starts over
  p.Reset();
  EXPECT_EQ(p.Parse(FrameJson(0).dump(), &out).kind, LeapMessageKind::kFrame);
  EXPECT_EQ(p.dropped(), 4);
}

TEST(LeapFrameParserTest, TooManyHandsAndInconsistentHands) {
  Json j = FrameJson(0);
  Json third = j["hands"][1];
  third["id"] = 3;
  j["hands"].push_back(third);
  EXPECT_DROP(j.dump(), kTooManyHands, "3 hands (at most 2)");
  j = FrameJson(0);
  j["hands"][0]["type"] = "right";
  EXPECT_DROP(j.dump(), kInconsistent, "two right hands");
  j = FrameJson(0);
  j["hands"][0]["type"] = "middle";
  EXPECT_DROP(j.dump(), kInconsistent, "hands[0].type 'middle' is not left or right");
  j = FrameJson(0);
  j["hands"][1]["id"] = 1;
  for (int i = 5; i < 10; ++i) j["pointables"][i]["handId"] = 1;
  EXPECT_DROP(j.dump(), kInconsistent, "both hands have id 1");
  j = FrameJson(0);
  j["pointables"][4]["handId"] = 77;
  EXPECT_DROP(j.dump(), kInconsistent, "pointables[4].handId 77 is no listed hand");
  j = FrameJson(0);
  j["pointables"][4]["type"] = 3;
  EXPECT_DROP(j.dump(), kInconsistent, "pointables[4].finger type 3 twice");
  j = FrameJson(0);
  j["pointables"][4]["type"] = 5;
  EXPECT_DROP(j.dump(), kInconsistent, "pointables[4].type 5 is not 0..4");
}

TEST(LeapFrameParserTest, DropNamesAreStable) {
  EXPECT_STREQ(LeapDropName(LeapDrop::kMalformedJson), "malformed_json");
  EXPECT_STREQ(LeapDropName(LeapDrop::kMissingField), "missing_field");
  EXPECT_STREQ(LeapDropName(LeapDrop::kWrongType), "wrong_type");
  EXPECT_STREQ(LeapDropName(LeapDrop::kNonFinite), "non_finite");
  EXPECT_STREQ(LeapDropName(LeapDrop::kAbsurd), "absurd");
  EXPECT_STREQ(LeapDropName(LeapDrop::kRepeated), "repeated");
  EXPECT_STREQ(LeapDropName(LeapDrop::kOutOfOrder), "out_of_order");
  EXPECT_STREQ(LeapDropName(LeapDrop::kTooManyHands), "too_many_hands");
  EXPECT_STREQ(LeapDropName(LeapDrop::kInconsistent), "inconsistent");
}

// Ultraleap's bridge: no palmVelocity, no tipVelocity, timeVisible in seconds
TEST(LeapFrameParserTest, VelocitiesByDifferencesWhenAbsent) {
  Json a = FrameJson(0);
  Json b = FrameJson(2);  // 10 ms later
  for (Json* j : {&a, &b}) {
    for (Json& h : (*j)["hands"]) h.erase("palmVelocity");
  }
  a["hands"][1]["palmPosition"] = Json::array({150.0, 200.0, 0.0});
  b["hands"][1]["palmPosition"] = Json::array({151.0, 198.0, 0.5});
  a["pointables"][6]["tipPosition"] = Json::array({120.0, 200.0, -90.0});
  b["pointables"][6]["tipPosition"] = Json::array({120.0, 200.0, -91.0});
  LeapFrameParser p;
  LeapFrame out;
  ASSERT_EQ(p.Parse(a.dump(), &out).kind, LeapMessageKind::kFrame);
  EXPECT_FALSE(out.palm_velocity_given[1]);
  EXPECT_EQ(out.frame.right().palm_velocity, Vector3d::Zero());  // first sight: no history
  for (int side = 0; side < 2; ++side)   // nor for the fingertips (zero, not what memory held)
    for (int k = 0; k < kFingersPerHand; ++k) EXPECT_EQ(out.tip_velocity[side][k], Vector3d::Zero());
  ASSERT_EQ(p.Parse(b.dump(), &out).kind, LeapMessageKind::kFrame);
  const Vector3d v = out.frame.right().palm_velocity;  // (1, -2, 0.5) mm / 10 ms
  EXPECT_NEAR(v.x(), 0.1, 1e-12);
  EXPECT_NEAR(v.y(), -0.2, 1e-12);
  EXPECT_NEAR(v.z(), 0.05, 1e-12);
  EXPECT_NEAR(out.tip_velocity[1][1].z(), -0.1, 1e-12);  // index tip, -1 mm / 10 ms
  // a new hand id in the slot: no differences across it
  Json c = FrameJson(4);
  for (Json& h : c["hands"]) h.erase("palmVelocity");
  c["hands"][1]["id"] = 9;
  for (int i = 5; i < 10; ++i) c["pointables"][i]["handId"] = 9;
  ASSERT_EQ(p.Parse(c.dump(), &out).kind, LeapMessageKind::kFrame);
  EXPECT_EQ(out.frame.right().palm_velocity, Vector3d::Zero());
}

TEST(LeapFrameParserTest, TimeVisibleInSecondsOrMicroseconds) {
  // seconds: grows as fast as the clock
  LeapFrameParser s;
  LeapFrame out;
  Json a = FrameJson(0), b = FrameJson(2);
  a["hands"][0]["timeVisible"] = 1.5;
  b["hands"][0]["timeVisible"] = 1.51;
  ASSERT_EQ(s.Parse(a.dump(), &out).kind, LeapMessageKind::kFrame);
  ASSERT_EQ(s.Parse(b.dump(), &out).kind, LeapMessageKind::kFrame);
  EXPECT_DOUBLE_EQ(out.time_visible_s[0], 1.51);
  EXPECT_EQ(out.time_visible_s[1], 0.0);
  // microseconds: a million times faster
  LeapFrameParser us;
  a["hands"][0]["timeVisible"] = 1500000;
  b["hands"][0]["timeVisible"] = 1510000;
  Json c = FrameJson(4);
  c["hands"][0]["timeVisible"] = 1520000;
  ASSERT_EQ(us.Parse(a.dump(), &out).kind, LeapMessageKind::kFrame);
  EXPECT_DOUBLE_EQ(out.time_visible_s[0], 1.5);  // too large for seconds
  ASSERT_EQ(us.Parse(b.dump(), &out).kind, LeapMessageKind::kFrame);
  EXPECT_DOUBLE_EQ(out.time_visible_s[0], 1.51);
  ASSERT_EQ(us.Parse(c.dump(), &out).kind, LeapMessageKind::kFrame);
  EXPECT_DOUBLE_EQ(out.time_visible_s[0], 1.52);
  // small microsecond values are recognised by their growth
  LeapFrameParser small;
  a["hands"][0]["timeVisible"] = 2000;
  b["hands"][0]["timeVisible"] = 12000;
  c["hands"][0]["timeVisible"] = 22000;
  ASSERT_EQ(small.Parse(a.dump(), &out).kind, LeapMessageKind::kFrame);
  ASSERT_EQ(small.Parse(b.dump(), &out).kind, LeapMessageKind::kFrame);
  EXPECT_DOUBLE_EQ(out.time_visible_s[0], 0.012);
  ASSERT_EQ(small.Parse(c.dump(), &out).kind, LeapMessageKind::kFrame);
  EXPECT_DOUBLE_EQ(out.time_visible_s[0], 0.022);
  // absent: -1
  Json d = FrameJson(0);
  d["hands"][0].erase("timeVisible");
  LeapFrameParser none;
  ASSERT_EQ(none.Parse(d.dump(), &out).kind, LeapMessageKind::kFrame);
  EXPECT_EQ(out.time_visible_s[0], -1.0);
}

TEST(LeapFrameParserTest, OptionalFieldsAbsentStillParse) {
  // only the required fields of a frame, a hand and a pointable
  Json j = FrameJson(0);
  j.erase("currentFrameRate");
  for (Json& h : j["hands"]) {
    for (const char* k : {"palmVelocity", "confidence", "timeVisible"}) h.erase(k);
  }
  for (Json& p : j["pointables"]) {
    for (const char* k : {"id", "length", "width"}) p.erase(k);
  }
  LeapFrameParser p;
  LeapFrame out;
  const LeapParseResult r = p.Parse(j.dump(), &out);
  ASSERT_EQ(r.kind, LeapMessageKind::kFrame) << r.detail;
  EXPECT_EQ(out.frame_rate_hz, 0.0);
  EXPECT_EQ(out.frame.left().confidence, 1.0);
}

}  // namespace
}  // namespace handjog::hand
