// Recordings that no Leap service could have sent are refused in one line naming the
// line: a span over kMaxTraceDurationS (checked before anything is sized by it),
// bytes that are not text, a line over kMaxLeapMessageBytes. And what the recorder
// writes for a message is always one line (RecordingLine).
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hand/leap_frame_parser.h"
#include "hand/leap_recording.h"
#include "hand/trace.h"

namespace handjog::hand {
namespace {

// a minimal Leap v6 frame with no hand
std::string Frame(long id, long long timestamp_us) {
  return R"({"id":)" + std::to_string(id) + R"(,"timestamp":)" + std::to_string(timestamp_us) +
         R"(,"hands":[],"pointables":[]})";
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseRecording(text, "r.jsonl");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(LeapRecordingTest, ASpanOverAnHourIsRefusedAtItsLine) {
  const std::string version = R"({"serviceVersion":"x","version":6})";
  EXPECT_EQ(ErrorOf(version + "\n" + Frame(1, 0) + "\n" + Frame(2, 10000) + "\n" +
                    Frame(3, 1'000'000'000'000) + "\n"),
            "r.jsonl:4: timestamp 1000000000000 us is 1000000.0 s after the first frame's (line "
            "2): a recording spans at most 3600.0 s");
  // the cap itself is a span a recording may have
  const Recording hour = ParseRecording(Frame(1, 5) + "\n" + Frame(2, 3'600'000'005) + "\n", "r");
  EXPECT_DOUBLE_EQ(hour.trace.duration_s, kMaxTraceDurationS);
  EXPECT_EQ(ErrorOf(Frame(1, 5) + "\n" + Frame(2, 3'600'000'006) + "\n"),
            "r.jsonl:2: timestamp 3600000006 us is 3600.000001 s after the first frame's (line "
            "1): a recording spans at most 3600.0 s");
}

TEST(LeapRecordingTest, BinaryBytesAreRefusedAtTheirLine) {
  const std::string good = Frame(1, 0) + "\n";
  EXPECT_EQ(ErrorOf(good + std::string("\x82\x7e\x00\x01", 4) + "\n"),
            "r.jsonl:2: binary byte 0x00 at byte 3: a recording holds one text message per line");
  EXPECT_EQ(ErrorOf(good + Frame(2, 10).insert(5, "\x7f") + "\n"),
            "r.jsonl:2: binary byte 0x7f at byte 6: a recording holds one text message per line");
  // tabs, CRLF line ends and blank lines are text
  EXPECT_EQ(ParseRecording(good + "\t" + Frame(2, 10) + "\r\n\r\n", "r").trace.frames.size(), 2u);
}

TEST(LeapRecordingTest, ALineOverTheMessageCapIsRefused) {
  std::string big = Frame(2, 10);
  big.insert(big.size() - 1, ",\"pad\":\"" + std::string(kMaxLeapMessageBytes, 'x') + "\"");
  EXPECT_EQ(ErrorOf(Frame(1, 0) + "\n" + big + "\n"),
            "r.jsonl:2: a line of " + std::to_string(big.size()) +
                " bytes: longer than any Leap message (at most 1048576)");
}

TEST(LeapRecordingTest, NoFrameNamesTheFirstDroppedLineInGoodGrammar) {
  EXPECT_EQ(ErrorOf("{\"id\": 1,\n").rfind(
                "r.jsonl: no frame in the recording (1 line dropped; line 1: malformed_json: ", 0),
            0u)
      << ErrorOf("{\"id\": 1,\n");
  EXPECT_NE(ErrorOf("x\ny\n").find("(2 lines dropped; line 1: malformed_json"), std::string::npos);
}

TEST(LeapRecordingTest, EveryMessageIsRecordedAsOneLine) {
  std::string line;
  ASSERT_TRUE(RecordingLine(Frame(1, 0), &line));
  EXPECT_EQ(line, Frame(1, 0));
  // JSON with line breaks between its tokens: the same value, compact
  const std::string pretty = nlohmann::json::parse(Frame(2, 10)).dump(2);
  ASSERT_TRUE(RecordingLine(pretty, &line));
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(line), nlohmann::json::parse(pretty));
  // neither one line nor JSON: not written
  EXPECT_FALSE(RecordingLine("{\"id\":\n1", &line));
  EXPECT_FALSE(RecordingLine(std::string("\x00\x01", 2), &line));
  // a malformed single line is written as it came (the parser drops it on replay)
  ASSERT_TRUE(RecordingLine("{\"id\": 1,", &line));
  EXPECT_EQ(line, "{\"id\": 1,");
}

}  // namespace
}  // namespace handjog::hand
