// Every way a trace file can be wrong, with the exact message it must give.
#include <string>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "hand/trace.h"

namespace handjog::hand {
namespace {

// the message LoadTraceString throws for `yaml`, or "no error"
std::string ErrorOf(const std::string& yaml) {
  try {
    LoadTraceString(yaml, "traces/x.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// lines 1-2
constexpr char kHead[] = "version: 1\nduration_s: 10\n";

// lines 1-8: both hands, then events from line 9
constexpr char kTwoHands[] =
    "version: 1\n"
    "duration_s: 10\n"
    "hands:\n"
    "  left:\n"
    "    start: {palm_mm: [-150, 200, 0]}\n"
    "  right:\n"
    "    start: {palm_mm: [150, 200, 0]}\n"
    "events:\n";

// lines 1-6: the right hand alone, then events from line 7
constexpr char kRightHand[] =
    "version: 1\n"
    "duration_s: 10\n"
    "hands:\n"
    "  right:\n"
    "    start: {palm_mm: [150, 200, 0]}\n"
    "events:\n";

TEST(TraceErrorsTest, ValidBaselinesLoad) {
  EXPECT_EQ(ErrorOf(kHead), "no error");
  EXPECT_EQ(ErrorOf(kTwoHands), "no error");
  EXPECT_EQ(ErrorOf(kRightHand), "no error");
}

TEST(TraceErrorsTest, Header) {
  EXPECT_EQ(ErrorOf("version: 2\nduration_s: 1\n"), "traces/x.yaml:1: version must be 1, not 2");
  EXPECT_EQ(ErrorOf("duration_s: 1\n"), "traces/x.yaml:1: the trace needs 'version'");
  EXPECT_EQ(ErrorOf("version: 1\n"), "traces/x.yaml:1: the trace needs 'duration_s'");
  EXPECT_EQ(ErrorOf("version: one\nduration_s: 1\n"),
            "traces/x.yaml:1: version must be a number, not 'one'");
  EXPECT_EQ(ErrorOf("version: 1\nduration_s: ten\n"),
            "traces/x.yaml:2: duration_s must be a number, not 'ten'");
  EXPECT_EQ(ErrorOf("version: 1\nduration_s: 0\n"),
            "traces/x.yaml:2: duration_s must be > 0, not 0.0");
  EXPECT_EQ(ErrorOf("version: 1\nduration_s: .inf\n"),
            "traces/x.yaml:2: duration_s must be a number, not '.inf'");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "rate_hz: [200]\n"),
            "traces/x.yaml:3: rate_hz must be a number, not a list");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "rate_hz: -5\n"),
            "traces/x.yaml:3: rate_hz must be > 0, not -5.0");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "seed: -3\n"),
            "traces/x.yaml:3: seed must be a non-negative integer, not '-3'");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "seed: 1.5\n"),
            "traces/x.yaml:3: seed must be a non-negative integer, not '1.5'");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "noise: {position: 0.3}\n"),
            "traces/x.yaml:3: unknown key 'position' in noise (expected one of: position_mm)");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "noise: {position_mm: -1}\n"),
            "traces/x.yaml:3: position_mm must be >= 0, not -1.0");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "noise: 0.3\n"),
            "traces/x.yaml:3: noise must be a mapping, not '0.3'");
  EXPECT_EQ(ErrorOf("version: 1\nduration_s:\n"),
            "traces/x.yaml:2: 'duration_s' in the trace has no value");
  // an hour at most (kMaxTraceDurationS, the same cap as a recording's span) ...
  EXPECT_EQ(ErrorOf("version: 1\nduration_s: 1000000\n"),
            "traces/x.yaml:2: duration_s 1000000.0 is longer than the 3600.0 s a trace may last");
  EXPECT_EQ(ErrorOf("version: 1\nduration_s: 3600.5\n"),
            "traces/x.yaml:2: duration_s 3600.5 is longer than the 3600.0 s a trace may last");
  // ... and never more frames than an hour at a sane rate
  EXPECT_EQ(ErrorOf("version: 1\nduration_s: 3000\nrate_hz: 1000\n"),
            "traces/x.yaml:2: duration_s 3000.0 at 1000.0 Hz gives more than 2000000 frames");
}

