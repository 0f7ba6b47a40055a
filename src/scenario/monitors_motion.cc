#include "scenario/monitors_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include <Eigen/Dense>

#include "config/yaml_reader.h"
#include "core/errors.h"
#include "scenario/monitor_util.h"
#include "teleop/menu.h"

namespace handjog::scenario {
namespace {

using config::YamlFields;
using config::YamlReader;
using monitor_util::Fmt;
using monitor_util::Params;
using monitor_util::kRadToDeg;
using monitor_util::RequireSite;
using monitor_util::SitePos;
using monitor_util::kRestSpeed;

constexpr double kInf = std::numeric_limits<double>::infinity();

// a time window [from, to] in simulated seconds
struct Window {
  double from = 0.0, to = kInf;
  bool Contains(TimeNs t) const {
    const double s = NsToSeconds(t);
    return s >= from && s <= to;
  }
  std::string Text() const {
    return "[" + Fmt(from, 2) + ", " + (std::isinf(to) ? std::string("end") : Fmt(to, 2)) + "] s";
  }
};

Window ReadWindow(const YamlReader& r, const YamlFields& f, const char* from_key,
                  const char* to_key, bool require) {
  Window w;
  if (require) {
    w.from = r.InRange(f.Require(from_key), from_key, 0, 3600);
    w.to = r.InRange(f.Require(to_key), to_key, 0, 3600);
  } else {
    if (const YAML::Node* n = f.Find(from_key)) w.from = r.InRange(*n, from_key, 0, 3600);
    if (const YAML::Node* n = f.Find(to_key)) w.to = r.InRange(*n, to_key, 0, 3600);
  }
  if (w.to < w.from) r.Fail(f.Require(to_key), std::string(to_key) + " is before " + from_key);
  return w;
}

Matrix3d SiteRot(const mjData* d, int site) {
  Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = d->site_xmat[9 * site + 3 * i + j];
  return r;
}

// [angular; linear] of a site in the world frame
void SiteVelocity(const backend::SimBackend& sim, int site, Vector3d* w, Vector3d* v) {
  mjtNum vel[6];
  mj_objectVelocity(sim.model(), sim.data(), mjOBJ_SITE, site, vel, 0);
  *w = Vector3d(vel[0], vel[1], vel[2]);
  *v = Vector3d(vel[3], vel[4], vel[5]);
}

std::string VecText(const Vector3d& v, int prec = 2) {
  return "(" + Fmt(v.x(), prec) + ", " + Fmt(v.y(), prec) + ", " + Fmt(v.z(), prec) + ")";
}

template <class M>
void ValidateKind(const ExpectationSpec& e, const std::string& file) {
  (void)M::Parse(YamlReader(file), e);
}

template <class M>
std::unique_ptr<Monitor> MakeKind(const ExpectationSpec& e, const MonitorContext& c) {
  return std::make_unique<M>(M::Parse(YamlReader(c.file), e), c);
}

class TcpTwist final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    Window window;
    Vector3d linear_mm_s = Vector3d::Zero(), angular_deg_s = Vector3d::Zero();
    double tolerance_pct = 2.0, zero_mm_s = 0.5, zero_deg_s = 0.1;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"from_s", "to_s", "linear_mm_s", "angular_deg_s",
                                       "tolerance_pct", "zero_mm_s", "zero_deg_s"});
    Spec s;
    s.line = e.line;
    s.window = ReadWindow(r, f, "from_s", "to_s", true);
    if (const YAML::Node* n = f.Find("linear_mm_s")) s.linear_mm_s = r.Vec3(*n, "linear_mm_s");
    if (const YAML::Node* n = f.Find("angular_deg_s")) s.angular_deg_s = r.Vec3(*n, "angular_deg_s");
    if (const YAML::Node* n = f.Find("tolerance_pct")) s.tolerance_pct = r.InRange(*n, "tolerance_pct", 0, 100);
    if (const YAML::Node* n = f.Find("zero_mm_s")) s.zero_mm_s = r.NonNegative(*n, "zero_mm_s");
    if (const YAML::Node* n = f.Find("zero_deg_s")) s.zero_deg_s = r.NonNegative(*n, "zero_deg_s");
    return s;
  }
  TcpTwist(const Spec& s, const MonitorContext& c)
      : spec_(s), site_(RequireSite(c.sim.model(), "tcp", c.file, s.line)) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    if (!spec_.window.Contains(sim.time())) return;
    Vector3d w, v;
    SiteVelocity(sim, site_, &w, &v);
    sum_v_ += v;
    sum_w_ += w;
    ++n_;
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r;
    r.name = "tcp_twist" + spec_.window.Text();
    r.unit = "%";
    const Vector3d v = n_ ? Vector3d(sum_v_ * 1e3 / n_) : Vector3d::Zero();
    const Vector3d w = n_ ? Vector3d(sum_w_ * kRadToDeg / n_) : Vector3d::Zero();
    const double ev = (v - spec_.linear_mm_s).norm(), ew = (w - spec_.angular_deg_s).norm();
    const double nv = spec_.linear_mm_s.norm(), nw = spec_.angular_deg_s.norm();
    const double lim_v = nv > 0 ? spec_.tolerance_pct / 100.0 * nv : spec_.zero_mm_s;
    const double lim_w = nw > 0 ? spec_.tolerance_pct / 100.0 * nw : spec_.zero_deg_s;
    // the worse of the two parts, as a percentage of what it expects
    const double pv = nv > 0 ? 100.0 * ev / nv : (ev <= lim_v ? 0.0 : kInf);
    const double pw = nw > 0 ? 100.0 * ew / nw : (ew <= lim_w ? 0.0 : kInf);
    r.measured = std::max(pv, pw);
    r.limit = spec_.tolerance_pct;
    r.passed = n_ > 0 && ev <= lim_v && ew <= lim_w;
    r.figures = {{"vx_mm_s", v.x()}, {"vy_mm_s", v.y()}, {"vz_mm_s", v.z()},
                 {"wx_deg_s", w.x()}, {"wy_deg_s", w.y()}, {"wz_deg_s", w.z()},
                 {"linear_error_mm_s", ev}, {"angular_error_deg_s", ew},
                 {"samples", static_cast<double>(n_)}};
    r.detail = n_ == 0 ? "no physics step in the window"
                       : "mean TCP velocity " + VecText(v) + " mm/s (expected " +
                             VecText(spec_.linear_mm_s) + "), angular " + VecText(w) +
                             " deg/s (expected " + VecText(spec_.angular_deg_s) + ")";
    return r;
  }

 private:
  Spec spec_;
  int site_;
  Vector3d sum_v_ = Vector3d::Zero(), sum_w_ = Vector3d::Zero();
  long n_ = 0;
};

