#include "safety/safety_config_yaml.h"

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

// One entry of geometry.shapes: a capsule, a sphere, a box or a cylinder (written as
// `boxes` boxes whose union holds it, geometry.h CylinderToBoxes), on link 0..6.
void ParseShape(const YamlReader& r, const YAML::Node& n, std::set<std::string>* names,
                SafetyConfig* c) {
  const YamlFields f(r, n, "a shape",
                     {"name", "link", "capsule", "sphere", "box", "cylinder", "boxes", "grip",
                      "zones"});
  Shape s;
  s.name = UniqueName(r, f, names);
  s.link = r.Integer(f.Require("link"), "link", 0, kNumJoints) - 1;
  if (const YAML::Node* g = f.Find("grip")) {
    const std::string role = r.OneOf(*g, "grip", {"between", "finger"});
    s.grip = role == "between" ? GripRole::kBetween : GripRole::kFinger;
  }
  if (const YAML::Node* z = f.Find("zones")) s.zones = r.Bool(*z, "zones");
  const char* kinds[] = {"capsule", "sphere", "box", "cylinder"};
  const YAML::Node* body = nullptr;
  std::string kind;
  for (const char* k : kinds) {
    if (const YAML::Node* b = f.Find(k)) {
      if (body) r.Fail(*b, "shape '" + s.name + "' is both a " + kind + " and a " + k);
      body = b;
      kind = k;
    }
  }
  if (!body) r.Fail(n, "shape '" + s.name + "' needs one of capsule, sphere, box, cylinder");
  if (f.Find("boxes") && kind != "cylinder")
    r.Fail(*f.Find("boxes"), "boxes: only a cylinder is written as boxes");
  if (kind == "capsule") {
    const YamlFields b(r, *body, "a capsule", {"a", "b", "radius_m"});
    s.kind = ShapeKind::kCapsule;
    s.a = r.Vec3(b.Require("a"), "a");
    s.b = r.Vec3(b.Require("b"), "b");
    s.radius = r.InRange(b.Require("radius_m"), "radius_m", 0.0, 0.5);
  } else if (kind == "sphere") {
    const YamlFields b(r, *body, "a sphere", {"center", "radius_m"});
    s.kind = ShapeKind::kCapsule;
    s.a = s.b = r.Vec3(b.Require("center"), "center");
    s.radius = r.InRange(b.Require("radius_m"), "radius_m", 0.0, 0.5);
  } else if (kind == "box") {
    const YamlFields b(r, *body, "a box", {"center", "half_m", "rpy_deg"});
    s.kind = ShapeKind::kBox;
    s.center = r.Vec3(b.Require("center"), "center");
    s.half = r.Vec3(b.Require("half_m"), "half_m");
    if (!(s.half.array() > 0.0).all() || s.half.maxCoeff() > 1.0)
      r.Fail(b.Require("half_m"), "box '" + s.name + "': every half extent must be in (0, 1] m");
    if (const YAML::Node* a = b.Find("rpy_deg")) {
      const Vector3d rpy = r.Vec3(*a, "rpy_deg") * kDegToRad;
      s.axes = (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
                   .toRotationMatrix();
    }
  } else {
    const YamlFields b(r, *body, "a cylinder", {"a", "b", "radius_m"});
    const Vector3d a = r.Vec3(b.Require("a"), "a");
    const Vector3d e = r.Vec3(b.Require("b"), "b");
    const double radius = r.InRange(b.Require("radius_m"), "radius_m", 0.001, 0.5);
    if ((e - a).norm() < 1e-6) r.Fail(b.Require("b"), "cylinder '" + s.name + "': a and b coincide");
    const int k = f.Find("boxes") ? r.Integer(*f.Find("boxes"), "boxes", 1, 8) : 4;
    Shape boxes[8];
    CylinderToBoxes(s.name, s.link, a, e, radius, k, boxes);
    for (int i = 0; i < k; ++i) {
      boxes[i].grip = s.grip;
      boxes[i].zones = s.zones;
      if (!names->insert(boxes[i].name).second)
        r.Fail(f.Require("name"), "duplicate name '" + boxes[i].name + "'");
      c->shapes.push_back(boxes[i]);
    }
    return;
  }
  c->shapes.push_back(s);
}

}  // namespace

