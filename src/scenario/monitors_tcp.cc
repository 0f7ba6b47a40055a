// How a site (the TCP, by default) really moved in MuJoCo: its speed and angular
// speed, its mean twist, how far it went or did not, the circle it drew, and its
// speed before and after a tracking loss. Kinds and parameters: expectation_kinds.h.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "config/yaml_reader.h"
#include "core/errors.h"
#include "scenario/expectation_kinds.h"
#include "scenario/monitor_util.h"

namespace handjog::scenario {
namespace internal {
namespace {

Matrix3d SiteRot(const mjData* d, int site) {
  Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = d->site_xmat[9 * site + 3 * i + j];
  return r;
}

std::string VecText(const Vector3d& v, int prec = 2) {
  return "(" + Fmt(v.x(), prec) + ", " + Fmt(v.y(), prec) + ", " + Fmt(v.z(), prec) + ")";
}

class TcpSpeedMax final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    double max_mm_s = 0.0;
    std::vector<std::string> sites = {"tcp"};
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"max_mm_s", "sites"});
    Spec s;
    s.line = e.line;
    s.max_mm_s = r.NonNegative(f.Require("max_mm_s"), "max_mm_s");
    if (const YAML::Node* n = f.Find("sites")) {
      if (!n->IsSequence() || n->size() == 0)
        r.Fail(*n, "tcp_speed_max 'sites' must be a non-empty list of site names, not " +
                       config::Quote(*n));
      s.sites.clear();
      for (const auto& site : *n) s.sites.push_back(r.Name(site, "site name"));
    }
    return s;
  }
  TcpSpeedMax(const Spec& e, const MonitorContext& c) : spec_(e), peak_(e.sites.size(), 0.0) {
    for (const std::string& name : e.sites) sites_.push_back(RequireSite(c.sim.model(), name, c.file, e.line));
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    bool over = false;
    for (std::size_t i = 0; i < sites_.size(); ++i) {
      const double v = SiteLinearVelocity(sim.model(), sim.data(), sites_[i]).norm();
      peak_[i] = std::max(peak_[i], v);
      max_.Offer(v, static_cast<int>(i), sim.time());
      over = over || v * 1e3 > spec_.max_mm_s;
    }
    Judge(sim.time(), over);
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r = Result("tcp_speed_max", "mm/s", max_.value * 1e3, spec_.max_mm_s);
    r.passed = r.measured <= r.limit;
    r.detail = "peak speed " + Fmt(r.measured, 1) + " mm/s of " + spec_.sites[max_.index] +
               " at t = " + Fmt(NsToSeconds(max_.time));
    for (std::size_t i = 0; i < sites_.size(); ++i) {
      r.figures.emplace_back("peak_" + spec_.sites[i] + "_mm_s", peak_[i] * 1e3);
      if (sites_.size() > 1 && static_cast<int>(i) != max_.index)
        r.detail += ", " + spec_.sites[i] + " " + Fmt(peak_[i] * 1e3, 1);
    }
    r.figures.emplace_back("peak_t_s", NsToSeconds(max_.time));
    r.labels = {{"peak_site", spec_.sites[max_.index]}};
    return r;
  }

 private:
  Spec spec_;
  std::vector<int> sites_;
  std::vector<double> peak_;   // m/s, per site
  Peak max_;                   // m/s, which site (index into sites_) and when
};

class AngularSpeedMax final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    double max_deg_s = 0.0;
    std::string site = "tcp";
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"max_deg_s", "site"});
    Spec s;
    s.line = e.line;
    s.max_deg_s = r.NonNegative(f.Require("max_deg_s"), "max_deg_s");
    if (const YAML::Node* n = f.Find("site")) s.site = r.Name(*n, "site");
    return s;
  }
  AngularSpeedMax(const Spec& s, const MonitorContext& c)
      : spec_(s), site_(RequireSite(c.sim.model(), s.site, c.file, s.line)) {}
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    // the rotation of the site's body, world frame (the same for every frame on it)
    mjtNum v[6];
    mj_objectVelocity(sim.model(), sim.data(), mjOBJ_SITE, site_, v, 0);
    const double w = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    peak_.Offer(w, 0, sim.time());
    Judge(sim.time(), w * kRadToDeg > spec_.max_deg_s);
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r = Result("angular_speed_max", "deg/s", peak_.value * kRadToDeg, spec_.max_deg_s);
    r.passed = r.measured <= r.limit;
    r.figures = {{"peak_t_s", NsToSeconds(peak_.time)}};
    r.detail = "peak angular speed of " + spec_.site + " " + Fmt(r.measured, 2) + " deg/s at t = " +
               Fmt(NsToSeconds(peak_.time));
    return r;
  }

 private:
  Spec spec_;
  int site_;
  Peak peak_;   // rad/s, and when
};