class TcpStill final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    Window window;
    double max_mm = 0.0, max_deg = -1.0;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"from_s", "to_s", "max_mm", "max_deg"});
    Spec s;
    s.line = e.line;
    s.window = ReadWindow(r, f, "from_s", "to_s", false);
    s.max_mm = r.NonNegative(f.Require("max_mm"), "max_mm");
    if (const YAML::Node* n = f.Find("max_deg")) s.max_deg = r.NonNegative(*n, "max_deg");
    return s;
  }
  TcpStill(const Spec& s, const MonitorContext& c)
      : spec_(s), site_(RequireSite(c.sim.model(), "tcp", c.file, s.line)) {
    if (spec_.window.from <= 0.0) Sample(c.sim);
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    if (spec_.window.Contains(sim.time())) Sample(sim);
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r;
    r.name = "tcp_still" + spec_.window.Text();
    r.unit = "mm";
    r.measured = max_d_ * 1e3;
    r.limit = spec_.max_mm;
    const bool turn_ok = spec_.max_deg < 0 || max_a_ * kRadToDeg <= spec_.max_deg;
    r.passed = has_ref_ && r.measured <= r.limit && turn_ok;
    r.figures = {{"max_displacement_mm", max_d_ * 1e3}, {"max_turn_deg", max_a_ * kRadToDeg}};
    r.detail = !has_ref_ ? "no physics step in the window"
                         : "TCP moved at most " + Fmt(max_d_ * 1e3, 4) + " mm and turned " +
                               Fmt(max_a_ * kRadToDeg, 4) + " deg";
    return r;
  }

 private:
  void Sample(const backend::SimBackend& sim) {
    const Vector3d p = SitePos(sim.data(), site_);
    const Matrix3d R = SiteRot(sim.data(), site_);
    if (!has_ref_) {
      has_ref_ = true;
      p0_ = p;
      R0_ = R;
    }
    max_d_ = std::max(max_d_, (p - p0_).norm());
    max_a_ = std::max(max_a_, Eigen::AngleAxisd(R * R0_.transpose()).angle());
  }
  Spec spec_;
  int site_;
  bool has_ref_ = false;
  Vector3d p0_ = Vector3d::Zero();
  Matrix3d R0_ = Matrix3d::Identity();
  double max_d_ = 0.0, max_a_ = 0.0;
};

