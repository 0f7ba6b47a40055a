// The gesture stage's outputs are bitwise those of its plain definition. The
// reference below is the stage written the straightforward way (every check and
// angle computed on every frame, with the same Eigen and libm calls); the recogniser
// takes shortcuts (squared norms against squared limits, thumb thresholds on the
// cosine, angles kept while a hand's orientation is bitwise unchanged). Every trace in
// traces/, then seeded hostile variants of it, go through both, and every output
// field, verdict and counter is compared bit for bit.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/files.h"
#include "gesture/gesture_recognizer.h"
#include "gesture/sanitizer.h"
#include "gesture/sphere.h"
#include "gesture/thumb_shift_detector.h"
#include "hand/trace.h"
#include "test_frames.h"

namespace handjog::gesture {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- the reference: the gesture stage as its documentation states it -------------

bool RefFinite(const Hand& h) {
  bool ok = h.palm_position.allFinite() && h.palm_velocity.allFinite() &&
            h.palm_normal.allFinite() && h.direction.allFinite() &&
            std::isfinite(h.grab_strength) && std::isfinite(h.pinch_strength) &&
            std::isfinite(h.confidence);
  for (const Finger& f : h.fingers) ok = ok && f.tip_position.allFinite() && f.direction.allFinite();
  return ok;
}

bool RefUnit(const Vector3d& v, double tol) { return std::abs(v.norm() - 1.0) <= tol; }

bool RefPlausible(const Hand& h, const SanitizerConfig& c) {
  bool ok = h.palm_position.norm() <= c.max_distance_m &&
            h.palm_velocity.norm() <= c.max_palm_speed_mps &&
            RefUnit(h.palm_normal, c.unit_tolerance) && RefUnit(h.direction, c.unit_tolerance) &&
            h.grab_strength >= 0.0 && h.grab_strength <= 1.0 && h.pinch_strength >= 0.0 &&
            h.pinch_strength <= 1.0;
  for (const Finger& f : h.fingers) {
    ok = ok && f.tip_position.norm() <= c.max_distance_m && RefUnit(f.direction, c.unit_tolerance);
  }
  return ok;
}

FrameVerdict RefContents(const HandFrame& f, const SanitizerConfig& c) {
  for (const Hand& h : f.hands) {
    if (h.present && !RefFinite(h)) return FrameVerdict::kNonFinite;
  }
  for (const Hand& h : f.hands) {
    if (h.present && !RefPlausible(h, c)) return FrameVerdict::kAbsurd;
  }
  return FrameVerdict::kOk;
}

double RefAtan2(double y, double x) {
  if (std::abs(y) < 1e-12 && std::abs(x) < 1e-12) return 0.0;
  return std::atan2(y, x);
}

Vector3d RefAngles(const Hand& h) {
  const Vector3d& d = h.direction;
  const Vector3d& n = h.palm_normal;
  return Vector3d(RefAtan2(d.y(), -d.z()), RefAtan2(-d.x(), -d.z()), RefAtan2(n.x(), -n.y()));
}

double RefThumbAngle(const Hand& h) {
  const Vector3d& t = h.fingers[0].direction;
  const Vector3d& d = h.direction;
  const double norms = t.norm() * d.norm();
  if (norms <= 0.0) return 0.0;
  return std::acos(std::clamp(t.dot(d) / norms, -1.0, 1.0));
}

class Reference {
 public:
  explicit Reference(const GestureConfig& c) : c_(c) {}

