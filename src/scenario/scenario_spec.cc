#include "scenario/scenario_spec.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/errors.h"

namespace handjog::scenario {
namespace fs = std::filesystem;
namespace {

constexpr double kDegToRad = M_PI / 180.0;

class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}
  const std::string& origin() const { return origin_; }

  static int Line(const YAML::Node& n) { return n.IsDefined() ? n.Mark().line + 1 : 0; }

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& what) const {
    throw InputError(origin_, Line(n), what);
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

  std::string String(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) Fail(n, what + " must be a string");
    return n.as<std::string>();
  }

  bool Bool(const YAML::Node& n, const std::string& what) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(n, what + " must be true or false");
    }
  }

  std::string OneOf(const YAML::Node& n, const std::string& what,
                    const std::set<std::string>& choices) const {
    const std::string v = String(n, what);
    if (!choices.count(v)) {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
      Fail(n, what + " '" + v + "' is not one of: " + list);
    }
    return v;
  }

 private:
  std::string origin_;
};

void ParseExpectation(const Reader& r, const YAML::Node& item, ExpectationSpec* e) {
  if (!item.IsMap() || item.size() != 1)
    r.Fail(item, "an expectation is a mapping with one key, its kind");
  const auto kv = *item.begin();
  e->kind = kv.first.as<std::string>();
  e->line = Reader::Line(kv.first);
  const YAML::Node p = kv.second.IsNull() ? YAML::Node(YAML::NodeType::Map) : kv.second;
  if (e->kind == "wall_stop") {
    r.CheckKeys(p, {"wall", "point", "max_penetration_mm", "rest_within_mm"}, "wall_stop");
    if (!p["wall"]) r.Fail(kv.first, "wall_stop needs 'wall'");
    e->wall = r.String(p["wall"], "wall");
    if (p["point"]) e->point = r.String(p["point"], "point");
    e->limit = p["max_penetration_mm"] ? r.Number(p["max_penetration_mm"], "max_penetration_mm", 0, 1e3) : 0.0;
    e->limit2 = p["rest_within_mm"] ? r.Number(p["rest_within_mm"], "rest_within_mm", 0, 1e3) : 50.0;
  } else if (e->kind == "no_contact") {
    r.CheckKeys(p, {"with"}, "no_contact");
    if (const YAML::Node w = p["with"]) {
      if (!w.IsSequence()) r.Fail(w, "no_contact 'with' must be a list of geom names");
      for (const auto& g : w) e->geoms.push_back(r.String(g, "geom name"));
    }
  } else if (e->kind == "joint_range") {
    r.CheckKeys(p, {"max_excess_deg"}, "joint_range");
    e->limit = p["max_excess_deg"] ? r.Number(p["max_excess_deg"], "max_excess_deg", 0, 10) : 0.0;
  } else if (e->kind == "joint_limit_stop") {
    r.CheckKeys(p, {"joint", "side", "margin_deg"}, "joint_limit_stop");
    if (!p["joint"] || !p["side"]) r.Fail(kv.first, "joint_limit_stop needs 'joint' and 'side'");
    e->joint = static_cast<int>(r.Number(p["joint"], "joint", 1, 6));
    e->side = r.OneOf(p["side"], "side", {"lower", "upper"});
    e->limit = p["margin_deg"] ? r.Number(p["margin_deg"], "margin_deg", 0, 90) : -1.0;
  } else if (e->kind == "tcp_speed_max") {
    r.CheckKeys(p, {"max_mm_s"}, "tcp_speed_max");
    if (!p["max_mm_s"]) r.Fail(kv.first, "tcp_speed_max needs 'max_mm_s'");
    e->limit = r.Number(p["max_mm_s"], "max_mm_s", 0, 1e4);
  } else if (e->kind == "moved") {
    r.CheckKeys(p, {"point", "min_mm"}, "moved");
    if (!p["min_mm"]) r.Fail(kv.first, "moved needs 'min_mm'");
    if (p["point"]) e->point = r.String(p["point"], "point");
    e->limit = r.Number(p["min_mm"], "min_mm", 0, 1e4);
  } else {
    r.Fail(kv.first, "unknown expectation '" + e->kind +
                         "' (known: wall_stop, no_contact, joint_range, joint_limit_stop, "
                         "tcp_speed_max, moved)");
  }
}

}  // namespace