class TcpCircle final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    Window window;
    std::string plane = "xy";
    double radius_mm = 0.0, tolerance_mm = 0.0, min_arc_deg = 360.0;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"from_s", "to_s", "plane", "radius_mm", "tolerance_mm",
                                       "min_arc_deg"});
    Spec s;
    s.line = e.line;
    s.window = ReadWindow(r, f, "from_s", "to_s", true);
    s.plane = r.OneOf(f.Require("plane"), "plane", {"xy", "xz", "yz"});
    s.radius_mm = r.Positive(f.Require("radius_mm"), "radius_mm");
    s.tolerance_mm = r.Positive(f.Require("tolerance_mm"), "tolerance_mm");
    if (const YAML::Node* n = f.Find("min_arc_deg")) s.min_arc_deg = r.InRange(*n, "min_arc_deg", 0, 3600);
    return s;
  }
  TcpCircle(const Spec& s, const MonitorContext& c)
      : spec_(s), site_(RequireSite(c.sim.model(), "tcp", c.file, s.line)) {
    // in-plane axes a, b and the normal n
    a_ = spec_.plane == "yz" ? 1 : 0;
    b_ = spec_.plane == "xy" ? 1 : 2;
    n_ = 3 - a_ - b_;
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    if (spec_.window.Contains(sim.time())) points_.push_back(SitePos(sim.data(), site_));
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r;
    r.name = "tcp_circle" + spec_.window.Text();
    r.unit = "mm";
    r.limit = spec_.tolerance_mm;
    if (points_.size() < 3) {
      r.detail = "fewer than 3 samples in the window";
      return r;
    }
    // algebraic least-squares circle: x^2 + y^2 + D x + E y + F = 0
    Eigen::MatrixXd A(points_.size(), 3);
    Eigen::VectorXd rhs(points_.size());
    double mean_n = 0.0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double x = points_[i][a_], y = points_[i][b_];
      A(i, 0) = x;
      A(i, 1) = y;
      A(i, 2) = 1.0;
      rhs[i] = -(x * x + y * y);
      mean_n += points_[i][n_];
    }
    mean_n /= static_cast<double>(points_.size());
    const Eigen::Vector3d sol = A.colPivHouseholderQr().solve(rhs);
    const double cx = -sol[0] / 2, cy = -sol[1] / 2;
    const double R = std::sqrt(std::max(0.0, cx * cx + cy * cy - sol[2]));
    // deviations from the circle and the plane, and the swept angle
    double worst = 0.0, out_of_plane = 0.0, swept = 0.0;
    double prev = 0.0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double dx = points_[i][a_] - cx, dy = points_[i][b_] - cy;
      worst = std::max(worst, std::abs(std::hypot(dx, dy) - R));
      out_of_plane = std::max(out_of_plane, std::abs(points_[i][n_] - mean_n));
      const double ang = std::atan2(dy, dx);
      if (i > 0) swept += std::remainder(ang - prev, 2 * M_PI);
      prev = ang;
    }
    const double radius_err = std::abs(R * 1e3 - spec_.radius_mm);
    const double arc = std::abs(swept) * kRadToDeg;
    r.measured = std::max({radius_err, worst * 1e3, out_of_plane * 1e3});
    r.passed = r.measured <= spec_.tolerance_mm && arc >= spec_.min_arc_deg;
    r.figures = {{"fit_radius_mm", R * 1e3},
                 {"max_radial_deviation_mm", worst * 1e3},
                 {"max_out_of_plane_mm", out_of_plane * 1e3},
                 {"swept_deg", arc},
                 {"samples", static_cast<double>(points_.size())}};
    r.detail = "fitted radius " + Fmt(R * 1e3, 2) + " mm (expected " + Fmt(spec_.radius_mm, 1) +
               "), radial deviation " + Fmt(worst * 1e3, 2) + " mm, off-plane " +
               Fmt(out_of_plane * 1e3, 2) + " mm, swept " + Fmt(arc, 1) + " deg";
    return r;
  }

 private:
  Spec spec_;
  int site_;
  int a_ = 0, b_ = 1, n_ = 2;
  std::vector<Vector3d> points_;
};

