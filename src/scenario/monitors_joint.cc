// The arm's joints as MuJoCo has them (qpos, qvel of joint_1 .. joint_6, MJCF
// ranges: CellGroundTruth): ranges and limit stops, jogs, singular bands, speeds
// and standstill. Kinds and parameters: expectation_kinds.h.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "config/yaml_reader.h"
#include "core/errors.h"
#include "kinematics/robot_model.h"
#include "scenario/cell_ground_truth.h"
#include "scenario/expectation_kinds.h"
#include "scenario/monitor_util.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace internal {
namespace {

constexpr double kRestJointSpeed = 1e-3;  // rad/s

class JointRange final : public Monitor {
 public:
  struct Spec {
    double max_excess_deg = 0.0;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"max_excess_deg"});
    Spec s;
    if (const YAML::Node* n = f.Find("max_excess_deg")) s.max_excess_deg = r.NonNegative(*n, "max_excess_deg");
    return s;
  }
  JointRange(const Spec& e, const MonitorContext& c) : spec_(e), cell_(c.sim) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    bool over = false;
    for (int i = 0; i < kNumJoints; ++i) {
      const CellGroundTruth::Joint& j = cell_.joints()[i];
      const double q = sim.data()->qpos[j.qpos];
      const double excess = std::max({0.0, q - j.upper, j.lower - q});
      worst_.Offer(excess, i + 1);
      over = over || excess * kRadToDeg > spec_.max_excess_deg;
    }
    Judge(sim.time(), over);
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r = Result("joint_range", "deg", worst_.value * kRadToDeg, spec_.max_excess_deg);
    r.passed = r.measured <= r.limit;
    r.detail = worst_.index == 0 ? "every joint stayed inside its range"
                                 : "joint_" + std::to_string(worst_.index) + " left its range by " +
                                       Fmt(r.measured, 4) + " deg";
    return r;
  }

 private:
  Spec spec_;
  CellGroundTruth cell_;
  Peak worst_;   // rad beyond the range, and which joint (1..6; 0: none)
};

class JointLimitStop final : public Monitor {
 public:
  struct Spec {
    int joint = 1;
    std::string side;
    double margin_deg = -1.0;  // < 0: the safety config's margin
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"joint", "side", "margin_deg"});
    Spec s;
    s.joint = r.Integer(f.Require("joint"), "joint", 1, kNumJoints);
    s.side = r.OneOf(f.Require("side"), "side", {"lower", "upper"});
    if (const YAML::Node* n = f.Find("margin_deg")) s.margin_deg = r.InRange(*n, "margin_deg", 0, 90);
    return s;
  }
  JointLimitStop(const Spec& e, const MonitorContext& c)
      : spec_(e), joint_(CellGroundTruth(c.sim).joints()[e.joint - 1]) {
    margin_ = spec_.margin_deg >= 0 ? spec_.margin_deg / kRadToDeg : c.safety.joint_margin;
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const double room = Room(sim);
    min_room_ = std::min(min_room_, room);
    Judge(sim.time(), room < 0.0);   // past the limit itself
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    const double room = Room(sim);
    const double speed = std::abs(sim.data()->qvel[joint_.dof]);
    // the measured figure is where it came to rest, inside the limit
    ExpectationResult r =
        Result("joint_limit_stop(joint_" + std::to_string(spec_.joint) + "," + spec_.side + ")",
               "deg", room * kRadToDeg, margin_ * kRadToDeg);
    const bool rest = speed < kRestJointSpeed;
    r.passed = min_room_ >= 0.0 && room <= margin_ && rest;
    r.figures = {{"final_room_deg", room * kRadToDeg},
                 {"min_room_deg", min_room_ * kRadToDeg},
                 {"final_speed_deg_s", speed * kRadToDeg},
                 {"margin_deg", margin_ * kRadToDeg}};
    r.detail = "joint_" + std::to_string(spec_.joint) + " ends " + Fmt(room * kRadToDeg) +
               " deg inside its " + spec_.side + " limit (closest " +
               Fmt(min_room_ * kRadToDeg) + " deg) at " + Fmt(speed * kRadToDeg) + " deg/s";
    return r;
  }

 private:
  double Room(const backend::SimBackend& sim) const {
    const double q = sim.data()->qpos[joint_.qpos];
    return spec_.side == "upper" ? joint_.upper - q : q - joint_.lower;
  }
  Spec spec_;
  CellGroundTruth::Joint joint_;
  double margin_ = 0.0;
  double min_room_ = kInf;
};

