// Trace expansion: frame timing, keyframe interpolation, orientation, claps, hand
// states, noise and determinism, with exact expected values where the maths allows.
#include "hand/trace.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "common/files.h"
#include "hand/hand_geometry.h"

namespace handjog::hand {
namespace {

const std::string kTraces = handjog::testing::kRoot + "/traces/";

double AngleDeg(const Vector3d& a, const Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 /
         std::numbers::pi;
}

// bitwise equality of two frames, field by field
bool SameBits(const Vector3d& a, const Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}
bool SameFrame(const HandFrame& a, const HandFrame& b) {
  if (a.id != b.id || a.timestamp != b.timestamp) return false;
  for (int s = 0; s < 2; ++s) {
    const Hand& x = a.hands[s];
    const Hand& y = b.hands[s];
    if (x.present != y.present || x.id != y.id || !SameBits(x.palm_position, y.palm_position) ||
        !SameBits(x.palm_velocity, y.palm_velocity) || !SameBits(x.palm_normal, y.palm_normal) ||
        !SameBits(x.direction, y.direction) || x.grab_strength != y.grab_strength ||
        x.pinch_strength != y.pinch_strength || x.confidence != y.confidence) {
      return false;
    }
    for (int f = 0; f < kFingersPerHand; ++f) {
      if (!SameBits(x.fingers[f].tip_position, y.fingers[f].tip_position) ||
          !SameBits(x.fingers[f].direction, y.fingers[f].direction) ||
          x.fingers[f].extended != y.fingers[f].extended) {
        return false;
      }
    }
  }
  return true;
}

TEST(TraceTest, FrameCountIdsAndTimestamps) {
  const Trace t = LoadTraceString("version: 1\nduration_s: 10\n", "inline");
  EXPECT_EQ(t.source, "inline");
  EXPECT_EQ(t.rate_hz, 200.0);
  EXPECT_EQ(t.duration_s, 10.0);
  ASSERT_EQ(t.frames.size(), 2001u);
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    EXPECT_EQ(t.frames[k].id, static_cast<std::int64_t>(k) + 1);
    EXPECT_EQ(t.frames[k].timestamp, static_cast<TimeNs>(k) * 5'000'000);
    // no hand listed: frames exist, hands absent
    EXPECT_FALSE(t.frames[k].left().present);
    EXPECT_FALSE(t.frames[k].right().present);
  }