// qpos / qvel addresses of joint_1..joint_6
struct Joints {
  explicit Joints(const mjModel* m) {
    for (int i = 0; i < kNumJoints; ++i) {
      const std::string n = "joint_" + std::to_string(i + 1);
      const int j = mj_name2id(m, mjOBJ_JOINT, n.c_str());
      qpos[i] = m->jnt_qposadr[j];
      dof[i] = m->jnt_dofadr[j];
    }
  }
  int qpos[kNumJoints];
  int dof[kNumJoints];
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
  JointJog(const Spec& s, const MonitorContext& c) : spec_(s), joints_(c.sim.model()) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    if (!spec_.window.Contains(sim.time())) return;
    const mjData* d = sim.data();
    Vector6d q;
    for (int i = 0; i < kNumJoints; ++i) q[i] = d->qpos[joints_.qpos[i]];
    if (n_ == 0) q0_ = q;
    q_ = q;
    sum_qd_ += d->qvel[joints_.dof[spec_.joint - 1]];
    for (int i = 0; i < kNumJoints; ++i)
      if (i != spec_.joint - 1) others_ = std::max(others_, std::abs(q[i] - q0_[i]));
    ++n_;
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    const int j = spec_.joint - 1;
    const double moved = (q_[j] - q0_[j]) * kRadToDeg;
    const double signed_moved = spec_.positive ? moved : -moved;
    const double mean = n_ ? sum_qd_ / n_ * kRadToDeg : 0.0;
    ExpectationResult r;
    r.name = "joint_jog(joint_" + std::to_string(spec_.joint) + "," +
             (spec_.positive ? "positive" : "negative") + ")" + spec_.window.Text();
    r.unit = "deg";
    r.measured = moved;
    r.limit = spec_.positive ? spec_.min_deg : -spec_.min_deg;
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
  Joints joints_;
  Vector6d q0_ = Vector6d::Zero(), q_ = Vector6d::Zero();
  double sum_qd_ = 0.0, others_ = 0.0;
  long n_ = 0;
};

class PickAndPlace final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    std::string body = "box";
    double lift_mm = 0.0, rest_tolerance_mm = 2.0;
    Window held;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"body", "lift_mm", "held_from_s", "held_to_s",
                                       "rest_tolerance_mm"});
    Spec s;
    s.line = e.line;
    if (const YAML::Node* n = f.Find("body")) s.body = r.Name(*n, "body");
    s.lift_mm = r.Positive(f.Require("lift_mm"), "lift_mm");
    s.held = ReadWindow(r, f, "held_from_s", "held_to_s", true);
    if (const YAML::Node* n = f.Find("rest_tolerance_mm"))
      s.rest_tolerance_mm = r.NonNegative(*n, "rest_tolerance_mm");
    return s;
  }
  PickAndPlace(const Spec& s, const MonitorContext& c) : spec_(s) {
    body_ = mj_name2id(c.sim.model(), mjOBJ_BODY, s.body.c_str());
    if (body_ < 0) throw InputError(c.file, s.line, "the cell has no body '" + s.body + "'");
    z0_ = c.sim.data()->xpos[3 * body_ + 2];
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    if (!spec_.held.Contains(sim.time())) return;
    const double z = sim.data()->xpos[3 * body_ + 2];
    min_held_ = std::min(min_held_, z - z0_);
    max_held_ = std::max(max_held_, z - z0_);
    ++n_;
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    mjtNum v[6];
    mj_objectVelocity(sim.model(), sim.data(), mjOBJ_BODY, body_, v, 0);
    const double speed = Vector3d(v[3], v[4], v[5]).norm();
    const double z_end = sim.data()->xpos[3 * body_ + 2] - z0_;
    const bool lifted = n_ > 0 && min_held_ * 1e3 >= spec_.lift_mm;
    const bool rest = speed < kRestSpeed && std::abs(z_end) * 1e3 <= spec_.rest_tolerance_mm;
    ExpectationResult r;
    r.name = "pick_and_place(" + spec_.body + ")";
    r.unit = "mm";
    r.measured = n_ ? min_held_ * 1e3 : 0.0;
    r.limit = spec_.lift_mm;
    r.passed = lifted && rest;
    const double* p = sim.data()->xpos + 3 * body_;
    r.figures = {{"min_lift_while_held_mm", r.measured},
                 {"max_lift_while_held_mm", n_ ? max_held_ * 1e3 : 0.0},
                 {"final_height_change_mm", z_end * 1e3},
                 {"final_speed_mm_s", speed * 1e3},
                 {"final_x_mm", p[0] * 1e3},
                 {"final_y_mm", p[1] * 1e3}};
    r.detail = spec_.body + " lifted at least " + Fmt(r.measured, 1) + " mm while held " +
               spec_.held.Text() + ", ends " + Fmt(z_end * 1e3, 2) + " mm from its start height at " +
               Fmt(speed * 1e3, 3) + " mm/s";
    return r;
  }

 private:
  Spec spec_;
  int body_ = -1;
  double z0_ = 0.0, min_held_ = kInf, max_held_ = -kInf;
  long n_ = 0;
};