  const Gestures& Update(const HandFrame* frame) {
    out_.frame_fresh = false;
    out_.clap = false;
    out_.tap = -1;
    if (frame == nullptr) return out_;
    const HandFrame& f = *frame;
    verdict_ = RefContents(f, c_.sanitizer);
    if (verdict_ == FrameVerdict::kOk && has_last_ && f.timestamp <= last_ts_) {
      verdict_ = FrameVerdict::kNotMonotonic;
    }
    if (verdict_ != FrameVerdict::kOk) {
      ++dropped_;
      return out_;
    }
    has_last_ = true;
    last_ts_ = f.timestamp;

    out_.frame_fresh = true;
    out_.frame_timestamp = f.timestamp;
    out_.tracking = f.both_present();
    out_.sphere = Sphere{};
    if (f.both_present()) {
      out_.sphere.valid = true;
      out_.sphere.center = 0.5 * (f.left().palm_position + f.right().palm_position);
      out_.sphere.size = (f.left().palm_position - f.right().palm_position).norm();
      const Vector3d al = RefAngles(f.left());
      const Vector3d ar = RefAngles(f.right());
      for (int i = 0; i < 3; ++i) out_.sphere.rotation[i] = MeanAngle(al[i], ar[i]);   // (no cut touched it; sphere_test's)
    }
    for (int s = 0; s < 2; ++s) {
      out_.hand_rotation[s] = f.hands[s].present ? RefAngles(f.hands[s]) : Vector3d::Zero();
    }
    out_.clap = Clap(f);
    for (int s = 0; s < 2; ++s) {
      const Hand& h = f.hands[s];
      if (!h.present) {
        fist_[s] = false;
      } else {
        if (!fist_[s] && h.grab_strength > c_.fist.on_above) fist_[s] = true;
        if (fist_[s] && h.grab_strength < c_.fist.off_below) fist_[s] = false;
      }
    }
    out_.left_fist = fist_[0];
    out_.right_fist = fist_[1];
    out_.tap = Tap(f);
    for (int s = 0; s < 2; ++s) {
      const Hand& h = f.hands[s];
      if (!c_.thumb_shift.enabled || !h.present) {
        thumb_[s] = false;
      } else {
        const double a = RefThumbAngle(h);
        const double on = c_.thumb_shift.on_above_deg * std::numbers::pi / 180.0;
        const double off = c_.thumb_shift.off_below_deg * std::numbers::pi / 180.0;
        if (!thumb_[s] && a > on) thumb_[s] = true;
        if (thumb_[s] && a < off) thumb_[s] = false;
      }
    }
    out_.left_thumb_shift = thumb_[0];
    out_.right_thumb_shift = thumb_[1];
    return out_;
  }