  // the file's rate, an override, and a duration that is not a whole number of frames
  EXPECT_EQ(LoadTraceString("version: 1\nrate_hz: 120\nduration_s: 1\n", "x").frames.size(),
            121u);
  const Trace over = LoadTraceString("version: 1\nrate_hz: 120\nduration_s: 1\n", "x", 1000.0);
  EXPECT_EQ(over.rate_hz, 1000.0);
  ASSERT_EQ(over.frames.size(), 1001u);
  EXPECT_EQ(over.frames[1000].timestamp, 1'000'000'000);
  EXPECT_EQ(LoadTraceString("version: 1\nduration_s: 0.3\n", "x").frames.size(), 61u);
  EXPECT_EQ(LoadTraceString("version: 1\nduration_s: 0.999\n", "x").frames.size(), 200u);
  const Trace odd = LoadTraceString("version: 1\nrate_hz: 3\nduration_s: 1\n", "x");
  ASSERT_EQ(odd.frames.size(), 4u);
  EXPECT_EQ(odd.frames[1].timestamp, 333'333'333);
  EXPECT_EQ(odd.frames[2].timestamp, 666'666'667);
}

constexpr char kPath[] = R"(version: 1
duration_s: 5
hands:
  left:
    start: {palm_mm: [-100, 200, 0], rpy_deg: [0, 0, 0]}
    keyframes:
      - {t: 2.0, palm_mm: [-100, 200, 0]}
      - {t: 3.0, palm_mm: [-100, 200, -200], ease: smooth}
  right:
    start: {palm_mm: [100, 200, 0]}
    keyframes:
      - {t: 4.0, palm_mm: [300, 100, -100], rpy_deg: [0, 40, 0]}
)";

TEST(TraceTest, KeyframesInterpolateExactly) {
  const Trace t = LoadTraceString(kPath, "inline");
  const auto at = [&t](double s) -> const HandFrame& {
    return t.frames[static_cast<std::size_t>(std::lround(s * 200))];
  };

  // left: held, then a smooth segment 2 s -> 3 s, then held
  EXPECT_EQ(at(1.0).left().palm_position, Vector3d(-0.1, 0.2, 0.0));
  EXPECT_EQ(at(1.0).left().palm_velocity, Vector3d::Zero());
  EXPECT_EQ(at(2.0).left().palm_position, Vector3d(-0.1, 0.2, 0.0));
  EXPECT_EQ(at(2.25).left().palm_position, Vector3d(-0.1, 0.2, -0.03125));  // s = 0.15625
  EXPECT_EQ(at(2.5).left().palm_position, Vector3d(-0.1, 0.2, -0.1));       // s = 0.5
  EXPECT_EQ(at(3.0).left().palm_position, Vector3d(-0.1, 0.2, -0.2));
  EXPECT_EQ(at(4.0).left().palm_position, Vector3d(-0.1, 0.2, -0.2));
  // smoothstep slope 1.5 at the middle: 200 mm * 1.5 / 1 s
  EXPECT_DOUBLE_EQ(at(2.5).left().palm_velocity.z(), -0.3);
  EXPECT_EQ(at(2.0).left().palm_velocity, Vector3d::Zero());  // smoothstep starts at rest
  EXPECT_EQ(at(3.0).left().palm_velocity, Vector3d::Zero());  // held after the last key

  // right: one linear segment over 4 s, palm and rpy together
  EXPECT_EQ(at(0.0).right().palm_position, Vector3d(0.1, 0.2, 0.0));
  EXPECT_EQ(at(1.0).right().palm_position, Vector3d(0.15, 0.175, -0.025));
  EXPECT_EQ(at(2.0).right().palm_position, Vector3d(0.2, 0.15, -0.05));
  EXPECT_EQ(at(4.0).right().palm_position, Vector3d(0.3, 0.1, -0.1));
  EXPECT_DOUBLE_EQ(at(1.0).right().palm_velocity.x(), 0.05);
  EXPECT_DOUBLE_EQ(at(1.0).right().palm_velocity.y(), -0.025);
  EXPECT_DOUBLE_EQ(at(1.0).right().palm_velocity.z(), -0.025);
  // ry 20 deg at half way: direction tilts toward -x
  EXPECT_NEAR(AngleDeg(at(2.0).right().direction, -Vector3d::UnitZ()), 20.0, 1e-9);
  EXPECT_LT(at(2.0).right().direction.x(), 0.0);
}

TEST(TraceTest, QuarterTurnsAboutEachAxisAreExact) {
  const Trace t = LoadTraceString(R"(version: 1
duration_s: 1
hands:
  left:
    start: {palm_mm: [0, 200, 0], rpy_deg: [90, 0, 0]}
    keyframes:
      - {t: 0.5, rpy_deg: [0, 0, 90]}
  right:
    start: {palm_mm: [0, 200, 0], rpy_deg: [0, 90, 0]}
    keyframes:
      - {t: 0.5, rpy_deg: [0, 0, 0]}
)",
                                  "inline");
  const HandFrame& f0 = t.frames[0];
  const HandFrame& f1 = t.frames[100];  // t = 0.5
  // about x: fingers tilt up, palm faces away from the user
  EXPECT_EQ(f0.left().palm_normal, Vector3d(0, 0, -1));
  EXPECT_EQ(f0.left().direction, Vector3d(0, 1, 0));
  // about y: fingers point left, palm still down
  EXPECT_EQ(f0.right().palm_normal, Vector3d(0, -1, 0));
  EXPECT_EQ(f0.right().direction, Vector3d(-1, 0, 0));
  // about z: rolled, palm faces +x, fingers still away
  EXPECT_EQ(f1.left().palm_normal, Vector3d(1, 0, 0));
  EXPECT_EQ(f1.left().direction, Vector3d(0, 0, -1));
  // neutral
  EXPECT_EQ(f1.right().palm_normal, Vector3d(0, -1, 0));
  EXPECT_EQ(f1.right().direction, Vector3d(0, 0, -1));