TEST(TraceErrorsTest, UnknownAndDuplicateKeys) {
  EXPECT_EQ(ErrorOf(std::string(kHead) + "durations: 2\n"),
            "traces/x.yaml:3: unknown key 'durations' in the trace (expected one of: version, "
            "rate_hz, duration_s, seed, noise, hands, events)");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "duration_s: 3\n"),
            "traces/x.yaml:3: duplicate key 'duration_s' in the trace");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "hands:\n  centre: {start: {palm_mm: [0, 0, 0]}}\n"),
            "traces/x.yaml:4: unknown key 'centre' in hands (expected one of: left, right)");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "hands:\n  left:\n    start: {palm_mm: [0, 0, 0]}\n"
                                          "    wobble: 3\n"),
            "traces/x.yaml:6: unknown key 'wobble' in left hand (expected one of: start, "
            "keyframes)");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "hands:\n  left:\n    start: {palm: [0, 0, 0]}\n"),
            "traces/x.yaml:5: unknown key 'palm' in left hand start (expected one of: palm_mm, "
            "rpy_deg)");
}

TEST(TraceErrorsTest, Document) {
  EXPECT_EQ(ErrorOf(""), "traces/x.yaml:1: a trace must be a YAML mapping, not nothing");
  EXPECT_EQ(ErrorOf("- 1\n- 2\n"), "traces/x.yaml:1: a trace must be a YAML mapping, not a list");
  EXPECT_EQ(ErrorOf("version: 1\nduration_s: [1\n"),
            "traces/x.yaml:3: YAML syntax error: end of sequence flow not found");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "events: {t: 1}\n"),
            "traces/x.yaml:3: events must be a list, not a mapping");
}

TEST(TraceErrorsTest, UnreadableFile) {
  try {
    LoadTraceFile("traces/does_not_exist.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "traces/does_not_exist.yaml: cannot read trace file: No such file or "
                           "directory");
  }
  try {
    LoadTraceFile("traces");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "traces: cannot read trace file: it is a directory");
  }
}

TEST(TraceErrorsTest, HandsAndKeyframes) {
  const std::string left = std::string(kHead) + "hands:\n  left:\n";  // hand body from line 5
  EXPECT_EQ(ErrorOf(left + "    keyframes: []\n"), "traces/x.yaml:5: left hand needs 'start'");
  EXPECT_EQ(ErrorOf(left + "    start: {rpy_deg: [0, 0, 0]}\n"),
            "traces/x.yaml:5: left hand start needs 'palm_mm'");
  EXPECT_EQ(ErrorOf(left + "    start: {palm_mm: [1, 2]}\n"),
            "traces/x.yaml:5: palm_mm must be a list of 3 numbers, not a list");
  EXPECT_EQ(ErrorOf(left + "    start: {palm_mm: [1, x, 2]}\n"),
            "traces/x.yaml:5: palm_mm[1] must be a number, not 'x'");
  EXPECT_EQ(ErrorOf(left + "    start: {palm_mm: [0, 0, 0], rpy_deg: 90}\n"),
            "traces/x.yaml:5: rpy_deg must be a list of 3 numbers, not '90'");
  EXPECT_EQ(ErrorOf(left), "traces/x.yaml:4: left hand needs 'start'");
  EXPECT_EQ(ErrorOf(left + "    start:\n"), "traces/x.yaml:5: 'start' in left hand has no value");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "hands: [left]\n"),
            "traces/x.yaml:3: hands must be a mapping, not a list");

  // keyframes from line 7
  const std::string keys = left + "    start: {palm_mm: [0, 200, 0]}\n    keyframes:\n";
  EXPECT_EQ(ErrorOf(keys + "      - {t: 4.0, palm_mm: [0, 200, 0]}\n"
                           "      - {t: 3.5, palm_mm: [0, 100, 0]}\n"),
            "traces/x.yaml:8: keyframe t 3.5 is not after the previous keyframe (4.0)");
  EXPECT_EQ(ErrorOf(keys + "      - {t: 2}\n      - {t: 2}\n"),
            "traces/x.yaml:8: keyframe t 2.0 is not after the previous keyframe (2.0)");
  EXPECT_EQ(ErrorOf(keys + "      - {t: 0, palm_mm: [0, 100, 0]}\n"),
            "traces/x.yaml:7: keyframe t 0.0 is not after the previous keyframe (0.0)");
  EXPECT_EQ(ErrorOf(keys + "      - {t: 12, palm_mm: [0, 100, 0]}\n"),
            "traces/x.yaml:7: keyframe t 12.0 is outside the trace's [0, 10.0]");
  EXPECT_EQ(ErrorOf(keys + "      - {t: -0.5}\n"),
            "traces/x.yaml:7: keyframe t -0.5 is outside the trace's [0, 10.0]");
  EXPECT_EQ(ErrorOf(keys + "      - {palm_mm: [0, 100, 0]}\n"),
            "traces/x.yaml:7: keyframe needs 't'");
  EXPECT_EQ(ErrorOf(keys + "      - {t: 1, ease: cubic}\n"),
            "traces/x.yaml:7: unknown ease 'cubic' (expected linear or smooth)");
  EXPECT_EQ(ErrorOf(keys + "      - {t: 1, speed: 3}\n"),
            "traces/x.yaml:7: unknown key 'speed' in keyframe (expected one of: t, palm_mm, "
            "rpy_deg, ease)");
  EXPECT_EQ(ErrorOf(keys + "      - [1, 2]\n"),
            "traces/x.yaml:7: keyframe must be a mapping, not a list");
  EXPECT_EQ(ErrorOf(left + "    start: {palm_mm: [0, 200, 0]}\n    keyframes: {t: 1}\n"),
            "traces/x.yaml:6: keyframes must be a list, not a mapping");
}