class JointJog final : public Monitor {
 public:
  struct Spec {
    int line = 0, joint = 1;
    Window window;
    bool positive = true;
    double min_deg = 1.0, tolerance_pct = 2.0, others_max_deg = 0.05;
    bool has_speed = false;
    double expect_deg_s = 0.0;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"joint", "from_s", "to_s", "direction", "min_deg",
                                       "expect_deg_s", "tolerance_pct", "others_max_deg"});
    Spec s;
    s.line = e.line;
    s.joint = r.Integer(f.Require("joint"), "joint", 1, kNumJoints);
    s.window = ReadWindow(r, f, "from_s", "to_s", true);
    s.positive = r.OneOf(f.Require("direction"), "direction", {"positive", "negative"}) == "positive";
    if (const YAML::Node* n = f.Find("min_deg")) s.min_deg = r.NonNegative(*n, "min_deg");
    if (const YAML::Node* n = f.Find("expect_deg_s")) {
      s.has_speed = true;
      s.expect_deg_s = r.Number(*n, "expect_deg_s");
    }
    if (const YAML::Node* n = f.Find("tolerance_pct")) s.tolerance_pct = r.InRange(*n, "tolerance_pct", 0, 100);
    if (const YAML::Node* n = f.Find("others_max_deg")) s.others_max_deg = r.NonNegative(*n, "others_max_deg");
    return s;
  }
  JointJog(const Spec& s, const MonitorContext& c) : spec_(s), cell_(c.sim) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    if (!spec_.window.Contains(sim.time())) {
      Judge(sim.time(), false);
      return;
    }
    const mjData* d = sim.data();
    const Vector6d q = cell_.Positions(d);
    if (n_ == 0) q0_ = q;
    q_ = q;
    sum_qd_ += d->qvel[cell_.joints()[spec_.joint - 1].dof];
    double others_now = 0.0;
    for (int i = 0; i < kNumJoints; ++i)
      if (i != spec_.joint - 1) others_now = std::max(others_now, std::abs(q[i] - q0_[i]));
    others_ = std::max(others_, others_now);
    ++n_;
    // the other joints drifting is seen as it happens; the jog itself at the end
    Judge(sim.time(), others_now * kRadToDeg > spec_.others_max_deg);
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    const int j = spec_.joint - 1;
    const double moved = (q_[j] - q0_[j]) * kRadToDeg;
    const double signed_moved = spec_.positive ? moved : -moved;
    const double mean = n_ ? sum_qd_ / n_ * kRadToDeg : 0.0;
    ExpectationResult r = Result("joint_jog(joint_" + std::to_string(spec_.joint) + "," +
                                     (spec_.positive ? "positive" : "negative") + ")" +
                                     spec_.window.Text(),
                                 "deg", moved, spec_.positive ? spec_.min_deg : -spec_.min_deg);
    bool ok = n_ > 0 && signed_moved >= spec_.min_deg && others_ * kRadToDeg <= spec_.others_max_deg;
    double speed_err_pct = 0.0;
    if (spec_.has_speed) {
      speed_err_pct = 100.0 * std::abs(mean - spec_.expect_deg_s) / std::abs(spec_.expect_deg_s);
      ok = ok && speed_err_pct <= spec_.tolerance_pct;
    }
    r.passed = ok;
    r.figures = {{"moved_deg", moved},
                 {"mean_speed_deg_s", mean},
                 {"speed_error_pct", speed_err_pct},
                 {"others_max_deg", others_ * kRadToDeg}};
    r.detail = "joint_" + std::to_string(spec_.joint) + " moved " + Fmt(moved) + " deg at " +
               Fmt(mean) + " deg/s mean" +
               (spec_.has_speed ? " (expected " + Fmt(spec_.expect_deg_s) + ")" : "") +
               ", other joints at most " + Fmt(others_ * kRadToDeg, 4) + " deg";
    return r;
  }

 private:
  Spec spec_;
  CellGroundTruth cell_;
  Vector6d q0_ = Vector6d::Zero(), q_ = Vector6d::Zero();
  double sum_qd_ = 0.0, others_ = 0.0;
  long n_ = 0;
};