  // fingertips turn with the hand: left index at (+30, 0, -90) in its hand frame
  EXPECT_EQ(f0.left().fingers[1].tip_position, Vector3d(0.03, 0.29, 0.0));
  EXPECT_EQ(f0.right().fingers[1].tip_position, Vector3d(-0.09, 0.2, 0.03));
}

TEST(TraceTest, RotationComposesZYX) {
  // R = Rz * Ry * Rx: x first, then y, then z (about fixed sensor axes)
  const Matrix3d r = RotationFromRpyDeg(Vector3d(90, 90, 0));
  Matrix3d expected;
  expected << 0, 1, 0, 0, 0, -1, -1, 0, 0;
  EXPECT_EQ(r, expected);
  const Matrix3d g = RotationFromRpyDeg(Vector3d(10, -25, 33));
  const Matrix3d ref = (Eigen::AngleAxisd(33 * std::numbers::pi / 180, Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(-25 * std::numbers::pi / 180, Vector3d::UnitY()) *
                        Eigen::AngleAxisd(10 * std::numbers::pi / 180, Vector3d::UnitX()))
                           .toRotationMatrix();
  EXPECT_LT((g - ref).norm(), 1e-15);
  double s = 0, c = 0;
  SinCosDeg(-270, &s, &c);
  EXPECT_EQ(s, 1.0);
  EXPECT_EQ(c, 0.0);
  SinCosDeg(720 + 180, &s, &c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, -1.0);
}

TEST(TraceTest, ClapBringsPalmsToTheGapAndBack) {
  const Trace t = LoadTraceFile(kTraces + "clap_only.yaml");
  ASSERT_EQ(t.frames.size(), 701u);
  const Vector3d left(-0.15, 0.2, 0.0);
  const Vector3d right(0.15, 0.2, 0.0);
  for (const double tc : {1.0, 2.5}) {
    const auto k = static_cast<std::size_t>(std::lround(tc * 200));
    const HandFrame& f = t.frames[k];
    ASSERT_TRUE(f.both_present());
    EXPECT_NEAR((f.right().palm_position - f.left().palm_position).norm(), 0.030, 1e-9);
    // symmetric about the midpoint, on the line between the palms, at rest
    EXPECT_NEAR(f.left().palm_position.x(), -0.015, 1e-12);
    EXPECT_EQ(f.left().palm_position.y(), 0.2);
    EXPECT_EQ(f.left().palm_position.z(), 0.0);
    EXPECT_NEAR(f.left().palm_velocity.norm(), 0.0, 1e-12);
    // untouched outside [tc - 0.12, tc + 0.12]
    for (const std::size_t j : {k - 25, k + 25, k + 40}) {
      EXPECT_EQ(t.frames[j].left().palm_position, left) << j;
      EXPECT_EQ(t.frames[j].right().palm_position, right) << j;
      EXPECT_EQ(t.frames[j].right().palm_velocity, Vector3d::Zero()) << j;
    }
    EXPECT_NEAR((t.frames[k + 24].left().palm_position - left).norm(), 0.0, 1e-12);
  }

  // fast: peak palm speed 135 mm * 1.5 / 0.12 s = 1.6875 m/s, closing toward each other
  double peak = 0.0;
  for (const HandFrame& f : t.frames) peak = std::max(peak, f.left().palm_velocity.norm());
  EXPECT_GT(peak, 1.6);
  EXPECT_LE(peak, 1.6875 + 1e-9);
  EXPECT_GT(t.frames[190].left().palm_velocity.x(), 1.0);
  EXPECT_LT(t.frames[190].right().palm_velocity.x(), -1.0);
}

TEST(TraceTest, PalmVelocityIsTheDerivativeOfThePath) {
  // smooth keyframes with a clap while both palms move: central differences at 20 kHz
  // agree with the analytic velocity (to O(h) where smoothstep's second derivative jumps)
  const Trace t = LoadTraceString(R"(version: 1
duration_s: 2
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
    keyframes:
      - {t: 2.0, palm_mm: [-100, 300, -150], ease: smooth}
  right:
    start: {palm_mm: [200, 150, 50]}
    keyframes:
      - {t: 1.5, palm_mm: [120, 250, -50], ease: smooth}
events:
  - {t: 0.9, clap: {approach_s: 0.2, gap_mm: 10}}
)",
                                  "inline", 20000.0);
  double peak = 0.0;
  for (std::size_t k = 1; k + 1 < t.frames.size(); ++k) {
    for (int s = 0; s < 2; ++s) {
      const Vector3d fd = (t.frames[k + 1].hands[s].palm_position -
                           t.frames[k - 1].hands[s].palm_position) *
                          (20000.0 / 2.0);
      const Vector3d v = t.frames[k].hands[s].palm_velocity;
      ASSERT_LT((fd - v).norm(), 1e-3) << "frame " << k << " hand " << s;
      peak = std::max(peak, v.norm());
    }
  }
  EXPECT_GT(peak, 1.0);
  const HandFrame& clap = t.frames[18000];
  EXPECT_NEAR((clap.right().palm_position - clap.left().palm_position).norm(), 0.010, 1e-9);
}