std::string ResolvePath(const std::string& name, const std::string& from_file, int line) {
  const fs::path p(name);
  if (p.is_absolute()) {
    if (fs::exists(p)) return p.string();
    throw InputError(from_file, line, "file '" + name + "' does not exist");
  }
  const fs::path candidates[] = {p, fs::path(from_file).parent_path() / p,
                                 fs::path(HANDJOG_SOURCE_DIR) / p};
  for (const auto& c : candidates)
    if (fs::exists(c)) return c.lexically_normal().string();
  throw InputError(from_file, line,
                   "file '" + name + "' not found (looked in the current directory, beside " +
                       from_file + " and in " + HANDJOG_SOURCE_DIR + ")");
}

ScenarioSpec LoadScenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot read the scenario file");
  std::stringstream text;
  text << in.rdbuf();
  Reader r(path);
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line + 1, e.msg);
  }
  r.CheckKeys(root,
              {"version", "name", "description", "cell", "robot", "safety", "trace",
               "start_pose_deg", "start_gripper", "mode", "joint", "options",
               "control_period_s", "physics_dt_s", "duration_s", "expect", "render"},
              "the scenario");
  if (!root["version"] || r.Number(root["version"], "version", 1, 1) != 1)
    r.Fail(root, "version: 1 is required");

  ScenarioSpec s;
  s.file = path;
  s.name = root["name"] ? r.String(root["name"], "name") : fs::path(path).stem().string();
  if (root["description"]) s.description = r.String(root["description"], "description");
  auto resolve = [&](const char* key, const std::string& fallback) {
    const YAML::Node n = root[key];
    const std::string name = n ? r.String(n, key) : fallback;
    return ResolvePath(name, path, n ? Reader::Line(n) : 0);
  };
  s.cell = resolve("cell", "models/lab_cell.xml");
  s.robot = resolve("robot", "models/irb140.urdf");
  s.safety = resolve("safety", "models/cell_safety.yaml");
  if (!root["trace"]) r.Fail(root, "the scenario needs a 'trace'");
  s.trace = resolve("trace", "");

  if (const YAML::Node q = root["start_pose_deg"]) {
    if (!q.IsSequence() || q.size() != kNumJoints) r.Fail(q, "start_pose_deg must list 6 angles");
    for (int i = 0; i < kNumJoints; ++i)
      s.start_q[i] = r.Number(q[i], "start_pose_deg", -400, 400) * kDegToRad;
  }
  if (root["start_gripper"]) s.start_gripper = r.Number(root["start_gripper"], "start_gripper", 0, 1);
  if (root["mode"]) s.mode = r.OneOf(root["mode"], "mode", {"linear", "joint"});
  if (root["joint"]) s.joint = static_cast<int>(r.Number(root["joint"], "joint", 1, 6));
  if (const YAML::Node o = root["options"]) {
    r.CheckKeys(o, {"speed", "sphere_modulation"}, "options");
    if (o["speed"]) s.speed = r.OneOf(o["speed"], "speed", {"slow", "medium", "fast"});
    if (o["sphere_modulation"]) s.sphere_modulation = r.Bool(o["sphere_modulation"], "sphere_modulation");
  }
  if (root["control_period_s"])
    s.control_period_s = r.Number(root["control_period_s"], "control_period_s", 1e-4, 0.1);
  if (root["physics_dt_s"]) s.physics_dt_s = r.Number(root["physics_dt_s"], "physics_dt_s", 1e-5, 0.01);
  if (root["duration_s"]) s.duration_s = r.Number(root["duration_s"], "duration_s", 0.01, 3600);

  if (const YAML::Node ex = root["expect"]) {
    if (!ex.IsSequence()) r.Fail(ex, "expect must be a list");
    for (const auto& item : ex) {
      ExpectationSpec e;
      ParseExpectation(r, item, &e);
      s.expect.push_back(e);
    }
  }
  if (s.expect.empty()) r.Fail(root, "the scenario expects nothing: add an 'expect' list");

  if (const YAML::Node rn = root["render"]) {
    r.CheckKeys(rn, {"times_s", "camera", "width", "height"}, "render");
    if (const YAML::Node t = rn["times_s"]) {
      if (!t.IsSequence()) r.Fail(t, "times_s must be a list of times");
      for (const auto& x : t) s.render.times_s.push_back(r.Number(x, "render time", 0, 3600));
    }
    if (rn["camera"]) s.render.camera = r.String(rn["camera"], "camera");
    if (rn["width"]) s.render.width = static_cast<int>(r.Number(rn["width"], "width", 16, 4096));
    if (rn["height"]) s.render.height = static_cast<int>(r.Number(rn["height"], "height", 16, 4096));
  }
  return s;
}

}  // namespace handjog::scenario