SafetyConfig ParseSafetyConfig(const std::string& yaml, const std::string& origin) {
  const YamlReader r(origin);
  const YAML::Node root = config::ParseYaml(yaml, origin);
  const YamlFields top(r, root, "the safety config",
                       {"version", "walls", "margins", "speeds", "singularity", "zones",
                        "self_collision", "geometry"});
  if (r.Integer(top.Require("version"), "version", 1, 1) != 1) r.Fail(root, "version must be 1");

  SafetyConfig c;
  c.origin = origin;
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
    // the stop lies inside the ramp: the speed ramps down across the band and reaches
    // zero at the stop distance, so a stop at or beyond the band's edge has no ramp
    if (c.wall_stop >= c.wall_margin)
      r.Fail(f.Find("wall_stop_m") ? *f.Find("wall_stop_m") : *f.Find("wall_m"),
             "wall_stop_m (" + config::FormatNumber(c.wall_stop) + ") must be less than wall_m (" +
                 config::FormatNumber(c.wall_margin) + ")");
    if (c.joint_stop >= c.joint_margin)
      r.Fail(f.Find("joint_stop_rad") ? *f.Find("joint_stop_rad") : *f.Find("joint_rad"),
             "joint_stop_rad (" + config::FormatNumber(c.joint_stop) + ") must be less than joint_rad (" +
                 config::FormatNumber(c.joint_margin) + ")");
  }
  if (const YAML::Node* s = top.Find("speeds")) {
    const YamlFields f(r, *s, "speeds",
                       {"cartesian_mps", "angular_radps", "tracking_headroom", "joint_scale",
                        "joint_accel_radps2", "stop_accel_radps2"});
    // a cap of zero is an arm that never moves: the caps start at 1 mm/s, 0.001 rad/s, 1 %
    Optional(r, f, "cartesian_mps", 0.001, 2.5, &c.cartesian_speed);
    Optional(r, f, "angular_radps", 0.001, 10.0, &c.angular_speed);
    Optional(r, f, "tracking_headroom", 0.0, 0.5, &c.tracking_headroom);
    Optional(r, f, "joint_scale", 0.01, 1.0, &c.joint_speed_scale);
    Optional(r, f, "joint_accel_radps2", 0.1, 1000.0, &c.joint_accel);
    Optional(r, f, "stop_accel_radps2", 0.1, 1000.0, &c.stop_accel);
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
          cj.line = j.Mark().line + 1;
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
    const YamlFields f(r, *z, "zones", {"enabled", "box_clearance_m", "boxes"});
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
  }
  if (const YAML::Node* sc = top.Find("self_collision")) {
    const YamlFields f(r, *sc, "self_collision",
                       {"enabled", "margin_m", "stop_m", "speed_mps"});
    if (const YAML::Node* e = f.Find("enabled")) c.self_collision_enabled = r.Bool(*e, "enabled");
    Optional(r, f, "margin_m", 0.0, 0.5, &c.self_margin);
    Optional(r, f, "stop_m", 0.0, 0.1, &c.self_stop);
    Optional(r, f, "speed_mps", 0.01, 2.5, &c.self_speed);
  }
  if (const YAML::Node* g = top.Find("geometry")) {
    const YamlFields f(r, *g, "geometry", {"shapes"});
    for (const YAML::Node& n : List(r, f.Require("shapes"), "shapes")) ParseShape(r, n, &names, &c);
  }
  if (c.shapes.size() > kMaxShapes)
    r.Fail(root, "at most " + std::to_string(kMaxShapes) + " shapes (a cylinder counts its boxes)");
  if (c.boxes.size() + c.walls.size() > kMaxZones)
    r.Fail(root, "at most " + std::to_string(kMaxZones) + " walls and boxes together");
  return c;
}

SafetyConfig LoadSafetyConfig(const std::string& path) {
  return ParseSafetyConfig(config::ReadFile(path, "safety config"), path);
}

}  // namespace handjog::safety