class SingularityCrossing final : public Monitor {
 public:
  struct Spec {
    int joint = 5;
    double angle_deg = 0.0, band_deg = 3.0, max_in_band_s = 0.5;
    bool must_cross = true;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f =
        Params(r, e, {"joint", "angle_deg", "band_deg", "max_in_band_s", "must_cross"});
    Spec s;
    s.joint = r.Integer(f.Require("joint"), "joint", 1, kNumJoints);
    s.angle_deg = r.InRange(f.Require("angle_deg"), "angle_deg", -360, 360);
    if (const YAML::Node* n = f.Find("band_deg")) s.band_deg = r.InRange(*n, "band_deg", 0.01, 30);
    if (const YAML::Node* n = f.Find("max_in_band_s")) s.max_in_band_s = r.Positive(*n, "max_in_band_s");
    if (const YAML::Node* n = f.Find("must_cross")) s.must_cross = r.Bool(*n, "must_cross");
    return s;
  }
  SingularityCrossing(const Spec& s, const MonitorContext& c)
      : spec_(s), qpos_(CellGroundTruth(c.sim).joints()[s.joint - 1].qpos) {
    dt_ = NsToSeconds(c.sim.timestep());
    last_side_ = Side(c.sim.data()->qpos[qpos_]);
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const double q = sim.data()->qpos[qpos_];
    const double off = (q - spec_.angle_deg / kRadToDeg) * kRadToDeg;
    const int side = Side(q);
    if (side != 0 && last_side_ != 0 && side != last_side_) ++crossings_;
    if (side != 0) last_side_ = side;
    if (std::abs(off) < spec_.band_deg) {
      in_band_ += dt_;
      longest_ = std::max(longest_, in_band_);
    } else {
      in_band_ = 0.0;
    }
    end_in_band_ = std::abs(off) < spec_.band_deg;
    Judge(sim.time(), in_band_ > spec_.max_in_band_s);
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r = Result("singularity_crossing(joint_" + std::to_string(spec_.joint) + ")",
                                 "s", longest_, spec_.max_in_band_s);
    r.passed = longest_ <= spec_.max_in_band_s && !end_in_band_ &&
               (!spec_.must_cross || crossings_ > 0);
    r.figures = {{"crossings", static_cast<double>(crossings_)}, {"longest_in_band_s", longest_}};
    r.detail = "joint_" + std::to_string(spec_.joint) + " crossed " + Fmt(spec_.angle_deg, 1) +
               " deg " + std::to_string(crossings_) + " times, longest " + Fmt(longest_) +
               " s inside the +-" + Fmt(spec_.band_deg, 1) + " deg band" +
               (end_in_band_ ? ", and ended inside it" : "");
    return r;
  }

 private:
  int Side(double q) const {
    const double off = q - spec_.angle_deg / kRadToDeg;
    return off > 0 ? 1 : (off < 0 ? -1 : 0);
  }
  Spec spec_;
  int qpos_ = 0;
  double dt_ = 0.001;
  int last_side_ = 0;
  int crossings_ = 0;
  double in_band_ = 0.0, longest_ = 0.0;
  bool end_in_band_ = false;
};