class Moved final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    std::string point = "tcp";
    double min_mm = 0.0;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"point", "min_mm"});
    Spec s;
    s.line = e.line;
    if (const YAML::Node* n = f.Find("point")) s.point = r.Name(*n, "point");
    s.min_mm = r.NonNegative(f.Require("min_mm"), "min_mm");
    return s;
  }
  Moved(const Spec& e, const MonitorContext& c)
      : spec_(e), site_(RequireSite(c.sim.model(), e.point, c.file, e.line)) {
    start_ = SitePos(c.sim.data(), site_);
  }
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    farthest_ = std::max(farthest_, (SitePos(sim.data(), site_) - start_).norm());
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    const double d = (SitePos(sim.data(), site_) - start_).norm();
    ExpectationResult r = Result("moved(" + spec_.point + ")", "mm", d * 1e3, spec_.min_mm);
    r.passed = r.measured >= r.limit;
    r.figures = {{"farthest_mm", farthest_ * 1e3}};
    r.detail = spec_.point + " ends " + Fmt(r.measured, 1) + " mm from its start";
    return r;
  }

 private:
  Spec spec_;
  int site_;
  Vector3d start_;
  double farthest_ = 0.0;
};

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
    SiteVelocity(sim.model(), sim.data(), site_, &w, &v);
    sum_v_ += v;
    sum_w_ += w;
    ++n_;
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    const Vector3d v = n_ ? Vector3d(sum_v_ * 1e3 / n_) : Vector3d::Zero();
    const Vector3d w = n_ ? Vector3d(sum_w_ * kRadToDeg / n_) : Vector3d::Zero();
    const double ev = (v - spec_.linear_mm_s).norm(), ew = (w - spec_.angular_deg_s).norm();
    const double nv = spec_.linear_mm_s.norm(), nw = spec_.angular_deg_s.norm();
    const double lim_v = nv > 0 ? spec_.tolerance_pct / 100.0 * nv : spec_.zero_mm_s;
    const double lim_w = nw > 0 ? spec_.tolerance_pct / 100.0 * nw : spec_.zero_deg_s;
    // the worse of the two parts, as a percentage of what it expects
    const double pv = nv > 0 ? 100.0 * ev / nv : (ev <= lim_v ? 0.0 : kInf);
    const double pw = nw > 0 ? 100.0 * ew / nw : (ew <= lim_w ? 0.0 : kInf);
    ExpectationResult r =
        Result("tcp_twist" + spec_.window.Text(), "%", std::max(pv, pw), spec_.tolerance_pct);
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
    else Judge(sim.time(), false);
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r = Result("tcp_still" + spec_.window.Text(), "mm", max_d_ * 1e3, spec_.max_mm);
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
    const double d = (p - p0_).norm(), a = Eigen::AngleAxisd(R * R0_.transpose()).angle();
    max_d_ = std::max(max_d_, d);
    max_a_ = std::max(max_a_, a);
    Judge(sim.time(), d * 1e3 > spec_.max_mm || (spec_.max_deg >= 0 && a * kRadToDeg > spec_.max_deg));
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
    ExpectationResult r = Result("tcp_circle" + spec_.window.Text(), "mm", 0.0, spec_.tolerance_mm);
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
    const double v = SiteLinearVelocity(sim.model(), sim.data(), site_).norm();
    if (pre) pre_max_ = std::max(pre_max_, v);
    if (post) post_max_ = std::max(post_max_, v);
    // a peak is known as one only once the window before the loss is complete
    if (post && NsToSeconds(sim.time()) > spec_.pre.to)
      Judge(sim.time(), v > pre_max_ * (1.0 + spec_.tolerance_pct / 100.0));
    else
      Judge(sim.time(), false);
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r = Result("softener_no_peak", "mm/s", post_max_ * 1e3,
                                 pre_max_ * 1e3 * (1.0 + spec_.tolerance_pct / 100.0));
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

}  // namespace
}  // namespace internal

constinit const MonitorFactory kTcpSpeedMaxMonitor = internal::FactoryOf<internal::TcpSpeedMax>();
constinit const MonitorFactory kAngularSpeedMaxMonitor =
    internal::FactoryOf<internal::AngularSpeedMax>();
constinit const MonitorFactory kMovedMonitor = internal::FactoryOf<internal::Moved>();
constinit const MonitorFactory kTcpTwistMonitor = internal::FactoryOf<internal::TcpTwist>();
constinit const MonitorFactory kTcpStillMonitor = internal::FactoryOf<internal::TcpStill>();
constinit const MonitorFactory kTcpCircleMonitor = internal::FactoryOf<internal::TcpCircle>();
constinit const MonitorFactory kSoftenerNoPeakMonitor =
    internal::FactoryOf<internal::SoftenerNoPeak>();

}  // namespace handjog::scenario
