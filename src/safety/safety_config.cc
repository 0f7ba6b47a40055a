#include "safety/safety_config.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/errors.h"

namespace handjog::safety {
namespace {

class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& what) const {
    throw InputError(origin_, n.IsDefined() ? n.Mark().line + 1 : 0, what);
  }

  void CheckKeys(const YAML::Node& map, const std::set<std::string>& allowed,
                 const std::string& where) const {
    if (!map.IsMap()) Fail(map, where + " must be a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) Fail(kv.first, "unknown key '" + key + "' in " + where);
    }
  }

  double Number(const YAML::Node& n, const std::string& what, double lo, double hi) const {
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(n, what + " must be a number");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream s;
      s << what << " " << v << " is outside [" << lo << ", " << hi << "]";
      Fail(n, s.str());
    }
    return v;
  }

  void Optional(const YAML::Node& map, const char* key, double lo, double hi,
                double* out) const {
    const YAML::Node n = map[key];
    if (n) *out = Number(n, key, lo, hi);
  }

  Vector3d Vec3(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() != 3) Fail(n, what + " must be a list of 3 numbers");
    return {Number(n[0], what, -1e3, 1e3), Number(n[1], what, -1e3, 1e3),
            Number(n[2], what, -1e3, 1e3)};
  }

 private:
  std::string origin_;
};

}  // namespace

SafetyConfig ParseSafetyConfig(const std::string& yaml, const std::string& origin) {
  Reader r(origin);
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw InputError(origin, e.mark.line + 1, e.msg);
  }
  r.CheckKeys(root, {"version", "walls", "margins", "speeds", "singularity"}, "the safety config");
  if (!root["version"] || r.Number(root["version"], "version", 1, 1) != 1)
    r.Fail(root, "version: 1 is required");

  SafetyConfig c;
  if (const YAML::Node walls = root["walls"]) {
    if (!walls.IsSequence()) r.Fail(walls, "walls must be a list");
    std::set<std::string> names;
    for (const YAML::Node& w : walls) {
      r.CheckKeys(w, {"name", "point", "normal"}, "a wall");
      if (!w["name"] || !w["point"] || !w["normal"]) r.Fail(w, "a wall needs name, point and normal");
      Wall wall;
      wall.name = w["name"].as<std::string>();
      if (!names.insert(wall.name).second) r.Fail(w["name"], "duplicate wall '" + wall.name + "'");
      wall.point = r.Vec3(w["point"], "point");
      wall.normal = r.Vec3(w["normal"], "normal");
      if (wall.normal.norm() < 1e-9) r.Fail(w["normal"], "normal must not be zero");
      wall.normal.normalize();
      c.walls.push_back(wall);
    }
  }
  if (const YAML::Node m = root["margins"]) {
    r.CheckKeys(m, {"wall_m", "wall_stop_m", "joint_rad", "joint_stop_rad"}, "margins");
    r.Optional(m, "wall_m", 0.0, 1.0, &c.wall_margin);
    r.Optional(m, "wall_stop_m", 0.0, 0.5, &c.wall_stop);
    r.Optional(m, "joint_rad", 0.0, 1.0, &c.joint_margin);
    r.Optional(m, "joint_stop_rad", 0.0, 0.5, &c.joint_stop);
  }
  if (const YAML::Node s = root["speeds"]) {
    r.CheckKeys(s, {"cartesian_mps", "angular_radps", "joint_scale", "joint_accel_radps2"},
                "speeds");
    r.Optional(s, "joint_accel_radps2", 0.1, 1000.0, &c.joint_accel);
    r.Optional(s, "cartesian_mps", 0.0, 2.5, &c.cartesian_speed);
    r.Optional(s, "angular_radps", 0.0, 10.0, &c.angular_speed);
    r.Optional(s, "joint_scale", 0.0, 1.0, &c.joint_speed_scale);
  }
  if (const YAML::Node s = root["singularity"]) {
    r.CheckKeys(s, {"sigma", "lambda"}, "singularity");
    r.Optional(s, "sigma", 0.0, 1.0, &c.singularity_sigma);
    r.Optional(s, "lambda", 0.0, 1.0, &c.singularity_lambda);
  }
  return c;
}

SafetyConfig LoadSafetyConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot read the safety config");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseSafetyConfig(ss.str(), path);
}

}  // namespace handjog::safety