TEST(TraceErrorsTest, EventTimes) {
  const std::string ev = kTwoHands;  // events from line 9
  EXPECT_EQ(ErrorOf(ev + "  - {t: 11, fist: left, until: 12}\n"),
            "traces/x.yaml:9: event t 11.0 is outside the trace's [0, 10.0]");
  EXPECT_EQ(ErrorOf(ev + "  - {t: -1, clap: {}}\n"),
            "traces/x.yaml:9: event t -1.0 is outside the trace's [0, 10.0]");
  EXPECT_EQ(ErrorOf(ev + "  - {fist: left, until: 2}\n"), "traces/x.yaml:9: event needs 't'");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 5.0, fist: left, until: 4.0}\n"),
            "traces/x.yaml:9: until 4.0 is not after t 5.0");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 5.0, pinch: left, until: 5.0}\n"),
            "traces/x.yaml:9: until 5.0 is not after t 5.0");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 5.0, lost: left, until: 10.5}\n"),
            "traces/x.yaml:9: until 10.5 is outside the trace's [0, 10.0]");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 5.0, thumb_shift: right}\n"),
            "traces/x.yaml:9: thumb_shift needs 'until'");
  EXPECT_EQ(ErrorOf(ev + "  - t: 5.0\n    fist: left\n    until: soon\n"),
            "traces/x.yaml:11: until must be a number, not 'soon'");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, clap: {}, until: 2.0}\n"),
            "traces/x.yaml:9: 'until' does not apply to a clap");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, tap: {hand: left, finger: ring}, until: 2.0}\n"),
            "traces/x.yaml:9: 'until' does not apply to a tap");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, tap: {hand: left, finger: ring, duration_s: 0}}\n"),
            "traces/x.yaml:9: duration_s must be > 0, not 0.0");
}