  FrameVerdict verdict() const { return verdict_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  bool Clap(const HandFrame& f) {
    const TimeNs t = f.timestamp;
    if (!f.both_present() ||
        (clapped_ && t - last_clap_ < SecondsToNs(c_.clap.refractory_s))) {
      armed_ = false;
      return false;
    }
    const double speed = f.left().palm_velocity.norm() + f.right().palm_velocity.norm();
    const double distance = (f.left().palm_position - f.right().palm_position).norm();
    if (armed_ && t - armed_at_ > SecondsToNs(c_.clap.window_s)) armed_ = false;
    if (!armed_ && speed > c_.clap.speed_threshold_mps) {
      armed_ = true;
      armed_at_ = t;
    }
    if (armed_ && distance < c_.clap.distance_threshold_m) {
      armed_ = false;
      clapped_ = true;
      last_clap_ = t;
      return true;
    }
    return false;
  }

  std::int8_t Tap(const HandFrame& f) {
    std::int8_t tapped = -1;
    for (int s = 0; s < 2; ++s) {
      const Hand& h = f.hands[s];
      for (int k = 0; k < 4; ++k) {
        Track& t = tracks_[s * 4 + k];
        if (!h.present) {
          t = Track{};
          continue;
        }
        const bool extended = h.fingers[k + 1].extended;
        if (t.known && t.extended && !extended) {
          t.pressing = true;
          t.spoiled = false;
          t.pressed_at = f.timestamp;
        }
        if (t.pressing && fist_[s]) t.spoiled = true;
        if (t.known && !t.extended && extended && t.pressing) {
          const TimeNs held = f.timestamp - t.pressed_at;
          if (!t.spoiled && held >= SecondsToNs(c_.tap.min_press_s) &&
              held <= SecondsToNs(c_.tap.max_press_s) && tapped < 0) {
            tapped = static_cast<std::int8_t>(s * 4 + k);
          }
          t.pressing = false;
        }
        t.known = true;
        t.extended = extended;
      }
    }
    return tapped;
  }

  struct Track {
    bool known = false, extended = true, pressing = false, spoiled = false;
    TimeNs pressed_at = 0;
  };

  GestureConfig c_;
  Gestures out_{};
  FrameVerdict verdict_ = FrameVerdict::kOk;
  std::uint64_t dropped_ = 0;
  bool has_last_ = false;
  TimeNs last_ts_ = 0;
  bool armed_ = false, clapped_ = false;
  TimeNs armed_at_ = 0, last_clap_ = 0;
  std::array<bool, 2> fist_{}, thumb_{};
  std::array<Track, 8> tracks_{};
};

// ---- comparison ----------------------------------------------------------------

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// true when every field is bitwise equal; records a failure naming the field otherwise
::testing::AssertionResult SameGestures(const Gestures& a, const Gestures& b) {
  std::string diff;
  auto flag = [&](const char* name, bool x, bool y) {
    if (x != y) diff += std::string(" ") + name;
  };
  auto vec = [&](const char* name, const Vector3d& x, const Vector3d& y) {
    for (int i = 0; i < 3; ++i) {
      if (Bits(x[i]) != Bits(y[i])) diff += std::string(" ") + name + "[" + std::to_string(i) + "]";
    }
  };
  flag("frame_fresh", a.frame_fresh, b.frame_fresh);
  if (a.frame_timestamp != b.frame_timestamp) diff += " frame_timestamp";
  flag("tracking", a.tracking, b.tracking);
  flag("clap", a.clap, b.clap);
  flag("left_fist", a.left_fist, b.left_fist);
  flag("right_fist", a.right_fist, b.right_fist);
  if (a.tap != b.tap) diff += " tap";
  flag("left_thumb_shift", a.left_thumb_shift, b.left_thumb_shift);
  flag("right_thumb_shift", a.right_thumb_shift, b.right_thumb_shift);
  flag("sphere.valid", a.sphere.valid, b.sphere.valid);
  vec("sphere.center", a.sphere.center, b.sphere.center);
  if (Bits(a.sphere.size) != Bits(b.sphere.size)) diff += " sphere.size";
  vec("sphere.rotation", a.sphere.rotation, b.sphere.rotation);
  vec("hand_rotation[0]", a.hand_rotation[0], b.hand_rotation[0]);
  vec("hand_rotation[1]", a.hand_rotation[1], b.hand_rotation[1]);
  if (diff.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "differs in" << diff;
}

// Feeds the frames through both, with an empty cycle after every fourth frame (the
// stack's 250 Hz cycle over 200 Hz frames); returns how many frames were dropped.
std::uint64_t RunBoth(const std::vector<HandFrame>& frames, const GestureConfig& config,
                      const std::string& what) {
  GestureRecognizer fast;
  fast.Configure(config);
  Reference ref(config);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Gestures& a = fast.Update(&frames[i]);
    const Gestures& b = ref.Update(&frames[i]);
    EXPECT_TRUE(SameGestures(a, b)) << what << " frame " << i;
    EXPECT_EQ(fast.last_verdict(), ref.verdict()) << what << " frame " << i;
    EXPECT_EQ(fast.dropped_frames(), ref.dropped()) << what << " frame " << i;
    if (::testing::Test::HasFailure()) return ref.dropped();  // one report, not thousands
    if (i % 4 == 3) {
      EXPECT_TRUE(SameGestures(fast.Update(nullptr), ref.Update(nullptr))) << what;
    }
  }
  return ref.dropped();
}

std::vector<std::string> TraceFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(handjog::testing::kRoot + "/traces")) {
    const std::string ext = e.path().extension().string();
    if (ext == ".yaml" || ext == ".jsonl") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// ---- hostile variants ------------------------------------------------------------

// a value chosen to sit on, just inside or just outside a limit, or to be garbage
double Nasty(std::mt19937_64& rng, double limit) {
  switch (std::uniform_int_distribution<int>(0, 9)(rng)) {
    case 0: return kNaN;
    case 1: return kInf;
    case 2: return -kInf;
    case 3: return 1e300;
    case 4: return -0.0;
    case 5: return 0.0;
    case 6: return limit;
    case 7: return std::nextafter(limit, kInf);
    case 8: return std::nextafter(limit, -kInf);
    default: return -limit;
  }
}

// v scaled so its norm sits at (or a few ulps around) a limit
Vector3d AtNorm(std::mt19937_64& rng, const Vector3d& v, double norm) {
  const Vector3d u = v.norm() > 0.0 ? Vector3d(v / v.norm()) : Vector3d(1.0, 0.0, 0.0);
  Vector3d w = u * norm;
  const int i = std::uniform_int_distribution<int>(0, 2)(rng);
  const int steps = std::uniform_int_distribution<int>(-3, 3)(rng);
  for (int s = 0; s < std::abs(steps); ++s) w[i] = std::nextafter(w[i], steps > 0 ? kInf : -kInf);
  return w;
}

// One mutation of a frame: a field set to garbage or onto a limit, a hand dropped, a
// zero or signed-zero vector, a thumb near a threshold, a timestamp repeated.
void Mutate(std::mt19937_64& rng, const SanitizerConfig& c, const ThumbShiftConfig& t,
            TimeNs previous_timestamp, HandFrame* f) {
  Hand& h = f->hands[std::uniform_int_distribution<int>(0, 1)(rng)];
  Finger& finger = h.fingers[std::uniform_int_distribution<int>(0, 4)(rng)];
  const int axis = std::uniform_int_distribution<int>(0, 2)(rng);
  const double tol = c.unit_tolerance;
  const double unit_edge = std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0 + tol : 1.0 - tol;
  switch (std::uniform_int_distribution<int>(0, 17)(rng)) {
    case 0: h.palm_position[axis] = Nasty(rng, c.max_distance_m); break;
    case 1: h.palm_position = AtNorm(rng, h.palm_position, c.max_distance_m); break;
    case 2: h.palm_velocity = AtNorm(rng, h.palm_velocity, c.max_palm_speed_mps); break;
    case 3: h.palm_velocity[axis] = Nasty(rng, c.max_palm_speed_mps); break;
    case 4: h.palm_normal = AtNorm(rng, h.palm_normal, unit_edge); break;
    case 5: h.direction = AtNorm(rng, h.direction, unit_edge); break;
    case 6: finger.direction = AtNorm(rng, finger.direction, unit_edge); break;
    case 7: finger.tip_position = AtNorm(rng, finger.tip_position, c.max_distance_m); break;
    case 8: finger.tip_position[axis] = Nasty(rng, 1.0); break;
    case 9: h.grab_strength = Nasty(rng, std::uniform_int_distribution<int>(0, 1)(rng)); break;
    case 10: h.pinch_strength = Nasty(rng, 1.0); break;
    case 11: h.confidence = Nasty(rng, 1.0); break;
    case 12: h.present = !h.present; break;
    case 13: h.direction[axis] = -h.direction[axis]; break;  // 0 -> -0 flips atan2's sign
    case 14: h.palm_normal[axis] = h.palm_normal[axis] == 0.0 ? -0.0 : h.palm_normal[axis]; break;
    case 15: {
      // the thumb a hair either side of a threshold, unit or not
      const double deg = std::uniform_int_distribution<int>(0, 1)(rng) ? t.on_above_deg : t.off_below_deg;
      const double a = deg * std::numbers::pi / 180.0 +
                       std::uniform_real_distribution<double>(-1e-12, 1e-12)(rng);
      const Vector3d d = h.direction;
      const Vector3d side = d.unitOrthogonal();
      h.fingers[0].direction = std::cos(a) * d + std::sin(a) * side;
      break;
    }
    case 16: h.fingers[0].direction = Vector3d::Zero(); break;
    default: f->timestamp = previous_timestamp; break;
  }
}

// ---- the tests -------------------------------------------------------------------

TEST(GestureEquivalenceTest, EveryTraceGivesTheReferenceOutputsBitwise) {
  const std::vector<std::string> files = TraceFiles();
  ASSERT_GT(files.size(), 40u);
  std::size_t frames = 0;
  for (const std::string& file : files) {
    const hand::Trace trace = hand::LoadTraceFile(file);
    frames += trace.frames.size();
    RunBoth(trace.frames, GestureConfig{}, file);
    if (HasFailure()) return;
  }
  EXPECT_GT(frames, 50000u);
}

TEST(GestureEquivalenceTest, HostileVariantsOfEveryTraceGiveTheReferenceOutputs) {
  // two configurations: the defaults and tight, odd limits that every trace crosses
  GestureConfig odd;
  odd.sanitizer.max_distance_m = 0.35;
  odd.sanitizer.max_palm_speed_mps = 0.6;
  odd.sanitizer.unit_tolerance = 1e-9;
  odd.thumb_shift.on_above_deg = 21.0;
  odd.thumb_shift.off_below_deg = 19.5;
  odd.tap.min_press_s = 0.0;
  std::mt19937_64 rng(18);
  std::uint64_t dropped = 0;
  for (const GestureConfig& config : {GestureConfig{}, odd}) {
    for (const std::string& file : TraceFiles()) {
      std::vector<HandFrame> frames = hand::LoadTraceFile(file).frames;
      for (std::size_t i = 0; i < frames.size(); ++i) {
        // about one frame in five gets one to three mutations
        if (std::uniform_int_distribution<int>(0, 4)(rng) != 0) continue;
        const int n = std::uniform_int_distribution<int>(1, 3)(rng);
        const TimeNs previous = i > 0 ? frames[i - 1].timestamp : 0;
        for (int k = 0; k < n; ++k) Mutate(rng, config.sanitizer, config.thumb_shift, previous, &frames[i]);
      }
      dropped += RunBoth(frames, config, file + " (hostile)");
      if (HasFailure()) return;
    }
  }
  // the variants reach the sanitizer's every verdict, not just kOk
  EXPECT_GT(dropped, 10000u);
}

TEST(GestureEquivalenceTest, SignedZeroDirectionsAreNotTakenForTheSameOrientation) {
  // atan2(+0, 1) = +0 but atan2(-0, 1) = -0: a hand whose direction changes only in
  // the sign of a zero has new angles, although the two directions compare equal
  HandFrame a = testing::TwoHands(0);
  HandFrame b = testing::TwoHands(testing::kFramePeriodNs);
  a.left().direction.x() = -0.0;  // yaw = atan2(-x, -z) = atan2(+0, 1) = +0
  b.left().direction.x() = 0.0;   // atan2(-0, 1) = -0
  ASSERT_TRUE(a.left().direction == b.left().direction);
  GestureRecognizer r;
  r.Configure(GestureConfig{});
  EXPECT_EQ(Bits(r.Update(&a).hand_rotation[0].y()), Bits(0.0));
  EXPECT_EQ(Bits(r.Update(&b).hand_rotation[0].y()), Bits(-0.0));
  a.timestamp = 2 * testing::kFramePeriodNs;
  EXPECT_EQ(Bits(r.Update(&a).hand_rotation[0].y()), Bits(0.0));
}

}  // namespace
}  // namespace handjog::gesture
