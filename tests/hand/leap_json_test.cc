// Leap v6 JSON: field names as the WebSocket service sends them, millimetres that
// read back to the same doubles, one frame per line for recordings.
#include "hand/leap_json.h"

#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/files.h"
#include "hand/hand_geometry.h"

namespace handjog::hand {
namespace {

using Json = nlohmann::json;

const std::string kTraces = handjog::testing::kRoot + "/traces/";

// a JSON [x, y, z] equals v (SI) in mm: exactly, and so certainly to 1e-9 mm
void ExpectMm(const Json& j, const Vector3d& v, double scale = 1000.0) {
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(j[i].is_number_float());
    EXPECT_EQ(j[i].get<double>(), v[i] * scale);
    EXPECT_NEAR(j[i].get<double>(), v[i] * scale, 1e-9);
  }
}

TEST(LeapJsonTest, FrameHasLeapV6FieldsAndRoundTrips) {
  const Trace trace = LoadTraceFile(kTraces + "every_primitive.yaml");
  const HandFrame& frame = trace.frames[805];  // noisy, both hands, right thumb shifted
  const std::string line = FrameToLeapJson(frame, 200.0);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const Json j = Json::parse(line);

  // frame
  EXPECT_EQ(j.size(), 5u);
  EXPECT_EQ(j["id"].get<std::int64_t>(), 806);
  ASSERT_TRUE(j["timestamp"].is_number_integer());
  EXPECT_EQ(j["timestamp"].get<std::int64_t>(), 4'025'000);  // us
  EXPECT_EQ(j["currentFrameRate"].get<double>(), 200.0);
  ASSERT_EQ(j["hands"].size(), 2u);
  ASSERT_EQ(j["pointables"].size(), 10u);

  // hands: left then right
  for (int s = 0; s < 2; ++s) {
    const Json& h = j["hands"][s];
    const Hand& hand = frame.hands[s];
    EXPECT_EQ(h.size(), 10u);
    EXPECT_EQ(h["id"].get<int>(), s == 0 ? 1 : 2);
    EXPECT_EQ(h["type"].get<std::string>(), s == 0 ? "left" : "right");
    ExpectMm(h["palmPosition"], hand.palm_position);
    ExpectMm(h["palmVelocity"], hand.palm_velocity);
    ExpectMm(h["palmNormal"], hand.palm_normal, 1.0);
    ExpectMm(h["direction"], hand.direction, 1.0);
    EXPECT_EQ(h["grabStrength"].get<double>(), hand.grab_strength);
    EXPECT_EQ(h["pinchStrength"].get<double>(), s == 0 ? 1.0 : 0.0);
    EXPECT_EQ(h["confidence"].get<double>(), 1.0);
    EXPECT_EQ(h["timeVisible"].get<double>(), 0.0);
  }

  // pointables: hand by hand, thumb .. pinky, id = handId * 10 + type
  for (int p = 0; p < 10; ++p) {
    const Json& q = j["pointables"][p];
    const int hand_id = p < 5 ? 1 : 2;
    const int type = p % 5;
    const Finger& finger = frame.hands[p / 5].fingers[type];
    EXPECT_EQ(q.size(), 8u);
    EXPECT_EQ(q["id"].get<int>(), hand_id * 10 + type);
    EXPECT_EQ(q["handId"].get<int>(), hand_id);
    EXPECT_EQ(q["type"].get<int>(), type);
    EXPECT_EQ(q["extended"].get<bool>(), finger.extended);
    ExpectMm(q["tipPosition"], finger.tip_position);
    ExpectMm(q["direction"], finger.direction, 1.0);
    EXPECT_EQ(q["length"].get<double>(), kFingerLengthMm[type]);
    EXPECT_EQ(q["width"].get<double>(), kFingerWidthMm[type]);
  }
}

TEST(LeapJsonTest, AwkwardDoublesSurviveTheTrip) {
  HandFrame frame;
  frame.id = 7;
  frame.timestamp = 1'234'567'890;  // rounds to the nearest microsecond
  Hand& h = frame.right();
  h.present = true;
  h.id = 2;
  h.palm_position = Vector3d(0.1 + 0.2, 1.0 / 3.0, -std::numeric_limits<double>::min());
  h.palm_velocity = Vector3d(1e-300, -123456.789e-3, std::nextafter(0.2, 1.0));
  h.palm_normal = Vector3d(1.0 / 7.0, -std::sqrt(0.5), 2.0 / 3.0);
  const Json j = Json::parse(FrameToLeapJson(frame, 115.25));
  EXPECT_EQ(j["timestamp"].get<std::int64_t>(), 1'234'568);
  EXPECT_EQ(j["currentFrameRate"].get<double>(), 115.25);
  ASSERT_EQ(j["hands"].size(), 1u);
  EXPECT_EQ(j["hands"][0]["type"].get<std::string>(), "right");
  ExpectMm(j["hands"][0]["palmPosition"], h.palm_position);
  ExpectMm(j["hands"][0]["palmVelocity"], h.palm_velocity);
  ExpectMm(j["hands"][0]["palmNormal"], h.palm_normal, 1.0);
  EXPECT_EQ(j["pointables"].size(), 5u);
  EXPECT_EQ(j["pointables"][0]["id"].get<int>(), 20);
}

TEST(LeapJsonTest, EmptyFrameStillHasItsArrays) {
  HandFrame frame;
  frame.id = 1;
  const Json j = Json::parse(FrameToLeapJson(frame, 200.0));
  EXPECT_TRUE(j["hands"].is_array());
  EXPECT_TRUE(j["hands"].empty());
  EXPECT_TRUE(j["pointables"].is_array());
  EXPECT_TRUE(j["pointables"].empty());
  EXPECT_EQ(j["timestamp"].get<std::int64_t>(), 0);
}

TEST(LeapJsonTest, TraceAsJsonLinesWithTimeVisible) {
  const Trace trace = LoadTraceFile(kTraces + "every_primitive.yaml");
  std::ostringstream out;
  WriteTraceJsonl(trace, out);
  std::istringstream in(out.str());
  std::string line;
  std::size_t k = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(k, trace.frames.size());
    const Json j = Json::parse(line);
    const HandFrame& f = trace.frames[k];
    ASSERT_EQ(j["id"].get<std::int64_t>(), f.id);
    ASSERT_EQ(j["timestamp"].get<std::int64_t>(), f.timestamp / 1000);
    ASSERT_EQ(j["hands"].size(), f.both_present() ? 2u : 0u);
    // both hands are lost on [5.0, 5.5): visible since 0, then since 5.5
    if (k == 999) {
      EXPECT_DOUBLE_EQ(j["hands"][1]["timeVisible"].get<double>(), 4.995);
    } else if (k == 1100) {
      EXPECT_EQ(j["hands"][0]["timeVisible"].get<double>(), 0.0);
    } else if (k == 1102) {
      EXPECT_DOUBLE_EQ(j["hands"][0]["timeVisible"].get<double>(), 0.01);
    }
    ++k;
  }
  EXPECT_EQ(k, trace.frames.size());
  EXPECT_EQ(out.str().back(), '\n');
}

}  // namespace
}  // namespace handjog::hand
