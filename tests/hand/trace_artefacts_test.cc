// Sensor artefacts in scripted traces (traces/sensor_artefacts.yaml and small inline
// traces): what each does to the frames, that they are seeded, that the wire-only
// ones appear only in the JSON form, and that loading the JSON form drops exactly the
// frames a receiver must drop, each with its reason.
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "common/files.h"
#include "core/errors.h"
#include "hand/leap_json.h"
#include "hand/leap_recording.h"
#include "hand/trace.h"

namespace handjog::hand {
namespace {

const std::string kTraces = handjog::testing::kRoot + "/traces/";

constexpr char kStill[] =
    "version: 1\n"
    "duration_s: 1.0\n"
    "seed: 5\n"
    "hands:\n"
    "  left:\n"
    "    start: {palm_mm: [-120, 220, 0]}\n"
    "  right:\n"
    "    start: {palm_mm: [120, 220, 0]}\n"
    "events:\n";

Trace Still(const std::string& events) { return LoadTraceString(kStill + events, "x.yaml"); }

TEST(TraceArtefactsTest, JitterIsSeededNoiseOnOneHandInItsWindow) {
  const Trace clean = Still("");
  const Trace a = Still("  - {t: 0.2, jitter: {hand: right, sigma_mm: 4}, until: 0.4}\n");
  const Trace b = Still("  - {t: 0.2, jitter: {hand: right, sigma_mm: 4}, until: 0.4}\n");
  ASSERT_EQ(a.frames.size(), 201u);
  double sum_sq = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    const bool inside = k >= 40 && k < 80;  // [0.2, 0.4) at 200 Hz
    EXPECT_EQ(a.frames[k].left().palm_position, clean.frames[k].left().palm_position);
    EXPECT_EQ(a.frames[k].right().palm_position, b.frames[k].right().palm_position);
    const Vector3d d = a.frames[k].right().palm_position - clean.frames[k].right().palm_position;
    if (!inside) {
      EXPECT_EQ(d, Vector3d::Zero()) << k;
      continue;
    }
    EXPECT_NE(d, Vector3d::Zero()) << k;
    sum_sq += d.squaredNorm();
    n += 3;
  }
  // 120 deviates of sigma 4 mm: the sample sigma lies within 25 % of it
  const double sigma_mm = std::sqrt(sum_sq / n) * 1000.0;
  EXPECT_GT(sigma_mm, 3.0);
  EXPECT_LT(sigma_mm, 5.0);
  // palm_velocity stays the noiseless path's
  EXPECT_EQ(a.frames[50].right().palm_velocity, Vector3d::Zero());
}

TEST(TraceArtefactsTest, SpikesMoveWholeHandsOnSeededFrames) {
  const Trace clean = Still("");
  const Trace t = Still("  - {t: 0.5, spikes: {hand: left, count: 3, magnitude_mm: 80}, until: 0.7}\n");
  int spiked = 0;
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const Vector3d d = t.frames[k].left().palm_position - clean.frames[k].left().palm_position;
    if (d == Vector3d::Zero()) continue;
    ++spiked;
    EXPECT_GE(k, 100u);
    EXPECT_LT(k, 140u);
    // 80 mm (or a multiple when two spikes share a frame), fingers move with the palm
    const double multiple = d.norm() * 1000.0 / 80.0;
    EXPECT_NEAR(multiple, std::round(multiple), 1e-9);
    const Vector3d tip = t.frames[k].left().fingers[2].tip_position -
                         clean.frames[k].left().fingers[2].tip_position;
    EXPECT_NEAR((tip - d).norm(), 0.0, 1e-15);
    EXPECT_EQ(t.frames[k].right().palm_position, clean.frames[k].right().palm_position);
  }
  EXPECT_GE(spiked, 1);
  EXPECT_LE(spiked, 3);
}