constexpr char kStates[] = R"(version: 1
duration_s: 3
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
  right:
    start: {palm_mm: [150, 200, 0]}
events:
  - {t: 0.5, fist: left, until: 1.0}
  - {t: 0.75, tap: {hand: right, finger: ring}}
  - {t: 1.2, tap: {hand: left, finger: index, duration_s: 0.05}}
  - {t: 1.5, thumb_shift: both, until: 1.6}
  - {t: 1.7, pinch: right, until: 2.0}
  - {t: 2.2, lost: left, until: 2.3}
  - {t: 2.25, lost: both, until: 2.5}
)";

TEST(TraceTest, HandStatesHoldExactlyOnTheirIntervals) {
  const Trace t = LoadTraceString(kStates, "inline");
  ASSERT_EQ(t.frames.size(), 601u);
  // k / 200 s inside [a, b) <=> 200 a <= k < 200 b
  const auto in = [](std::size_t k, int a, int b) {
    return static_cast<int>(k) >= a && static_cast<int>(k) < b;
  };
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const HandFrame& f = t.frames[k];
    SCOPED_TRACE(k);
    const bool left_lost = in(k, 440, 500);
    const bool right_lost = in(k, 450, 500);
    ASSERT_EQ(f.left().present, !left_lost);
    ASSERT_EQ(f.right().present, !right_lost);
    if (!left_lost) {
      const Hand& h = f.left();
      const bool fist = in(k, 100, 200);
      EXPECT_EQ(h.id, 1);
      EXPECT_EQ(h.grab_strength, fist ? 1.0 : 0.0);
      EXPECT_EQ(h.pinch_strength, 0.0);
      EXPECT_EQ(h.confidence, 1.0);
      EXPECT_EQ(h.fingers[0].extended, !fist);
      EXPECT_EQ(h.fingers[1].extended, !fist && !in(k, 240, 250));
      for (int i = 2; i < kFingersPerHand; ++i) EXPECT_EQ(h.fingers[i].extended, !fist);
      EXPECT_NEAR(AngleDeg(h.fingers[0].direction, h.direction), in(k, 300, 320) ? 65.0 : 20.0,
                  1e-9);
    }
    if (!right_lost) {
      const Hand& h = f.right();
      EXPECT_EQ(h.id, 2);
      EXPECT_EQ(h.grab_strength, 0.0);
      EXPECT_EQ(h.pinch_strength, in(k, 340, 400) ? 1.0 : 0.0);
      for (int i = 0; i < kFingersPerHand; ++i) {
        EXPECT_EQ(h.fingers[i].extended, !(i == 3 && in(k, 150, 180)));
      }
      EXPECT_NEAR(AngleDeg(h.fingers[0].direction, h.direction), in(k, 300, 320) ? 65.0 : 20.0,
                  1e-9);
    }
  }
}