class SoftenerNoPeak final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    Window pre, post;
    double tolerance_pct = 1.0;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"pre_from_s", "pre_to_s", "post_from_s", "post_to_s",
                                       "tolerance_pct"});
    Spec s;
    s.line = e.line;
    s.pre = ReadWindow(r, f, "pre_from_s", "pre_to_s", true);
    s.post = ReadWindow(r, f, "post_from_s", "post_to_s", true);
    if (const YAML::Node* n = f.Find("tolerance_pct")) s.tolerance_pct = r.InRange(*n, "tolerance_pct", 0, 100);
    return s;
  }
  SoftenerNoPeak(const Spec& s, const MonitorContext& c)
      : spec_(s), site_(RequireSite(c.sim.model(), "tcp", c.file, s.line)) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const bool pre = spec_.pre.Contains(sim.time()), post = spec_.post.Contains(sim.time());
    if (!pre && !post) return;
    Vector3d w, v;
    SiteVelocity(sim, site_, &w, &v);
    if (pre) pre_max_ = std::max(pre_max_, v.norm());
    if (post) post_max_ = std::max(post_max_, v.norm());
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r;
    r.name = "softener_no_peak";
    r.unit = "mm/s";
    r.measured = post_max_ * 1e3;
    r.limit = pre_max_ * 1e3 * (1.0 + spec_.tolerance_pct / 100.0);
    r.passed = pre_max_ > 0.0 && r.measured <= r.limit;
    r.figures = {{"pre_loss_max_mm_s", pre_max_ * 1e3}, {"post_max_mm_s", post_max_ * 1e3}};
    r.detail = "highest TCP speed before the loss " + Fmt(pre_max_ * 1e3, 2) +
               " mm/s, after reacquisition " + Fmt(post_max_ * 1e3, 2) + " mm/s";
    return r;
  }

 private:
  Spec spec_;
  int site_;
  double pre_max_ = 0.0, post_max_ = 0.0;
};

class Engaged final : public Monitor {
 public:
  struct Spec {
    Window window;
    bool value = false;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"from_s", "to_s", "value"});
    Spec s;
    s.window = ReadWindow(r, f, "from_s", "to_s", false);
    if (const YAML::Node* n = f.Find("value")) s.value = r.Bool(*n, "value");
    return s;
  }
  Engaged(const Spec& s, const MonitorContext&) : spec_(s) {}
  void OnCycle(TimeNs now, const stack::StepResult& step, const backend::SimBackend&) override {
    if (!spec_.window.Contains(now)) return;
    ++cycles_;
    if (step.engaged != spec_.value) {
      if (wrong_ == 0) first_wrong_ = NsToSeconds(now);
      ++wrong_;
    }
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r;
    r.name = std::string("engaged(") + (spec_.value ? "true" : "false") + ")" + spec_.window.Text();
    r.unit = "cycles";
    r.measured = static_cast<double>(wrong_);
    r.limit = 0;
    r.passed = cycles_ > 0 && wrong_ == 0;
    r.figures = {{"cycles", static_cast<double>(cycles_)}};
    r.detail = cycles_ == 0 ? "no control cycle in the window"
               : wrong_ == 0
                   ? "engaged was " + std::string(spec_.value ? "true" : "false") + " in all " +
                         std::to_string(cycles_) + " cycles"
                   : std::to_string(wrong_) + " cycles differ, the first at t = " +
                         Fmt(first_wrong_);
    return r;
  }

 private:
  Spec spec_;
  long cycles_ = 0, wrong_ = 0;
  double first_wrong_ = 0.0;
};