TEST(TraceArtefactsTest, GhostFingerPutsAFingertipAtTheChin) {
  const Trace t = Still(
      "  - {t: 0.8, ghost_finger: {hand: left, finger: index, tip_mm: [-60, 420, 160]}, "
      "until: 1.0}\n");
  const Hand& h = t.frames[170].left();  // 0.85 s
  const Finger& f = h.fingers[static_cast<int>(FingerType::kIndex)];
  EXPECT_NEAR((f.tip_position - Vector3d(-0.06, 0.42, 0.16)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(f.extended);
  EXPECT_NEAR((f.direction - (f.tip_position - h.palm_position).normalized()).norm(), 0.0, 1e-15);
  // before and after: the scripted index
  EXPECT_NEAR(t.frames[159].left().fingers[1].tip_position.y(), 0.22, 1e-12);
  EXPECT_NEAR(t.frames[200].left().fingers[1].tip_position.y(), 0.22, 1e-12);
}

TEST(TraceArtefactsTest, NanAndAbsurdFrames) {
  const Trace t = Still(
      "  - {t: 0.1, nan: right}\n"
      "  - {t: 0.3, absurd: left, until: 0.32}\n");
  int nan = 0;
  int far = 0;
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const HandFrame& f = t.frames[k];
    if (std::isnan(f.right().palm_position.x())) {
      ++nan;
      EXPECT_EQ(k, 20u);  // the one frame at 0.1 s
      EXPECT_TRUE(std::isnan(f.right().palm_position.y()));
    }
    if (f.left().palm_position.norm() > 2.0) {
      ++far;
      EXPECT_GE(k, 60u);  // 0.300 .. 0.315 s
      EXPECT_LT(k, 64u);
      EXPECT_NEAR(f.left().palm_position.y(), 3.22, 1e-12);  // 3 m up, fingers with it
      EXPECT_GT(f.left().fingers[4].tip_position.norm(), 2.0);
    }
  }
  EXPECT_EQ(nan, 1);
  EXPECT_EQ(far, 4);
}

TEST(TraceArtefactsTest, SwapHandsExchangesTheLabels) {
  const Trace t = Still("  - {t: 0.4, swap_hands: {}, until: 0.6}\n");
  const HandFrame& f = t.frames[100];  // 0.5 s
  EXPECT_EQ(f.left().id, 2);  // the right hand, now called left
  EXPECT_NEAR(f.left().palm_position.x(), 0.12, 1e-12);
  EXPECT_EQ(f.right().id, 1);
  EXPECT_EQ(t.frames[120].left().id, 1);  // 0.6 s: back
}

TEST(TraceArtefactsTest, DuplicateAndReorderChangeTheSendOrder) {
  const Trace t = Still(
      "  - {t: 0.1, duplicate: {}}\n"
      "  - {t: 0.2, reorder: {}}\n");
  ASSERT_EQ(t.frames.size(), 202u);  // one frame twice
  EXPECT_EQ(t.frames[20].id, 21);
  EXPECT_EQ(t.frames[21].id, 21);
  EXPECT_EQ(t.frames[21].timestamp, t.frames[20].timestamp);
  EXPECT_EQ(t.frames[41].id, 42);  // frame 41 (id 42) before frame 40 (id 41)
  EXPECT_EQ(t.frames[42].id, 41);
  EXPECT_GT(t.frames[41].timestamp, t.frames[42].timestamp);
}

TEST(TraceArtefactsTest, ExtraHandAndMalformedExistOnlyOnTheWire) {
  const Trace t = Still(
      "  - {t: 0.1, extra_hand: {palm_mm: [0, 300, 120]}, until: 0.11}\n"
      "  - {t: 0.3, malformed: {}}\n");
  ASSERT_EQ(t.frames.size(), 198u);  // ids 21, 22 (three hands) and 61 (cut off) left out
  ASSERT_EQ(t.wire_only.size(), 3u);
  EXPECT_EQ(t.wire_only[0].before, 20u);
  EXPECT_EQ(t.wire_only[1].before, 20u);
  EXPECT_EQ(t.wire_only[2].before, 58u);
  EXPECT_EQ(t.frames[20].id, 23);
  EXPECT_EQ(t.frames[58].id, 62);

  // the JSON form carries them in place; reading it back drops each with its reason
  std::ostringstream jsonl;
  WriteTraceJsonl(t, jsonl);
  const Recording rec = ParseRecording(jsonl.str(), "x.jsonl");
  EXPECT_EQ(rec.lines, 201);
  ASSERT_EQ(rec.dropped.size(), 3u);
  EXPECT_EQ(rec.dropped[0].line, 21);
  EXPECT_EQ(rec.dropped[0].reason, LeapDrop::kTooManyHands);
  EXPECT_EQ(rec.dropped[0].detail, "3 hands (at most 2)");
  EXPECT_EQ(rec.dropped[1].line, 22);
  EXPECT_EQ(rec.dropped[2].line, 61);
  EXPECT_EQ(rec.dropped[2].reason, LeapDrop::kMalformedJson);
  ASSERT_EQ(rec.trace.frames.size(), t.frames.size());
  for (std::size_t k = 0; k < t.frames.size(); ++k) EXPECT_EQ(rec.trace.frames[k].id, t.frames[k].id);
}

// the committed example: every artefact once, and the parser's verdict on each
TEST(TraceArtefactsTest, SensorArtefactsExampleDropsWhatItShould) {
  const Trace t = LoadTraceFile(kTraces + "sensor_artefacts.yaml");
  std::ostringstream jsonl;
  WriteTraceJsonl(t, jsonl);
  const Recording rec = ParseRecording(jsonl.str(), "sensor_artefacts.jsonl");
  std::map<LeapDrop, int> by_reason;
  for (const DroppedLine& d : rec.dropped) ++by_reason[d.reason];
  EXPECT_EQ(by_reason[LeapDrop::kNonFinite], 1);      // nan at 1.1 s
  EXPECT_EQ(by_reason[LeapDrop::kAbsurd], 4);         // absurd [1.2, 1.22)
  EXPECT_EQ(by_reason[LeapDrop::kRepeated], 1);       // duplicate at 1.8 s
  EXPECT_EQ(by_reason[LeapDrop::kOutOfOrder], 1);     // reorder at 1.9 s
  EXPECT_EQ(by_reason[LeapDrop::kTooManyHands], 6);   // extra hand [2.1, 2.13)
  EXPECT_EQ(by_reason[LeapDrop::kMalformedJson], 1);  // malformed at 2.3 s
  EXPECT_EQ(rec.dropped.size(), 14u);
  // 601 scripted frames: 7 wire-only left out, one duplicate added
  EXPECT_EQ(t.frames.size(), 601u - 7u + 1u);
  // what reaches the stack from the recording: every scripted frame but the 8 bad
  // ones and the reordered frame that now arrives late (id 381)
  EXPECT_EQ(rec.trace.frames.size(), 601u - 7u - 5u - 1u);
}

TEST(TraceArtefactsTest, ArtefactErrors) {
  const auto error = [](const std::string& events) {
    try {
      Still(events);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("  - {t: 0.2, jitter: {hand: right, sigma_mm: 4}}\n"),
            "x.yaml:10: jitter needs 'until'");
  EXPECT_EQ(error("  - {t: 0.2, jitter: {hand: right, sigma_mm: 0}, until: 0.3}\n"),
            "x.yaml:10: sigma_mm must be > 0, not 0.0");
  EXPECT_EQ(error("  - {t: 0.2, duplicate: {}, until: 0.3}\n"),
            "x.yaml:10: 'until' does not apply to duplicate");
  EXPECT_EQ(error("  - {t: 0.2, spikes: {hand: left, count: 0}, until: 0.3}\n"),
            "x.yaml:10: count 0.0 is outside [1, 100000]");
  EXPECT_EQ(error("  - {t: 0.2, ghost_finger: {hand: both, finger: index, tip_mm: [0, 0, 0]}, "
                  "until: 0.3}\n"),
            "x.yaml:10: unknown hand 'both' (expected left or right)");
  EXPECT_EQ(error("  - {t: 0.2, ghost_finger: {hand: left, finger: toe, tip_mm: [0, 0, 0]}, "
                  "until: 0.3}\n"),
            "x.yaml:10: unknown finger 'toe' (expected thumb, index, middle, ring or pinky)");
  EXPECT_EQ(error("  - {t: 0.2, extra_hand: {}, until: 0.3}\n"),
            "x.yaml:10: extra_hand needs 'palm_mm'");
}

}  // namespace
}  // namespace handjog::hand