TEST(TraceTest, FingerGeometry) {
  const Trace t = LoadTraceString(kStates, "inline");
  const Hand& neutral = t.frames[0].right();
  const Hand& tapped = t.frames[160].right();     // ring tapped
  const Hand& shifted = t.frames[310].right();    // thumb shifted
  const Hand& fist = t.frames[150].left();        // left fist

  // neutral tips: palm + hand-frame offsets (mm), the left hand mirrored in x
  EXPECT_EQ(neutral.fingers[0].tip_position, Vector3d(0.09, 0.2, -0.04));
  EXPECT_EQ(neutral.fingers[2].tip_position, Vector3d(0.145, 0.2, -0.1));
  EXPECT_EQ(neutral.fingers[4].tip_position, Vector3d(0.192, 0.2, -0.075));
  EXPECT_EQ(t.frames[0].left().fingers[4].tip_position, Vector3d(-0.192, 0.2, -0.075));
  EXPECT_EQ(t.frames[0].left().fingers[0].tip_position, Vector3d(-0.09, 0.2, -0.04));
  EXPECT_NEAR((neutral.fingers[1].direction - Vector3d(-30, 0, -90).normalized()).norm(), 0.0,
              1e-15);
  // the thumb leans toward the thumb side: -x on the right hand, +x on the left
  EXPECT_LT(neutral.fingers[0].direction.x(), 0.0);
  EXPECT_GT(t.frames[0].left().fingers[0].direction.x(), 0.0);

  // a tap: 25 mm along the palm normal, direction from the palm
  EXPECT_EQ(tapped.fingers[3].tip_position, Vector3d(0.17, 0.175, -0.092));
  EXPECT_NEAR((tapped.fingers[3].tip_position - tapped.palm_position).dot(tapped.palm_normal),
              0.025, 1e-12);
  EXPECT_NEAR((tapped.fingers[3].direction - Vector3d(20, -25, -92).normalized()).norm(), 0.0,
              1e-15);

  // a shifted thumb: tip swung out about its pivot, still in the palm plane
  EXPECT_NEAR(shifted.fingers[0].tip_position.x(), 0.15 - 0.0882143821855, 1e-12);
  EXPECT_NEAR(shifted.fingers[0].tip_position.z(), -0.0141462820477, 1e-12);
  EXPECT_EQ(shifted.fingers[0].tip_position.y(), 0.2);

  // a fist: tips curled under the palm
  EXPECT_EQ(fist.fingers[1].tip_position, Vector3d(-0.12, 0.17, -0.035));
  EXPECT_EQ(fist.fingers[0].tip_position, Vector3d(-0.13, 0.165, -0.055));
  EXPECT_NEAR(AngleDeg(fist.fingers[0].direction, fist.direction), 20.0, 1e-9);
}