TEST(TraceErrorsTest, EventKindsAndNames) {
  const std::string ev = kTwoHands;  // events from line 9
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0}\n"),
            "traces/x.yaml:9: event needs one of: clap, fist, tap, thumb_shift, pinch, lost, "
            "jitter, spikes, ghost_finger, nan, absurd, swap_hands, duplicate, reorder, "
            "extra_hand, malformed");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, fist: left, pinch: left, until: 2}\n"),
            "traces/x.yaml:9: event has both 'fist' and 'pinch'; give one kind per event");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, wave: left}\n"),
            "traces/x.yaml:9: unknown key 'wave' in event (expected one of: t, until, clap, "
            "fist, tap, thumb_shift, pinch, lost, jitter, spikes, ghost_finger, nan, absurd, "
            "swap_hands, duplicate, reorder, extra_hand, malformed)");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, fist: middle, until: 2}\n"),
            "traces/x.yaml:9: unknown hand 'middle' (expected left, right or both)");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, fist: [left], until: 2}\n"),
            "traces/x.yaml:9: fist must be a name, not a list");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, tap: {hand: both, finger: index}}\n"),
            "traces/x.yaml:9: unknown hand 'both' (expected left or right)");
  EXPECT_EQ(ErrorOf(ev + "  - t: 1.0\n    tap:\n      hand: right\n      finger: thumb\n"),
            "traces/x.yaml:12: unknown finger 'thumb' (expected index, middle, ring or pinky)");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, tap: {hand: right}}\n"),
            "traces/x.yaml:9: tap needs 'finger'");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, tap: {hand: right, finger: index, force: 2}}\n"),
            "traces/x.yaml:9: unknown key 'force' in tap (expected one of: hand, finger, "
            "duration_s)");
  EXPECT_EQ(ErrorOf(ev + "  - t: 1.0\n    tap:\n"),
            "traces/x.yaml:10: 'tap' in event has no value");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, tap: right}\n"),
            "traces/x.yaml:9: tap must be a mapping, not 'right'");

  // events may only name hands the trace has
  const std::string right = kRightHand;  // events from line 7
  EXPECT_EQ(ErrorOf(right + "  - {t: 1.0, fist: left, until: 2}\n"),
            "traces/x.yaml:7: fist names the left hand, which is not in hands");
  EXPECT_EQ(ErrorOf(right + "  - {t: 1.0, lost: both, until: 2}\n"),
            "traces/x.yaml:7: lost names the left hand, which is not in hands");
  EXPECT_EQ(ErrorOf(right + "  - {t: 1.0, tap: {hand: left, finger: index}}\n"),
            "traces/x.yaml:7: tap names the left hand, which is not in hands");
}

TEST(TraceErrorsTest, Claps) {
  EXPECT_EQ(ErrorOf(std::string(kRightHand) + "  - {t: 1.0, clap: {}}\n"),
            "traces/x.yaml:7: clap at t 1.0 needs both hands, but the trace has no left hand");
  EXPECT_EQ(ErrorOf(std::string(kHead) + "events:\n  - {t: 1.0, clap: {}}\n"),
            "traces/x.yaml:4: clap at t 1.0 needs both hands, but the trace has no left hand");
  const std::string ev = kTwoHands;  // events from line 9
  EXPECT_EQ(ErrorOf(ev + "  - {t: 2.0, lost: right, until: 3.0}\n  - {t: 2.5, clap: {}}\n"),
            "traces/x.yaml:10: clap at t 2.5 needs both hands, but the right hand is lost then "
            "(line 9)");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, clap: {gap_mm: 300}}\n"),
            "traces/x.yaml:9: clap at t 1.0: the palms are 300.0 mm apart, not more than "
            "gap_mm 300.0");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.2, clap: {}}\n  - {t: 1.0, clap: {approach_s: 0.2}}\n"),
            "traces/x.yaml:9: clap at t 1.2 overlaps the clap at t 1.0 (line 10): their approach "
            "windows must not overlap");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, clap: {approach_s: 0}}\n"),
            "traces/x.yaml:9: approach_s must be > 0, not 0.0");
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, clap: {gap: 20}}\n"),
            "traces/x.yaml:9: unknown key 'gap' in clap (expected one of: approach_s, gap_mm)");
  // back-to-back windows are fine, and so is a bare `clap:`
  EXPECT_EQ(ErrorOf(ev + "  - {t: 1.0, clap: {approach_s: 0.25}}\n  - {t: 1.5, clap: {}}\n"
                         "  - t: 2.0\n    clap:\n"),
            "no error");
}

}  // namespace
}  // namespace handjog::hand
