#pragma once
// Small helpers shared by the ground-truth monitors (monitors*.cc): reading sites
// from MuJoCo, formatting figures, and an expectation's parameter mapping.

#include <initializer_list>
#include <ios>
#include <sstream>
#include <string>
#include <string_view>

#include <mujoco/mujoco.h>

#include "config/yaml_reader.h"
#include "core/errors.h"
#include "core/types.h"
#include "scenario/monitors.h"

namespace handjog::scenario::monitor_util {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kRestSpeed = 1e-3;  // m/s: "at rest" for a point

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

inline Vector3d SiteLinearVelocity(const mjModel* m, const mjData* d, int site) {
  mjtNum v[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, site, v, 0);
  return {v[3], v[4], v[5]};
}

inline std::string Fmt(double v, int prec = 3) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(prec);
  s << v;
  return s.str();
}

// the mapping of an expectation's parameters (null = empty)
inline config::YamlFields Params(const config::YamlReader& r, const ExpectationSpec& e,
                                 std::initializer_list<std::string_view> allowed) {
  return config::YamlFields(r, e.params, e.kind, allowed, {}, e.line);
}

}  // namespace handjog::scenario::monitor_util
