#pragma once
// Small helpers shared by the ground-truth monitors (monitors_*.cc): reading sites
// from MuJoCo, time windows, formatting figures, an expectation's parameter mapping,
// and the one template that turns a monitor class into its MonitorFactory. The
// monitor classes live in this namespace too, each in its file's unnamed namespace.

#include <cmath>
#include <initializer_list>
#include <ios>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "config/yaml_reader.h"
#include "core/errors.h"
#include "core/types.h"
#include "scenario/monitors.h"

namespace handjog::scenario::internal {

using config::YamlFields;
using config::YamlReader;

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kRestSpeed = 1e-3;  // m/s: "at rest" for a point
constexpr double kInf = std::numeric_limits<double>::infinity();

// The factory of monitor class M, which has
//   struct Spec;                                                  its parameters
//   static Spec Parse(const config::YamlReader&, const ExpectationSpec&);
//   M(const Spec&, const MonitorContext&);                        resolves the model
// validate parses alone (load time, no model); make parses and builds.
template <class M>
constexpr MonitorFactory FactoryOf() {
  return {
      [](const ExpectationSpec& e, const std::string& file) {
        (void)M::Parse(config::YamlReader(file), e);
      },
      [](const ExpectationSpec& e, const MonitorContext& c) -> std::unique_ptr<Monitor> {
        return std::make_unique<M>(M::Parse(config::YamlReader(c.file), e), c);
      }};
}

// the mapping of an expectation's parameters (null = empty)
inline config::YamlFields Params(const config::YamlReader& r, const ExpectationSpec& e,
                                 std::initializer_list<std::string_view> allowed) {
  return config::YamlFields(r, e.params, e.kind, allowed, {}, e.line);
}

// A result named `name` with its measured figure and limit in `unit`; not passed
// until the monitor says so.
inline ExpectationResult Result(std::string name, std::string unit, double measured,
                                double limit) {
  ExpectationResult r;
  r.name = std::move(name);
  r.unit = std::move(unit);
  r.measured = measured;
  r.limit = limit;
  return r;
}

// The largest value offered so far (strictly larger replaces it), with what and
// when it was: which joint or site, and the time. Starts at 0.
struct Peak {
  double value = 0.0;
  int index = 0;
  TimeNs time = 0;
  void Offer(double v, int i, TimeNs t = 0) {
    if (v > value) value = v, index = i, time = t;
  }
};

// [robot geom, geom] pairs by name: contacts that are grasps, not collisions.
using GeomPairs = std::vector<std::pair<std::string, std::string>>;

// The pairs under `allow` (none when it is left out).
inline GeomPairs ReadAllowPairs(const config::YamlReader& r, const config::YamlFields& f,
                                const std::string& kind) {
  GeomPairs pairs;
  const YAML::Node* a = f.Find("allow");
  if (a == nullptr) return pairs;
  if (!a->IsSequence()) r.Fail(*a, kind + " 'allow' must be a list of [robot geom, geom] pairs");
  for (const auto& p : *a) {
    if (!p.IsSequence() || p.size() != 2)
      r.Fail(p, kind + " 'allow' entries are [robot geom, geom] pairs, not " + config::Quote(p));
    pairs.emplace_back(r.Name(p[0], "robot geom name"), r.Name(p[1], "geom name"));
  }
  return pairs;
}

// The geom ids of one allow pair; InputError naming the scenario file and line when
// the cell lacks either geom or the first is not the robot's.
inline std::pair<int, int> ResolveAllowPair(const MonitorContext& c, int line,
                                            const std::string& kind,
                                            const std::pair<std::string, std::string>& pair) {
  const auto& [robot, other] = pair;
  const mjModel* m = c.sim.model();
  const int a = mj_name2id(m, mjOBJ_GEOM, robot.c_str());
  const int b = mj_name2id(m, mjOBJ_GEOM, other.c_str());
  if (a < 0 || b < 0)
    throw InputError(c.file, line, "the cell has no geom '" + (a < 0 ? robot : other) + "'");
  if (!c.sim.IsRobotGeom(a))
    throw InputError(c.file, line, kind + " allow: '" + robot + "' is not a robot geom");
  return {a, b};
}

// The site's id; InputError naming the scenario file and line when the cell has none.
inline int RequireSite(const mjModel* m, const std::string& name, const std::string& file,
                       int line) {
  const int id = mj_name2id(m, mjOBJ_SITE, name.c_str());
  if (id < 0) throw InputError(file, line, "the cell has no site '" + name + "'");
  return id;
}

inline Vector3d SitePos(const mjData* d, int site) {
  return {d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]};
}

// [angular; linear] velocity of a site in the world frame (mj_objectVelocity)
inline void SiteVelocity(const mjModel* m, const mjData* d, int site, Vector3d* w, Vector3d* v) {
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, site, vel, 0);
  *w = Vector3d(vel[0], vel[1], vel[2]);
  *v = Vector3d(vel[3], vel[4], vel[5]);
}

inline Vector3d SiteLinearVelocity(const mjModel* m, const mjData* d, int site) {
  Vector3d w, v;
  SiteVelocity(m, d, site, &w, &v);
  return v;
}

inline std::string Fmt(double v, int prec = 3) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(prec);
  s << v;
  return s.str();
}

// A time window [from, to] in simulated seconds (to: the end of the run by default).
struct Window {
  double from = 0.0, to = kInf;
  bool Contains(TimeNs t) const {
    const double s = NsToSeconds(t);
    return s >= from && s <= to;
  }
  // "[1.00, 2.50] s", "[1.00, end] s"
  std::string Text() const {
    return "[" + Fmt(from, 2) + ", " + (std::isinf(to) ? std::string("end") : Fmt(to, 2)) + "] s";
  }
};

// The window under from_key / to_key (both required, or each optional), in
// [0, 3600] s and not reversed.
inline Window ReadWindow(const config::YamlReader& r, const config::YamlFields& f,
                         const char* from_key, const char* to_key, bool require) {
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

}  // namespace handjog::scenario::internal