TEST(TraceTest, EveryPrimitiveExample) {
  const Trace t = LoadTraceFile(kTraces + "every_primitive.yaml");
  ASSERT_EQ(t.frames.size(), 1201u);
  const HandFrame& clap = t.frames[100];
  EXPECT_NEAR((clap.right().palm_position - clap.left().palm_position).norm(), 0.020, 0.005);
  EXPECT_EQ(t.frames[250].left().grab_strength, 1.0);
  EXPECT_FALSE(t.frames[361].right().fingers[1].extended);
  EXPECT_FALSE(t.frames[470].left().fingers[4].extended);
  EXPECT_TRUE(t.frames[480].left().fingers[4].extended);
  EXPECT_NEAR(AngleDeg(t.frames[800].right().fingers[0].direction, t.frames[800].right().direction),
              65.0, 1e-9);
  EXPECT_EQ(t.frames[820].left().pinch_strength, 1.0);
  EXPECT_FALSE(t.frames[1000].left().present);
  EXPECT_FALSE(t.frames[1099].right().present);
  EXPECT_TRUE(t.frames[1100].both_present());
}

TEST(TraceTest, SameSeedSameBitsOtherSeedOtherNoise) {
  const Trace a = LoadTraceFile(kTraces + "every_primitive.yaml");
  const Trace b = LoadTraceFile(kTraces + "every_primitive.yaml");
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    ASSERT_TRUE(SameFrame(a.frames[k], b.frames[k])) << k;
  }

  // another seed moves positions, never times, states or velocities
  const std::string base = R"(version: 1
duration_s: 1
noise: {position_mm: 0.3}
hands:
  right:
    start: {palm_mm: [0, 200, 0]}
)";
  const Trace s1 = LoadTraceString(base + "seed: 1\n", "x");
  const Trace s1_default = LoadTraceString(base, "x");
  const Trace s2 = LoadTraceString(base + "seed: 2\n", "x");
  int differ = 0;
  for (std::size_t k = 0; k < s1.frames.size(); ++k) {
    ASSERT_TRUE(SameFrame(s1.frames[k], s1_default.frames[k]));
    if (s1.frames[k].right().palm_position != s2.frames[k].right().palm_position) ++differ;
    EXPECT_EQ(s1.frames[k].right().palm_velocity, s2.frames[k].right().palm_velocity);
    EXPECT_EQ(s1.frames[k].right().direction, s2.frames[k].right().direction);
  }
  EXPECT_EQ(differ, 201);
}

TEST(TraceTest, NoiseHasTheRequestedSigma) {
  const Trace t = LoadTraceString(R"(version: 1
duration_s: 10
seed: 42
noise: {position_mm: 0.3}
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
  right:
    start: {palm_mm: [150, 200, 0], rpy_deg: [10, 20, 30]}
)",
                                  "x");
  const Trace clean = LoadTraceString(R"(version: 1
duration_s: 10
hands:
  left:
    start: {palm_mm: [-150, 200, 0]}
  right:
    start: {palm_mm: [150, 200, 0], rpy_deg: [10, 20, 30]}
)",
                                      "x");
  // 2001 frames x 2 hands x 6 points x 3 coordinates
  double sum = 0.0;
  double sum_sq = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    for (int s = 0; s < 2; ++s) {
      const Hand& h = t.frames[k].hands[s];
      const Hand& c = clean.frames[k].hands[s];
      Vector3d e = (h.palm_position - c.palm_position) * 1000.0;
      for (int i = 0; i < 3; ++i, ++n) sum += e[i], sum_sq += e[i] * e[i];
      for (int f = 0; f < kFingersPerHand; ++f) {
        e = (h.fingers[f].tip_position - c.fingers[f].tip_position) * 1000.0;
        for (int i = 0; i < 3; ++i, ++n) sum += e[i], sum_sq += e[i] * e[i];
      }
      EXPECT_EQ(h.palm_velocity, c.palm_velocity);
      EXPECT_EQ(h.palm_normal, c.palm_normal);
    }
  }
  ASSERT_EQ(n, 72036);
  const double mean = sum / n;
  const double sigma = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.01);     // 5 standard errors
  EXPECT_NEAR(sigma, 0.3, 0.015);   // 5 %, about 20 standard errors
}

}  // namespace
}  // namespace handjog::hand