class MenuSequence final : public Monitor {
 public:
  struct Spec {
    std::vector<std::string> menus;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"menus"});
    const YAML::Node& m = f.Require("menus");
    if (!m.IsSequence() || m.size() == 0) r.Fail(m, "menus must be a non-empty list of menu names");
    Spec s;
    for (const auto& x : m) {
      const std::string name = r.Name(x, "menu");
      bool known = false;
      for (int i = 0; i < static_cast<int>(teleop::MenuId::kCount); ++i)
        known = known || teleop::MenuName(static_cast<teleop::MenuId>(i)) == name;
      if (!known)
        r.Fail(x, "unknown menu '" + name +
                      "' (known: main, teaching, joint, linear, options, imitation, speed, "
                      "scaling, dimensions, action_list)");
      s.menus.push_back(name);
    }
    return s;
  }
  MenuSequence(const Spec& s, const MonitorContext&) : spec_(s) {}
  void OnCycle(TimeNs, const stack::StepResult& step, const backend::SimBackend&) override {
    const std::string_view name = teleop::MenuName(step.menu.current());
    if (seen_.empty() || seen_.back() != name) seen_.emplace_back(name);
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r;
    r.name = "menu_sequence";
    r.unit = "menus";
    r.measured = static_cast<double>(seen_.size());
    r.limit = static_cast<double>(spec_.menus.size());
    r.passed = seen_ == spec_.menus;
    std::string got;
    for (const auto& m : seen_) got += (got.empty() ? "" : " > ") + m;
    r.detail = "menus shown: " + got;
    return r;
  }

 private:
  Spec spec_;
  std::vector<std::string> seen_;
};

}  // namespace

void ValidateTcpTwist(const ExpectationSpec& e, const std::string& f) { ValidateKind<TcpTwist>(e, f); }
std::unique_ptr<Monitor> MakeTcpTwist(const ExpectationSpec& e, const MonitorContext& c) {
  return MakeKind<TcpTwist>(e, c);
}
void ValidateTcpStill(const ExpectationSpec& e, const std::string& f) { ValidateKind<TcpStill>(e, f); }
std::unique_ptr<Monitor> MakeTcpStill(const ExpectationSpec& e, const MonitorContext& c) {
  return MakeKind<TcpStill>(e, c);
}
void ValidateTcpCircle(const ExpectationSpec& e, const std::string& f) { ValidateKind<TcpCircle>(e, f); }
std::unique_ptr<Monitor> MakeTcpCircle(const ExpectationSpec& e, const MonitorContext& c) {
  return MakeKind<TcpCircle>(e, c);
}
void ValidateJointJog(const ExpectationSpec& e, const std::string& f) { ValidateKind<JointJog>(e, f); }
std::unique_ptr<Monitor> MakeJointJog(const ExpectationSpec& e, const MonitorContext& c) {
  return MakeKind<JointJog>(e, c);
}
void ValidatePickAndPlace(const ExpectationSpec& e, const std::string& f) {
  ValidateKind<PickAndPlace>(e, f);
}
std::unique_ptr<Monitor> MakePickAndPlace(const ExpectationSpec& e, const MonitorContext& c) {
  return MakeKind<PickAndPlace>(e, c);
}
void ValidateSoftenerNoPeak(const ExpectationSpec& e, const std::string& f) {
  ValidateKind<SoftenerNoPeak>(e, f);
}
std::unique_ptr<Monitor> MakeSoftenerNoPeak(const ExpectationSpec& e, const MonitorContext& c) {
  return MakeKind<SoftenerNoPeak>(e, c);
}
void ValidateEngaged(const ExpectationSpec& e, const std::string& f) { ValidateKind<Engaged>(e, f); }
std::unique_ptr<Monitor> MakeEngaged(const ExpectationSpec& e, const MonitorContext& c) {
  return MakeKind<Engaged>(e, c);
}
void ValidateMenuSequence(const ExpectationSpec& e, const std::string& f) {
  ValidateKind<MenuSequence>(e, f);
}
std::unique_ptr<Monitor> MakeMenuSequence(const ExpectationSpec& e, const MonitorContext& c) {
  return MakeKind<MenuSequence>(e, c);
}

}  // namespace handjog::scenario
