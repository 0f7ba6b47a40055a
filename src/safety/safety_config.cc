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

const YAML::Node& List(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence()) r.Fail(n, what + " must be a list, not " + config::Quote(n));
  return n;
}

std::string UniqueName(const YamlReader& r, const YamlFields& f, std::set<std::string>* names) {
  const std::string name = r.Name(f.Require("name"), "name");
  if (!names->insert(name).second) r.Fail(f.Require("name"), "duplicate name '" + name + "'");
  return name;
}

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

}  // namespace

SafetyConfig ParseSafetyConfig(const std::string& yaml, const std::string& origin) {
  const YamlReader r(origin);
  const YAML::Node root = config::ParseYaml(yaml, origin);
  const YamlFields top(r, root, "the safety config",
                       {"version", "walls", "margins", "speeds", "singularity", "zones",
                        "self_collision"});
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
    const YamlFields f(r, *s, "singularity", {"sigma", "lambda", "crossing"});
    Optional(r, f, "sigma", 0.0, 1.0, &c.singularity_sigma);
    Optional(r, f, "lambda", 0.0, 1.0, &c.singularity_lambda);
    if (const YAML::Node* x = f.Find("crossing")) {
      const YamlFields cf(r, *x, "crossing", {"enabled", "joints"});
      if (const YAML::Node* e = cf.Find("enabled")) c.crossing_enabled = r.Bool(*e, "enabled");
      if (const YAML::Node* js = cf.Find("joints")) {
        for (const YAML::Node& j : List(r, *js, "joints")) {
          const YamlFields jf(r, j, "a crossing joint",
                              {"joint", "angle_deg", "band_deg", "speed_radps"});
          CrossingJoint cj;
          cj.joint = r.Integer(jf.Require("joint"), "joint", 1, kNumJoints) - 1;
          cj.angle = r.InRange(jf.Require("angle_deg"), "angle_deg", -360, 360) * kDegToRad;
          cj.band = r.InRange(jf.Require("band_deg"), "band_deg", 0.01, 20) * kDegToRad;
          if (const YAML::Node* v = jf.Find("speed_radps"))
            cj.speed = r.InRange(*v, "speed_radps", 0.01, 10.0);
          c.crossings.push_back(cj);
        }
      }
    }
  }
  std::set<std::string> names;
  if (const YAML::Node* z = top.Find("zones")) {
    const YamlFields f(r, *z, "zones", {"enabled", "box_clearance_m", "boxes", "spheres"});
    if (const YAML::Node* e = f.Find("enabled")) c.zones_enabled = r.Bool(*e, "enabled");
    Optional(r, f, "box_clearance_m", 0.0, 0.5, &c.box_clearance);
    if (const YAML::Node* bs = f.Find("boxes")) {
      for (const YAML::Node& b : List(r, *bs, "boxes")) {
        const YamlFields bf(r, b, "a keep-out box", {"name", "min", "max", "graspable"});
        KeepOutBox box;
        box.name = UniqueName(r, bf, &names);
        box.min = r.Vec3(bf.Require("min"), "min");
        box.max = r.Vec3(bf.Require("max"), "max");
        if (!(box.min.array() < box.max.array()).all())
          r.Fail(bf.Require("max"), "keep-out box '" + box.name + "': max must exceed min on every axis");
        if (const YAML::Node* g = bf.Find("graspable")) box.graspable = r.Bool(*g, "graspable");
        c.boxes.push_back(box);
      }
    }
    if (const YAML::Node* ss = f.Find("spheres")) {
      for (const YAML::Node& n : List(r, *ss, "spheres")) {
        const YamlFields sf(r, n, "a zone sphere", {"name", "link", "center", "radius_m", "grip"});
        ZoneSphere sp;
        sp.name = UniqueName(r, sf, &names);
        sp.link = r.Integer(sf.Require("link"), "link", 0, kNumJoints) - 1;
        sp.center = r.Vec3(sf.Require("center"), "center");
        sp.radius = r.InRange(sf.Require("radius_m"), "radius_m", 0.0, 0.5);
        if (const YAML::Node* g = sf.Find("grip")) {
          const std::string role = r.OneOf(*g, "grip", {"between", "finger"});
          sp.grip = role == "between" ? GripRole::kBetween : GripRole::kFinger;
        }
        c.spheres.push_back(sp);
      }
    }
  }
  if (const YAML::Node* sc = top.Find("self_collision")) {
    const YamlFields f(r, *sc, "self_collision",
                       {"enabled", "margin_m", "stop_m", "speed_mps", "capsules"});
    if (const YAML::Node* e = f.Find("enabled")) c.self_collision_enabled = r.Bool(*e, "enabled");
    Optional(r, f, "margin_m", 0.0, 0.5, &c.self_margin);
    Optional(r, f, "stop_m", 0.0, 0.1, &c.self_stop);
    Optional(r, f, "speed_mps", 0.01, 2.5, &c.self_speed);
    if (const YAML::Node* cs = f.Find("capsules")) {
      for (const YAML::Node& n : List(r, *cs, "capsules")) {
        const YamlFields cf(r, n, "a capsule", {"name", "link", "a", "b", "radius_m"});
        Capsule cap;
        cap.name = UniqueName(r, cf, &names);
        cap.link = r.Integer(cf.Require("link"), "link", 0, kNumJoints) - 1;
        cap.a = r.Vec3(cf.Require("a"), "a");
        cap.b = r.Vec3(cf.Require("b"), "b");
        cap.radius = r.InRange(cf.Require("radius_m"), "radius_m", 0.0, 0.5);
        c.capsules.push_back(cap);
      }
    }
  }
  if (c.capsules.size() > kMaxCapsules) r.Fail(root, "at most " + std::to_string(kMaxCapsules) + " capsules");
  if (c.spheres.size() > kMaxSpheres) r.Fail(root, "at most " + std::to_string(kMaxSpheres) + " zone spheres");
  if (c.boxes.size() + c.walls.size() > kMaxZones)
    r.Fail(root, "at most " + std::to_string(kMaxZones) + " walls and boxes together");
  return c;
}

SafetyConfig LoadSafetyConfig(const std::string& path) {
  return ParseSafetyConfig(config::ReadFile(path, "safety config"), path);
}

}  // namespace handjog::safety