class JointSpeedMax final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    double factor = 1.01;
    std::string urdf = "models/irb140.urdf";
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"factor", "urdf"});
    Spec s;
    s.line = e.line;
    if (const YAML::Node* n = f.Find("factor")) s.factor = r.Positive(*n, "factor");
    if (const YAML::Node* n = f.Find("urdf")) s.urdf = r.Name(*n, "urdf");
    return s;
  }
  JointSpeedMax(const Spec& s, const MonitorContext& c) : spec_(s), cell_(c.sim) {
    limit_ = kinematics::RobotModel::FromUrdfFile(ResolvePath(s.urdf, c.file, s.line)).max_velocity();
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const Vector6d speed = cell_.Velocities(sim.data()).cwiseAbs();
    bool over = false;
    for (int i = 0; i < kNumJoints; ++i) {
      worst_.Offer(speed[i] / limit_[i], i + 1);
      over = over || speed[i] / limit_[i] > spec_.factor;
    }
    Judge(sim.time(), over);
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r = Result("joint_speed_max", "x limit", worst_.value, spec_.factor);
    r.passed = worst_.value <= spec_.factor;
    r.detail = "fastest: joint_" + std::to_string(worst_.index) + " at " +
               Fmt(worst_.value * 100, 1) + " % of its limit";
    return r;
  }

 private:
  Spec spec_;
  CellGroundTruth cell_;
  Vector6d limit_ = Vector6d::Ones();
  Peak worst_;   // speed / limit, and which joint (1..6)
};

class Standstill final : public Monitor {
 public:
  struct Spec {
    double from_s = 0.0, until_s = -1.0, max_radps = 1e-4;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"from_s", "until_s", "max_radps"});
    Spec s;
    s.from_s = r.NonNegative(f.Require("from_s"), "from_s");
    if (const YAML::Node* n = f.Find("until_s")) s.until_s = r.NonNegative(*n, "until_s");
    if (const YAML::Node* n = f.Find("max_radps")) s.max_radps = r.Positive(*n, "max_radps");
    if (s.until_s >= 0.0 && s.until_s < s.from_s) r.Fail(f.Require("until_s"), "until_s is before from_s");
    return s;
  }
  Standstill(const Spec& s, const MonitorContext& c) : spec_(s), cell_(c.sim) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const double t = NsToSeconds(sim.time());
    if (t < spec_.from_s || (spec_.until_s >= 0.0 && t > spec_.until_s)) {
      Judge(sim.time(), false);
      return;
    }
    const double fastest = cell_.Velocities(sim.data()).cwiseAbs().maxCoeff();
    worst_ = std::max(worst_, fastest);
    seen_ = true;
    Judge(sim.time(), fastest >= spec_.max_radps);
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r = Result("standstill", "rad/s", worst_, spec_.max_radps);
    r.passed = seen_ && worst_ < spec_.max_radps;
    r.detail = "fastest joint " + Fmt(worst_ * 1e6, 2) + " urad/s from t = " + Fmt(spec_.from_s, 2) +
               " s" + (seen_ ? "" : " (the window was never reached)");
    return r;
  }

 private:
  Spec spec_;
  CellGroundTruth cell_;
  double worst_ = 0.0;
  bool seen_ = false;
};

}  // namespace
}  // namespace internal

constinit const MonitorFactory kJointRangeMonitor = internal::FactoryOf<internal::JointRange>();
constinit const MonitorFactory kJointLimitStopMonitor =
    internal::FactoryOf<internal::JointLimitStop>();
constinit const MonitorFactory kJointJogMonitor = internal::FactoryOf<internal::JointJog>();
constinit const MonitorFactory kSingularityCrossingMonitor =
    internal::FactoryOf<internal::SingularityCrossing>();
constinit const MonitorFactory kJointSpeedMaxMonitor =
    internal::FactoryOf<internal::JointSpeedMax>();
constinit const MonitorFactory kStandstillMonitor = internal::FactoryOf<internal::Standstill>();

}  // namespace handjog::scenario
