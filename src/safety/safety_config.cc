#include "safety/safety_config.h"

#include <set>

#include "config/yaml_reader.h"

namespace handjog::safety {

using config::YamlFields;
using config::YamlReader;

namespace {

void Optional(const YamlReader& r, const YamlFields& f, const char* key, double lo, double hi,
              double* out) {
  if (const YAML::Node* n = f.Find(key)) *out = r.InRange(*n, key, lo, hi);
}

}  // namespace

SafetyConfig ParseSafetyConfig(const std::string& yaml, const std::string& origin) {
  const YamlReader r(origin);
  const YAML::Node root = config::ParseYaml(yaml, origin);
  const YamlFields top(r, root, "the safety config",
                       {"version", "walls", "margins", "speeds", "singularity"});
  if (r.Integer(top.Require("version"), "version", 1, 1) != 1) r.Fail(root, "version must be 1");

  SafetyConfig c;
  if (const YAML::Node* walls = top.Find("walls")) {
    if (!walls->IsSequence()) r.Fail(*walls, "walls must be a list, not " + config::Quote(*walls));
    std::set<std::string> names;
    for (const YAML::Node& w : *walls) {
      const YamlFields f(r, w, "a wall", {"name", "point", "normal"});
      Wall wall;
      wall.name = r.Name(f.Require("name"), "name");
      if (!names.insert(wall.name).second) r.Fail(f.Require("name"), "duplicate wall '" + wall.name + "'");
      wall.point = r.Vec3(f.Require("point"), "point");
      wall.normal = r.Vec3(f.Require("normal"), "normal");
      if (wall.normal.norm() < 1e-9) r.Fail(f.Require("normal"), "normal must not be zero");
      wall.normal.normalize();
      c.walls.push_back(wall);
    }
  }
  if (const YAML::Node* m = top.Find("margins")) {
    const YamlFields f(r, *m, "margins", {"wall_m", "wall_stop_m", "joint_rad", "joint_stop_rad"});
    Optional(r, f, "wall_m", 0.0, 1.0, &c.wall_margin);
    Optional(r, f, "wall_stop_m", 0.0, 0.5, &c.wall_stop);
    Optional(r, f, "joint_rad", 0.0, 1.0, &c.joint_margin);
    Optional(r, f, "joint_stop_rad", 0.0, 0.5, &c.joint_stop);
  }
  if (const YAML::Node* s = top.Find("speeds")) {
    const YamlFields f(r, *s, "speeds",
                       {"cartesian_mps", "angular_radps", "joint_scale", "joint_accel_radps2"});
    Optional(r, f, "cartesian_mps", 0.0, 2.5, &c.cartesian_speed);
    Optional(r, f, "angular_radps", 0.0, 10.0, &c.angular_speed);
    Optional(r, f, "joint_scale", 0.0, 1.0, &c.joint_speed_scale);
    Optional(r, f, "joint_accel_radps2", 0.1, 1000.0, &c.joint_accel);
  }
  if (const YAML::Node* s = top.Find("singularity")) {
    const YamlFields f(r, *s, "singularity", {"sigma", "lambda"});
    Optional(r, f, "sigma", 0.0, 1.0, &c.singularity_sigma);
    Optional(r, f, "lambda", 0.0, 1.0, &c.singularity_lambda);
  }
  return c;
}

SafetyConfig LoadSafetyConfig(const std::string& path) {
  return ParseSafetyConfig(config::ReadFile(path, "safety config"), path);
}

}  // namespace handjog::safety
