#include "teach/trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/errors.h"
#include "kinematics/kinematics.h"
#include "safety/limits.h"

namespace handjog::teach {

MotionLimits PlanningLimits(const kinematics::RobotModel& model,
                            const safety::SafetyConfig& safety, double fraction) {
  MotionLimits m;
  m.joint_speed = model.max_velocity() * (safety.joint_speed_scale * fraction);
  m.joint_accel = safety.joint_accel * fraction;
  m.tcp_speed = safety.cartesian_speed * fraction;
  return m;
}

namespace {

// quintic minimum-jerk profile s(u), u in [0, 1]
double Quintic(double u) { return u * u * u * (10.0 + u * (-15.0 + 6.0 * u)); }

std::vector<ActionSample> SampleBlend(const Vector6d& q0, const Vector6d& q1, double gripper,
                                      long steps, double period_s) {
  std::vector<ActionSample> out(static_cast<std::size_t>(steps) + 1);
  for (long k = 0; k <= steps; ++k) {
    ActionSample& s = out[static_cast<std::size_t>(k)];
    s.t = static_cast<double>(k) * period_s;
    s.q = q0 + (q1 - q0) * Quintic(static_cast<double>(k) / static_cast<double>(steps));
    s.gripper = gripper;
  }
  // velocity consistent with the samples: what the filter's integration will command
  for (long k = 0; k < steps; ++k)
    out[static_cast<std::size_t>(k)].qd =
        (out[static_cast<std::size_t>(k) + 1].q - out[static_cast<std::size_t>(k)].q) / period_s;
  out.back().qd.setZero();
  return out;
}

double MaxTcpSpeed(const kinematics::RobotModel& model, const std::vector<ActionSample>& s,
                   double period_s) {
  double vmax = 0.0;
  Vector3d prev = kinematics::TcpPose(model, s.front().q).translation();
  for (std::size_t k = 1; k < s.size(); ++k) {
    const Vector3d p = kinematics::TcpPose(model, s[k].q).translation();
    vmax = std::max(vmax, (p - prev).norm() / period_s);
    prev = p;
  }
  return vmax;
}

}  // namespace

std::vector<ActionSample> JointBlend(const kinematics::RobotModel& model, const Vector6d& q0,
                                     const Vector6d& q1, double gripper,
                                     const MotionLimits& limits, double period_s) {
  const Vector6d dq = (q1 - q0).cwiseAbs();
  if (dq.maxCoeff() < 1e-9) {
    ActionSample s;
    s.q = q1;
    s.gripper = gripper;
    return {s};
  }
  // quintic peaks: speed 1.875 d / T, acceleration 5.7735 d / T^2
  double t = 0.0;
  for (int j = 0; j < kNumJoints; ++j) {
    if (limits.joint_speed[j] > 0.0) t = std::max(t, 1.875 * dq[j] / limits.joint_speed[j]);
    if (limits.joint_accel > 0.0) t = std::max(t, std::sqrt(5.7735 * dq[j] / limits.joint_accel));
  }
  long steps = std::max(1L, static_cast<long>(std::ceil(t / period_s)));
  std::vector<ActionSample> out = SampleBlend(q0, q1, gripper, steps, period_s);
  // stretch until the TCP speed (by FK of the samples) is within the cap
  if (limits.tcp_speed > 0.0) {
    for (int iter = 0; iter < 20; ++iter) {
      const double v = MaxTcpSpeed(model, out, period_s);
      if (v <= limits.tcp_speed) break;
      steps = static_cast<long>(std::ceil(static_cast<double>(steps) * v / limits.tcp_speed * 1.02));
      out = SampleBlend(q0, q1, gripper, steps, period_s);
    }
  }
  return out;
}

Action TimeScaled(const Action& action, double scale) {
  if (!(scale > 0.0 && scale <= 4.0))
    throw InputError("--scale must be in (0, 4], got " + std::to_string(scale));
  Action out = action;
  if (action.samples.size() < 2 || scale == 1.0) return out;
  const double period = action.period_s;
  const double duration = action.duration_s() / scale;
  const std::size_t n = static_cast<std::size_t>(std::floor(duration / period + 1e-9)) + 1;
  out.samples.assign(n, ActionSample{});
  const std::size_t last = action.samples.size() - 1;
  for (std::size_t k = 0; k < n; ++k) {
    // the source instant of this sample, as a fractional index
    const double src = std::min(static_cast<double>(k) * scale, static_cast<double>(last));
    const std::size_t i = std::min(static_cast<std::size_t>(src), last);
    const std::size_t i1 = std::min(i + 1, last);
    const double f = src - static_cast<double>(i);
    ActionSample& s = out.samples[k];
    s.t = static_cast<double>(k) * period;
    s.q = action.samples[i].q * (1.0 - f) + action.samples[i1].q * f;
    s.gripper = action.samples[i].gripper;
  }
  // the last sample lands on the source's last pose
  out.samples.back().q = action.samples.back().q;
  for (std::size_t k = 0; k + 1 < n; ++k)
    out.samples[k].qd = (out.samples[k + 1].q - out.samples[k].q) / period;
  out.samples.back().qd = action.samples.back().qd * scale;
  return out;
}

std::vector<BuildItem> ParseBuildSpec(const std::string& spec) {
  auto fail = [&spec](std::size_t k, const std::string& what) -> InputError {
    return InputError("build spec \"" + spec + "\": item " + std::to_string(k) + " " + what);
  };
  std::vector<BuildItem> items;
  if (spec.empty()) throw InputError("build spec is empty");
  std::size_t start = 0;
  for (std::size_t k = 1;; ++k) {
    const std::size_t comma = spec.find(',', start);
    const std::string item =
        spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw fail(k, "is empty");
    BuildItem b;
    if (item.rfind("rest:", 0) == 0) {
      const std::string num = item.substr(5);
      char* end = nullptr;
      b.rest_s = std::strtod(num.c_str(), &end);
      if (num.empty() || end != num.c_str() + num.size() || !std::isfinite(b.rest_s) ||
          !(b.rest_s > 0.0) || b.rest_s > 3600.0)
        throw fail(k, "\"" + item + "\": a rest needs seconds in (0, 3600], e.g. rest:1.5");
    } else {
      const std::size_t star = item.find('*');
      b.name = item.substr(0, star);
      const std::string why = NameProblem(b.name);
      if (!why.empty()) throw fail(k, "\"" + item + "\": the name " + why);
      if (star != std::string::npos) {
        const std::string num = item.substr(star + 1);
        char* end = nullptr;
        const long n = std::strtol(num.c_str(), &end, 10);
        if (num.empty() || end != num.c_str() + num.size() || n < 1 || n > 1000)
          throw fail(k, "\"" + item + "\": a repeat needs a count 1..1000, e.g. wave*3");
        b.repeats = static_cast<int>(n);
      }
    }
    items.push_back(b);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

namespace {

void Append(std::vector<ActionSample>* out, const std::vector<ActionSample>& piece,
            double period_s) {
  // the piece's first sample is the last one already there (same pose): skip it
  const std::size_t from = out->empty() ? 0 : 1;
  for (std::size_t k = from; k < piece.size(); ++k) {
    ActionSample s = piece[k];
    s.t = static_cast<double>(out->size()) * period_s;
    out->push_back(s);
  }
}

}  // namespace

Action Compose(const std::vector<BuildItem>& items,
               const std::function<Action(const std::string&)>& load,
               const kinematics::RobotModel& model, const MotionLimits& limits,
               double period_s) {
  Action out;
  out.period_s = period_s;
  std::vector<ActionSample>& s = out.samples;
  bool any_action = false;
  for (const BuildItem& item : items) {
    if (item.name.empty()) {
      if (s.empty()) continue;   // a leading rest holds nothing yet; it starts at the first action
      ActionSample hold = s.back();
      hold.qd.setZero();
      s.back().qd.setZero();
      const long n = std::lround(item.rest_s / period_s);
      std::vector<ActionSample> rest(static_cast<std::size_t>(n) + 1, hold);
      Append(&s, rest, period_s);
      continue;
    }
    const Action a = load(item.name);
    if (std::abs(a.period_s - period_s) > 1e-12)
      throw InputError("action \"" + item.name + "\" was taught at period " +
                       std::to_string(a.period_s) + " s, the build at " +
                       std::to_string(period_s) + " s");
    any_action = true;
    for (int r = 0; r < item.repeats; ++r) {
      // a safe transition from where the last piece ended to where this one starts
      if (!s.empty()) {
        s.back().qd.setZero();
        Append(&s, JointBlend(model, s.back().q, a.samples.front().q, s.back().gripper, limits,
                              period_s), period_s);
        s.back().gripper = a.samples.front().gripper;
      }
      Append(&s, a.samples, period_s);
    }
  }
  if (!any_action) throw InputError("build spec names no action");
  return out;
}

std::vector<std::string> ValidateAction(const Action& action, const kinematics::RobotModel& model,
                                        const safety::SafetyConfig& safety) {
  std::vector<std::string> problems;
  enum { kLimit, kSpeed, kTcpSpeed, kWall, kBox, kSelf, kGripper, kKinds };
  bool seen[kKinds] = {};
  char buf[256];
  auto report = [&](int kind, std::size_t k, const char* fmt, const std::string& what, double v) {
    if (seen[kind]) return;
    seen[kind] = true;
    std::snprintf(buf, sizeof buf, fmt, what.c_str(), v);
    problems.push_back("sample " + std::to_string(k + 1) + " (t=" +
                       std::to_string(action.samples[k].t).substr(0, 7) + " s): " + buf);
  };
  const Vector6d lo = model.lower().array() + safety.joint_stop * 0.5;
  const Vector6d hi = model.upper().array() - safety.joint_stop * 0.5;
  const Vector6d vmax = model.max_velocity() * safety.joint_speed_scale * 1.01;
  const double dt = action.period_s;
  kinematics::ChainFrames f;
  Vector3d prev_tcp = Vector3d::Zero();
  std::array<bool, safety::kMaxZones> holding{};
  bool was_open = true;
  for (std::size_t k = 0; k < action.samples.size(); ++k) {
    const ActionSample& s = action.samples[k];
    for (int j = 0; j < kNumJoints; ++j) {
      const std::string jn = "joint " + std::to_string(j + 1);
      if (s.q[j] < lo[j] || s.q[j] > hi[j])
        report(kLimit, k, "%s at %.4f rad is outside its limits", jn, s.q[j]);
      const double fd = k + 1 < action.samples.size()
                            ? std::abs(action.samples[k + 1].q[j] - s.q[j]) / dt : 0.0;
      const double v = std::max(std::abs(s.qd[j]), fd);
      if (v > vmax[j]) report(kSpeed, k, "%s speed %.3f rad/s is over its limit", jn, v);
    }
    if (s.gripper < 0.0 || s.gripper > 1.0)
      report(kGripper, k, "gripper%s %.3f is outside 0..1", "", s.gripper);
    kinematics::ComputeFrames(model, s.q, &f);
    const Vector3d tcp = f.tcp.translation();
    if (k > 0) {
      const double v = (tcp - prev_tcp).norm() / dt;
      if (v > safety.cartesian_speed * 1.05)
        report(kTcpSpeed, k, "TCP speed%s %.3f m/s is over the Cartesian cap", "", v);
    }
    prev_tcp = tcp;
    for (const safety::Wall& w : safety.walls) {
      const double d = w.normal.dot(tcp - w.point);
      if (d < 0.0) report(kWall, k, "the TCP is %.1f mm beyond wall %s", w.name, -d * 1e3);
    }
    // the grip rules of the live filter: an open gripper may enclose an object to be
    // gripped, and holds it once it closes around it (safety::GripRole)
    const bool open = s.gripper < safety::kGripperClosedAt;
    if (k == 0 || open != was_open)
      for (std::size_t bi = 0; bi < safety.boxes.size(); ++bi)
        holding[bi] = !open && safety::ClosesOn(safety, safety.boxes[bi], f);
    was_open = open;
    // every shape of the robot against every zone, and the shapes against each other
    const safety::ZoneReach reach = safety::MeasureReach(safety, f, open, holding.data());
    if (reach.zone < 0.0) {
      const std::string& shape = safety.shapes[static_cast<std::size_t>(reach.zone_shape)].name;
      if (reach.wall >= 0)
        report(kWall, k, "shape %s %.1f mm",
               shape + " crosses wall " + safety.walls[static_cast<std::size_t>(reach.wall)].name + " by",
               -reach.zone * 1e3);
      else
        report(kBox, k, "shape %s %.1f mm",
               shape + " enters keep-out box " + safety.boxes[static_cast<std::size_t>(reach.box)].name + " by",
               -reach.zone * 1e3);
    }
    if (reach.self < 0.0)
      report(kSelf, k, "shapes %s by %.1f mm",
             safety.shapes[static_cast<std::size_t>(reach.self_a)].name + " and " +
                 safety.shapes[static_cast<std::size_t>(reach.self_b)].name + " overlap",
             -reach.self * 1e3);
  }
  return problems;
}

Segmentation Segment(const Action& action, const SegmentParams& p) {
  Segmentation seg;
  const std::vector<ActionSample>& s = action.samples;
  const std::size_t n = s.size();
  if (n < 2) {
    if (n == 1) seg.pieces.push_back({0, 0, "end"});
    return seg;
  }
  // still[k]: every joint slower than the threshold (speed from the positions);
  // stopped[k]: slower than a tenth of it, where a pause really begins and ends (a
  // smooth stop spends a while just under the threshold)
  std::vector<bool> still(n), stopped(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, n - 1);
    const Vector6d v = (s[b].q - s[a].q) / (static_cast<double>(b - a) * action.period_s);
    still[k] = v.cwiseAbs().maxCoeff() < p.pause_speed;
    stopped[k] = v.cwiseAbs().maxCoeff() < 0.1 * p.pause_speed;
  }
  // cut candidates: (sample index, reason)
  std::vector<std::pair<std::size_t, const char*>> cuts;
  auto gripper_high = [&](std::size_t k) { return s[k].gripper >= p.gripper_step; };
  const auto min_pause = static_cast<std::size_t>(std::ceil(p.min_pause_s / action.period_s));
  std::size_t k = 0;
  std::vector<bool> in_pause(n, false);
  while (k < n) {
    if (!still[k]) { ++k; continue; }
    std::size_t e = k;
    while (e + 1 < n && still[e + 1]) ++e;
    const std::size_t run_begin = k, run_end = e;
    // narrow the run to where the motion has stopped
    while (k < e && !stopped[k]) ++k;
    while (e > k && !stopped[e]) --e;
    if (stopped[k] && e - k + 1 > min_pause) {
      for (std::size_t i = k; i <= e; ++i) in_pause[i] = true;
      bool grip = false;
      for (std::size_t i = k + 1; i <= e; ++i) grip |= gripper_high(i) != gripper_high(i - 1);
      const bool at_start = run_begin == 0, at_end = run_end == n - 1;
      if (!at_start && !at_end) {
        if (grip) {
          cuts.push_back({k, "pause"});
          cuts.push_back({e, "gripper"});
        } else {
          cuts.push_back({(k + e) / 2, "pause"});
        }
      } else if (grip) {
        // a grasp at the very start or end still makes a piece of its own
        cuts.push_back({at_start ? e : k, "gripper"});
      }
    }
    k = run_end + 1;
  }
  // gripper changes while moving cut where they happen
  for (std::size_t i = 1; i < n; ++i)
    if (!in_pause[i] && gripper_high(i) != gripper_high(i - 1)) cuts.push_back({i, "gripper"});
  std::sort(cuts.begin(), cuts.end());
  // pieces, merging those shorter than min_segment_s into the next
  const auto min_len = static_cast<std::size_t>(std::ceil(p.min_segment_s / action.period_s));
  std::size_t begin = 0;
  for (const auto& [at, reason] : cuts) {
    if (at <= begin || at - begin < min_len || n - 1 - at < min_len) continue;
    seg.pieces.push_back({begin, at, reason});
    seg.boundaries_s.push_back(s[at].t);
    begin = at;
  }
  seg.pieces.push_back({begin, n - 1, "end"});
  return seg;
}

Action PieceOf(const Action& action, const Segmentation::Piece& piece, int k) {
  Action a = action;
  a.name = action.name + "_seg" + std::to_string(k);
  if (a.name.size() > 64) a.name = action.name.substr(0, 64 - 4 - std::to_string(k).size()) +
                                   "_seg" + std::to_string(k);
  a.source = "segment: " + action.name + " " + std::to_string(k);
  a.samples.assign(action.samples.begin() + static_cast<long>(piece.begin),
                   action.samples.begin() + static_cast<long>(piece.end) + 1);
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    a.samples[i].t = static_cast<double>(i) * action.period_s;
  return a;
}

}  // namespace handjog::teach
