#include "scenario/mcap_observer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

#include "core/errors.h"
#include "scenario/frame_writer.h"
#include "scenario/hand_view.h"
#include "teleop/menu_view.h"
#include "teleop/teleop.h"

namespace handjog::scenario {
namespace {

// ---- the schemas (JSON Schema text; Foxglove's well-known names where one fits) ----

#define HJ_TIME                                                                      \
  R"({"type":"object","title":"time","properties":{"sec":{"type":"integer","minimum":0},)" \
  R"("nsec":{"type":"integer","minimum":0,"maximum":999999999}}})"
#define HJ_VEC3                                                                    \
  R"({"title":"foxglove.Vector3","type":"object","properties":{"x":{"type":"number"},)" \
  R"("y":{"type":"number"},"z":{"type":"number"}}})"
#define HJ_QUAT                                                                       \
  R"({"title":"foxglove.Quaternion","type":"object","properties":{"x":{"type":"number"},)" \
  R"("y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}}})"
#define HJ_NUMS R"({"type":"array","items":{"type":"number"}})"
#define HJ_STRS R"({"type":"array","items":{"type":"string"}})"
#define HJ_POSE                                                                      \
  R"({"title":"foxglove.Pose","type":"object","properties":{"position":)" HJ_VEC3 \
  R"(,"orientation":)" HJ_QUAT "}}"
#define HJ_COLOR                                                                    \
  R"({"title":"foxglove.Color","type":"object","properties":{"r":{"type":"number"},)" \
  R"("g":{"type":"number"},"b":{"type":"number"},"a":{"type":"number"}}})"
#define HJ_SHAPE(title)                                                               \
  R"({"type":"array","items":{"title":")" title R"(","type":"object","properties":{)" \
  R"("pose":)" HJ_POSE R"(,"size":)" HJ_VEC3 R"(,"color":)" HJ_COLOR "}}}"
#define HJ_OBJECTS(title) R"({"type":"array","items":{"title":")" title R"(","type":"object"}})"

constexpr std::string_view kStringSchema =
    R"({"title":"std_msgs/String","description":"A text: the robot's URDF","type":"object",)"
    R"("properties":{"data":{"type":"string"}}})";

constexpr std::string_view kJointStateSchema =
    R"({"title":"handjog.JointState","description":"sensor_msgs/JointState in JSON: the twin's )"
    R"(joints in rad, rad/s, N m; the finger in m, m/s, N","type":"object","properties":{)"
    R"("timestamp":)" HJ_TIME R"(,"frame_id":{"type":"string"},"name":)" HJ_STRS
    R"(,"position":)" HJ_NUMS R"(,"velocity":)" HJ_NUMS R"(,"effort":)" HJ_NUMS "}}";

constexpr std::string_view kFrameTransformsSchema =
    R"({"title":"foxglove.FrameTransforms","description":"An array of FrameTransform messages",)"
    R"("type":"object","properties":{"transforms":{"type":"array","items":{)"
    R"("title":"foxglove.FrameTransform","description":"A transform between two reference )"
    R"(frames in 3D space","type":"object","properties":{"timestamp":)" HJ_TIME
    R"(,"parent_frame_id":{"type":"string"},"child_frame_id":{"type":"string"},)"
    R"("translation":)" HJ_VEC3 R"(,"rotation":)" HJ_QUAT "}}}}}";

constexpr std::string_view kSceneUpdateSchema =
    R"({"title":"foxglove.SceneUpdate","description":"An update to the entities displayed in a )"
    R"(3D scene","type":"object","properties":{"deletions":{"type":"array","items":{)"
    R"("title":"foxglove.SceneEntityDeletion","type":"object","properties":{"timestamp":)" HJ_TIME
    R"(,"type":{"type":"integer","enum":[0,1]},"id":{"type":"string"}}}},)"
    R"("entities":{"type":"array","items":{"title":"foxglove.SceneEntity","type":"object",)"
    R"("properties":{"timestamp":)" HJ_TIME R"(,"frame_id":{"type":"string"},)"
    R"("id":{"type":"string"},"lifetime":{"type":"object","title":"duration","properties":{)"
    R"("sec":{"type":"integer"},"nsec":{"type":"integer"}}},"frame_locked":{"type":"boolean"},)"
    R"("metadata":{"type":"array","items":{"title":"foxglove.KeyValuePair","type":"object",)"
    R"("properties":{"key":{"type":"string"},"value":{"type":"string"}}}},)"
    R"("arrows":)" HJ_OBJECTS("foxglove.ArrowPrimitive")
    R"(,"cubes":)" HJ_SHAPE("foxglove.CubePrimitive")
    R"(,"spheres":)" HJ_SHAPE("foxglove.SpherePrimitive")
    R"(,"cylinders":)" HJ_OBJECTS("foxglove.CylinderPrimitive")
    R"(,"lines":)" HJ_OBJECTS("foxglove.LinePrimitive")
    R"(,"triangles":)" HJ_OBJECTS("foxglove.TriangleListPrimitive")
    R"(,"texts":)" HJ_OBJECTS("foxglove.TextPrimitive")
    R"(,"models":)" HJ_OBJECTS("foxglove.ModelPrimitive") "}}}}}";

#define HJ_HAND_PLACE                                                           \
  R"({"type":"object","properties":{"palm_position":)" HJ_VEC3                   \
  R"(,"palm_normal":)" HJ_VEC3 R"(,"fingertips":{"type":"array","items":)" HJ_VEC3 \
  "}}}"
#define HJ_HAND                                                                        \
  R"({"type":"object","properties":{"present":{"type":"boolean"},"grab_strength":)" \
  R"({"type":"number"},"raw":)" HJ_HAND_PLACE R"(,"robot":)" HJ_HAND_PLACE "}}"

constexpr std::string_view kHandsSchema =
    R"({"title":"handjog.Hands","description":"Both hands: raw in the sensor frame (m, Leap: )"
    R"(y up, z toward the user) and placed in the robot's world as the mapping sees them )"
    R"(: robot x <- sensor z, y <- x, z <- y, about the engage anchor or the TCP",)"
    R"("type":"object","properties":{"timestamp":)" HJ_TIME
    R"(,"fresh":{"type":"boolean"},"tracking":{"type":"boolean"},"engaged":{"type":"boolean"},)"
    R"("sphere_size":{"type":"number"},"left":)" HJ_HAND R"(,"right":)" HJ_HAND "}}";

constexpr std::string_view kGesturesSchema =
    R"({"title":"handjog.Gestures","description":"The recognisers' output; events last one )"
    R"(cycle","type":"object","properties":{"timestamp":)" HJ_TIME
    R"(,"tracking":{"type":"boolean"},"clap":{"type":"boolean"},"tap":{"type":"integer"},)"
    R"("left_fist":{"type":"boolean"},"right_fist":{"type":"boolean"},)"
    R"("left_thumb_shift":{"type":"boolean"},"right_thumb_shift":{"type":"boolean"}}})";

constexpr std::string_view kMenuSchema =
    R"({"title":"handjog.Menu","description":"The menu the user is in, its items by finger )"
    R"(0..7","type":"object","properties":{"timestamp":)" HJ_TIME
    R"(,"menu":{"type":"string"},"page":{"type":"integer"},"page_count":{"type":"integer"},)"
    R"("items":)" HJ_STRS "}}";

constexpr std::string_view kModeSchema =
    R"({"title":"handjog.Mode","description":"Teleoperation mode and engagement",)"
    R"("type":"object","properties":{"timestamp":)" HJ_TIME
    R"(,"mode":{"type":"string"},"engaged":{"type":"boolean"},"joint":{"type":"integer"},)"
    R"("clutched":{"type":"boolean"},"notice":{"type":"string"}}})";

constexpr std::string_view kCommandSchema =
    R"({"title":"handjog.Command","description":"Teleop's request (before safety) and the joint )"
    R"(command after safety","type":"object","properties":{"timestamp":)" HJ_TIME
    R"(,"request":{"type":"object","properties":{"kind":{"type":"string"},)"
    R"("twist":)" HJ_NUMS R"(,"joint_velocity":)" HJ_NUMS R"(,"gripper":{"type":"string"}}},)"
    R"("command":{"type":"object","properties":{"position":)" HJ_NUMS
    R"(,"velocity":)" HJ_NUMS R"(,"gripper":{"type":"number"}}},)"
    R"("softener":{"type":"number"},"speed_scale":{"type":"number"}}})";

constexpr std::string_view kSafetySchema =
    R"({"title":"handjog.Safety","description":"What the safety layer did: the codes raised, )"
    R"(the most severe as the active constraint, the filter's clearances in m and each wall's )"
    R"(ground-truth clearance in m, of the nearest robot geom","type":"object","properties":{)"
    R"("timestamp":)" HJ_TIME R"(,"worst":{"type":"string"},"raised":)" HJ_STRS
    R"(,"active_constraint":{"type":"string"},"zone_clearance":{"type":["number","null"]},)"
    R"("self_clearance":{"type":["number","null"]},"nearest_wall":{"type":"string"},)"
    R"("nearest_wall_clearance":{"type":["number","null"]},)"
    R"("walls":{"type":"object","additionalProperties":{"type":["number","null"]}}}})";

constexpr std::string_view kExpectationSchema =
    R"({"title":"handjog.Expectation","description":"A monitor's verdict when it changes, )"
    R"(final false, and at the end, final true","type":"object","properties":{)"
    R"("timestamp":)" HJ_TIME R"(,"index":{"type":"integer"},"name":{"type":"string"},)"
    R"("final":{"type":"boolean"},"failing":{"type":"boolean"},"passed":{"type":"boolean"},)"
    R"("first_failure_s":{"type":["number","null"]},"measured":{"type":"number"},)"
    R"("limit":{"type":"number"},"unit":{"type":"string"},"detail":{"type":"string"}}})";

#undef HJ_TIME
#undef HJ_VEC3
#undef HJ_QUAT
#undef HJ_NUMS
#undef HJ_STRS
#undef HJ_POSE
#undef HJ_COLOR
#undef HJ_SHAPE
#undef HJ_OBJECTS
#undef HJ_HAND_PLACE
#undef HJ_HAND

// ---- a small JSON formatter over one reused string ----

// "00".."99", for the fraction's digits two at a time
constexpr std::array<char, 200> MakeDigitPairs() {
  std::array<char, 200> t{};
  for (int i = 0; i < 100; ++i) {
    t[2 * i] = static_cast<char>('0' + i / 10);
    t[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return t;
}
constexpr std::array<char, 200> kDigitPairs = MakeDigitPairs();

// A number to 1e-9 (a nanometre, a nanoradian: the log's values are SI), trailing
// zeros dropped: fixed point by integer arithmetic, the fraction's nine digits two at
// a time, several times quicker than std::to_chars with a precision (the per-cycle
// channels' few hundred numbers a cycle are much of the log's cost). Beyond 1e9 in
// magnitude, to_chars' shortest.
void Num(std::string& s, double v) {
  if (!std::isfinite(v)) {
    s += "null";
    return;
  }
  char b[40];
  char* p = b;
  const double a = std::fabs(v);
  if (a >= 1e9) {
    p = std::to_chars(b, b + sizeof b, v).ptr;
    s.append(b, p);
    return;
  }
  const auto n = static_cast<std::uint64_t>(std::llround(a * 1e9));
  const std::uint64_t whole = n / 1'000'000'000u;
  auto frac = static_cast<std::uint32_t>(n % 1'000'000'000u);
  if (v < 0 && n != 0) *p++ = '-';
  p = std::to_chars(p, b + sizeof b, whole).ptr;
  if (frac != 0) {
    // nine digits, the trailing zeros dropped
    char d[9];
    for (int k = 7; k > 0; k -= 2) {
      const std::uint32_t pair = frac % 100;
      frac /= 100;
      d[k] = kDigitPairs[2 * pair];
      d[k + 1] = kDigitPairs[2 * pair + 1];
    }
    d[0] = static_cast<char>('0' + frac);
    int digits = 9;
    while (d[digits - 1] == '0') --digits;
    *p++ = '.';
    std::memcpy(p, d, static_cast<std::size_t>(digits));
    p += digits;
  }
  s.append(b, static_cast<std::size_t>(p - b));
}

void Int(std::string& s, long long v) {
  char b[24];
  const auto r = std::to_chars(b, b + sizeof b, v);
  s.append(b, r.ptr);
}

void Bool(std::string& s, bool v) { s += v ? "true" : "false"; }

void Str(std::string& s, std::string_view v) {
  s += '"';
  for (const char c : v) {
    switch (c) {
      case '"': s += "\\\""; break;
      case '\\': s += "\\\\"; break;
      case '\n': s += "\\n"; break;
      case '\r': s += "\\r"; break;
      case '\t': s += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          s += b;
        } else {
          s += c;
        }
    }
  }
  s += '"';
}

void Nums(std::string& s, const double* v, int n) {
  s += '[';
  for (int i = 0; i < n; ++i) {
    if (i) s += ',';
    Num(s, v[i]);
  }
  s += ']';
}

void Vec3(std::string& s, const double* v) {
  s += "{\"x\":";
  Num(s, v[0]);
  s += ",\"y\":";
  Num(s, v[1]);
  s += ",\"z\":";
  Num(s, v[2]);
  s += '}';
}

void Vec3(std::string& s, const Vector3d& v) { Vec3(s, v.data()); }

// x, y, z, w (Eigen's coeffs() order is the same)
void Quat(std::string& s, const Eigen::Quaterniond& q) {
  s += "{\"x\":";
  Num(s, q.x());
  s += ",\"y\":";
  Num(s, q.y());
  s += ",\"z\":";
  Num(s, q.z());
  s += ",\"w\":";
  Num(s, q.w());
  s += '}';
}

void Time(std::string& s, TimeNs t) {
  s += "{\"sec\":";
  Int(s, t / 1'000'000'000);
  s += ",\"nsec\":";
  Int(s, t % 1'000'000'000);
  s += '}';
}

// `{"timestamp":{...}` - the opening of every message but /robot_description
void Open(std::string& s, TimeNs t) {
  s.clear();
  s += "{\"timestamp\":";
  Time(s, t);
}

void Color(std::string& s, const float* rgba) {
  s += "{\"r\":";
  Num(s, rgba[0]);
  s += ",\"g\":";
  Num(s, rgba[1]);
  s += ",\"b\":";
  Num(s, rgba[2]);
  s += ",\"a\":";
  Num(s, rgba[3]);
  s += '}';
}

// one cube or sphere primitive
void Primitive(std::string& s, const Vector3d& pos, const Eigen::Quaterniond& q,
               const double* size, const float* rgba) {
  s += "{\"pose\":{\"position\":";
  Vec3(s, pos);
  s += ",\"orientation\":";
  Quat(s, q);
  s += "},\"size\":";
  Vec3(s, size);
  s += ",\"color\":";
  Color(s, rgba);
  s += '}';
}

// an entity's head up to its primitives: `{"timestamp":..,"frame_id":"world",...`
void EntityOpen(std::string& s, TimeNs t, std::string_view id) {
  s += "{\"timestamp\":";
  Time(s, t);
  s += ",\"frame_id\":\"world\",\"id\":";
  Str(s, id);
  s += ",\"lifetime\":{\"sec\":0,\"nsec\":0},\"frame_locked\":false,";
}

constexpr const char* kEmptyPrimitives[] = {"arrows", "cylinders", "lines", "triangles", "texts",
                                            "models"};

void EntityClose(std::string& s) {
  for (const char* k : kEmptyPrimitives) {
    s += ",\"";
    s += k;
    s += "\":[]";
  }
  s += '}';
}

Isometry3d BodyPose(const mjData* d, int b) {
  const mjtNum* q = d->xquat + 4 * b;
  Isometry3d t = Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  t.translation() = Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  return t;
}

// A pose from MuJoCo's row-major 3x3 frame and position (sites, geoms)
Isometry3d PoseOf(const mjtNum* xmat, const mjtNum* xpos) {
  Isometry3d t = Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = xmat[3 * r + c];
  t.translation() = Vector3d(xpos[0], xpos[1], xpos[2]);
  return t;
}

Isometry3d SitePose(const mjData* d, int s) { return PoseOf(d->site_xmat + 9 * s, d->site_xpos + 3 * s); }

Isometry3d GeomPose(const mjData* d, int g) { return PoseOf(d->geom_xmat + 9 * g, d->geom_xpos + 3 * g); }

std::string ReadText(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read the " + what);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* KindName(MotionKind k) {
  switch (k) {
    case MotionKind::kTwist: return "twist";
    case MotionKind::kJointVelocity: return "joint_velocity";
    case MotionKind::kHold: break;
  }
  return "hold";
}

const char* GripperName(GripperCommand g) {
  switch (g) {
    case GripperCommand::kGrab: return "grab";
    case GripperCommand::kRelease: return "release";
    case GripperCommand::kNone: break;
  }
  return "none";
}

// the URDF's tree as the twin's MuJoCo names it: child frame, parent frame, and the
// body or site that carries it (the gripper body is URDF's gripper_base)
struct FrameSource {
  const char* child;
  const char* parent;   // "" = world
  const char* body;     // or nullptr
  const char* site;
};
constexpr FrameSource kFrames[] = {
    {"base_link", "", "base_link", nullptr},   {"link_1", "base_link", "link_1", nullptr},
    {"link_2", "link_1", "link_2", nullptr},   {"link_3", "link_2", "link_3", nullptr},
    {"link_4", "link_3", "link_4", nullptr},   {"link_5", "link_4", "link_5", nullptr},
    {"link_6", "link_5", "link_6", nullptr},   {"tool0", "link_6", nullptr, "tool0"},
    {"gripper_base", "tool0", "gripper", nullptr},
    {"finger_left", "gripper_base", "finger_left", nullptr},
    {"finger_right", "gripper_base", "finger_right", nullptr},
    {"tcp", "tool0", nullptr, "tcp"},
};

constexpr const char* kJointNames[7] = {"joint_1", "joint_2", "joint_3", "joint_4",
                                        "joint_5", "joint_6", "finger_left"};
constexpr const char* kActuatorNames[7] = {"motor_1", "motor_2", "motor_3", "motor_4",
                                           "motor_5", "motor_6", "gripper"};

constexpr float kLeftRgba[4] = {0.2f, 0.45f, 1.0f, 0.8f};
constexpr float kRightRgba[4] = {1.0f, 0.55f, 0.1f, 0.8f};
constexpr double kPalmDiameter = 0.036;  // m
constexpr double kTipDiameter = 0.014;   // m
constexpr float kWallAlpha = 0.25f;

// The twin's arrays the messages read (and the ground truth's wall clearances):
// copied after each cycle into a snapshot, and from it into the log's own mjData,
// so that the readers above work on the log's thread as they would on the twin.
struct Shadowed {
  mjtNum* mjData::*array;
  int mjModel::*count;
  int per;   // values per element
};
constexpr Shadowed kShadowed[] = {
    {&mjData::qpos, &mjModel::nq, 1},          {&mjData::qvel, &mjModel::nv, 1},
    {&mjData::actuator_force, &mjModel::nu, 1}, {&mjData::xpos, &mjModel::nbody, 3},
    {&mjData::xquat, &mjModel::nbody, 4},      {&mjData::site_xpos, &mjModel::nsite, 3},
    {&mjData::site_xmat, &mjModel::nsite, 9},  {&mjData::geom_xpos, &mjModel::ngeom, 3},
    {&mjData::geom_xmat, &mjModel::ngeom, 9},
};

std::size_t ShadowedSize(const mjModel* m) {
  std::size_t n = 0;
  for (const Shadowed& f : kShadowed) n += static_cast<std::size_t>(m->*f.count) * f.per;
  return n;
}

// the log's thread wakes for this many snapshots at once (or as many as the ring
// holds, or at the end), not once per cycle
constexpr std::size_t kWakeBatch = 8;

}  // namespace

McapObserver::McapObserver(const std::string& path, const log::McapOptions& options,
                           const backend::SimBackend& twin, const stack::ControlStack& stack,
                           const McapRunInfo& info)
    : path_(path),
      writer_(path, options),
      stack_(stack),
      info_(info),
      truth_(twin, info.file),
      ring_(static_cast<std::size_t>(std::max(1, info.queue_slots)), kWakeBatch) {
  const mjModel* m = twin.model();
  model_ = m;
  const std::string where = info.file.empty() ? path : info.file;
  // the joints, the finger and their actuators (-1: the model has no gripper)
  for (int i = 0; i < 7; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, kJointNames[i]);
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, kActuatorNames[i]);
    if (i < 6 && (j < 0 || a < 0))
      throw InputError(where, 0, std::string("the MCAP log needs joint ") + kJointNames[i] +
                                     " and actuator " + kActuatorNames[i] + " in the twin's model");
    qpos_[i] = j >= 0 ? m->jnt_qposadr[j] : -1;
    dof_[i] = j >= 0 ? m->jnt_dofadr[j] : -1;
    actuator_[i] = a;
  }
  // the frames of /tf, each after its parent
  for (const FrameSource& f : kFrames) {
    TfFrame t;
    t.child = f.child;
    if (f.body) t.body = mj_name2id(m, mjOBJ_BODY, f.body);
    if (f.site) t.site = mj_name2id(m, mjOBJ_SITE, f.site);
    if (t.body < 0 && t.site < 0) {
      // a model without the gripper has no gripper frames: the arm alone
      if (std::string_view(f.parent) == "gripper_base" || std::string_view(f.child) == "gripper_base")
        continue;
      throw InputError(where, 0, std::string("the MCAP log needs the ") + (f.body ? "body " : "site ") +
                                     (f.body ? f.body : f.site) + " in the twin's model");
    }
    for (std::size_t k = 0; k < frames_.size(); ++k)
      if (frames_[k].child == f.parent) t.parent = static_cast<int>(k);
    frames_.push_back(t);
  }
  tcp_site_ = twin.tcp_site();
  // the cell as /scene draws it: the walls (tinted) and the obstacles but the floor
  if (truth_.num_walls() > static_cast<int>(wall_distance_.size()))
    throw InputError(where, 0, "the MCAP log draws at most " + std::to_string(wall_distance_.size()) +
                                   " virtual walls");
  for (int z = 0; z < static_cast<int>(truth_.zones().size()); ++z) {
    const SafetyGroundTruth::Zone& zone = truth_.zones()[z];
    const int g = zone.geom;
    if (zone.name == "floor") continue;
    SceneGeom s;
    s.id = zone.wall ? "vwall_" + zone.name : zone.name;
    s.geom = g;
    s.wall = zone.wall ? z : -1;
    const mjtNum* size = m->geom_size + 3 * g;
    if (m->geom_type[g] == mjGEOM_PLANE) {
      s.size[0] = 2 * size[0], s.size[1] = 2 * size[1], s.size[2] = 0.01;
    } else if (m->geom_type[g] == mjGEOM_BOX) {
      for (int k = 0; k < 3; ++k) s.size[k] = 2 * size[k];
    } else {
      continue;  // the ground truth knows boxes and planes as zones only
    }
    for (int k = 0; k < 4; ++k) s.rgba[k] = m->geom_rgba[4 * g + k];
    if (zone.wall) s.rgba[3] = kWallAlpha;
    scene_.push_back(s);
  }
  robot_text_ = ReadText(info.robot_urdf, "URDF for /robot_description");
  if (!(info.scene_rate_hz > 0.0))
    throw InputError(where, 0, "the /scene rate must be > 0 Hz");
  if (info.queue_slots < 1) throw InputError(where, 0, "the MCAP log's queue needs >= 1 slot");
  scene_period_ = SecondsToNs(1.0 / info.scene_rate_hz);

  // the channels, each with its schema
  const auto channel = [&](std::string_view topic, std::string_view schema_name,
                           std::string_view schema) {
    return writer_.AddChannel(writer_.AddSchema(schema_name, "jsonschema", schema), topic, "json");
  };
  ch_robot_ = channel("/robot_description", "std_msgs/String", kStringSchema);
  ch_joints_ = channel("/joint_states", "handjog.JointState", kJointStateSchema);
  ch_tf_ = channel("/tf", "foxglove.FrameTransforms", kFrameTransformsSchema);
  const std::uint16_t scene_schema =
      writer_.AddSchema("foxglove.SceneUpdate", "jsonschema", kSceneUpdateSchema);
  ch_scene_ = writer_.AddChannel(scene_schema, "/scene", "json");
  ch_hands_ = channel("/hands", "handjog.Hands", kHandsSchema);
  ch_hand_markers_ = writer_.AddChannel(scene_schema, "/hands/markers", "json");
  ch_gestures_ = channel("/gestures", "handjog.Gestures", kGesturesSchema);
  ch_menu_ = channel("/menu", "handjog.Menu", kMenuSchema);
  ch_mode_ = channel("/mode", "handjog.Mode", kModeSchema);
  ch_command_ = channel("/command", "handjog.Command", kCommandSchema);
  ch_safety_ = channel("/safety", "handjog.Safety", kSafetySchema);
  ch_expect_ = channel("/expectations", "handjog.Expectation", kExpectationSchema);
  // a cycle's largest message (a /scene) fits without growing the buffer
  buf_.reserve(16384);
  last_gestures_.reserve(512);
  last_menu_.reserve(1024);
  last_mode_.reserve(256);
  body_.reserve(1024);

  // the ring (each slot sized for the model now: the loop's side never allocates)
  // and the log's copy of the twin's arrays
  slots_.resize(ring_.size());
  for (Snapshot& slot : slots_) slot.arrays.resize(ShadowedSize(m));
  shadow_ = mj_makeData(m);
  if (shadow_ == nullptr) throw EnvironmentError("MuJoCo could not make the MCAP log's mjData");
  if (info_.threaded) thread_ = std::thread([this] { ThreadMain(); });
}

McapObserver::~McapObserver() {
  StopThread();
  if (shadow_ != nullptr) mj_deleteData(shadow_);
}

void McapObserver::set_monitors(std::vector<const Monitor*> monitors,
                                std::vector<std::string> names) {
  monitors_ = std::move(monitors);
  monitor_names_ = std::move(names);
  monitor_names_.resize(monitors_.size());
  monitor_failing_.assign(monitors_.size(), 0);
  monitor_reported_.assign(monitors_.size(), 0);
  published_failing_.assign(monitors_.size(), 0);
  // before the first cycle, so the log's thread has not read a slot yet
  for (Snapshot& slot : slots_) {
    slot.failing.assign(monitors_.size(), 0);
    slot.first_failure.assign(monitors_.size(), std::nullopt);
  }
}

McapObserver::Snapshot& McapObserver::Acquire() {
  acquired_ = info_.threaded ? ring_.Acquire() : 0;
  return slots_[acquired_];
}

void McapObserver::Publish() {
  if (info_.threaded) {
    ring_.Publish();
  } else {
    Write(slots_[acquired_]);   // in line, on this thread
  }
}

void McapObserver::TakeVerdicts(Snapshot& s) {
  for (std::size_t i = 0; i < monitors_.size(); ++i) {
    s.failing[i] = monitors_[i]->failing();
    s.first_failure[i] = monitors_[i]->first_failure();
    published_failing_[i] = s.failing[i];
  }
}

void McapObserver::ThrowIfFailed() {
  if (!failed_.load()) return;
  StopThread();
  std::rethrow_exception(error_);
}

void McapObserver::StopThread() noexcept {
  if (!thread_.joinable()) return;
  ring_.Close();   // the thread writes what is left first
  thread_.join();
}

void McapObserver::ThreadMain() noexcept {
  std::size_t slot = 0;
  while (ring_.Take(&slot)) {
    if (!failed_.load()) {
      try {
        Write(slots_[slot]);
      } catch (...) {
        // kept for the loop's side, which throws it at its next cycle; the
        // snapshots after it are let go so the loop never waits on a dead log
        error_ = std::current_exception();
        failed_ = true;
      }
    }
    ring_.Release();
  }
}

void McapObserver::Put(std::uint16_t channel, TimeNs now) {
  const auto t = static_cast<std::uint64_t>(now < 0 ? 0 : now);
  writer_.Write(channel, t, t, buf_);
}

void McapObserver::OnCycle(TimeNs now, const stack::StepResult& step,
                           const backend::SimBackend& twin) {
  ThrowIfFailed();
  const mjModel* m = model_;   // the slots' sizes are this model's (the twin's)
  const mjData* d = twin.data();
  Snapshot& s = Acquire();
  s.kind = Snapshot::Kind::kCycle;
  s.first = !started_;
  s.now = now;
  mjtNum* out = s.arrays.data();
  for (const Shadowed& f : kShadowed) {
    const std::size_t count = static_cast<std::size_t>(m->*f.count) * f.per;
    std::copy_n(d->*f.array, count, out);
    out += count;
  }
  s.step = step;
  s.frame = tap_ && tap_->has_frame() ? tap_->latest() : HandFrame{};
  s.origin_center = stack_.teleop().origin_center();
  s.zone_clearance = stack_.safety().zone_clearance();
  s.self_clearance = stack_.safety().self_clearance();
  TakeVerdicts(s);
  started_ = true;
  Publish();
}

void McapObserver::OnPhysicsStep(const backend::SimBackend& twin) {
  // the monitors judging between cycles: a verdict's change at its own instant
  if (!started_) return;
  bool changed = false;
  for (std::size_t i = 0; i < monitors_.size() && !changed; ++i)
    changed = monitors_[i]->failing() != static_cast<bool>(published_failing_[i]);
  if (!changed) return;
  ThrowIfFailed();
  Snapshot& s = Acquire();
  s.kind = Snapshot::Kind::kVerdicts;
  s.first = false;
  s.now = twin.time();
  TakeVerdicts(s);
  Publish();
}

void McapObserver::Write(const Snapshot& s) {
  if (s.kind == Snapshot::Kind::kVerdicts) {
    WriteVerdicts(s.now, s, false);
    return;
  }
  const TimeNs now = s.now;
  // the twin's arrays into the log's mjData, for the pose readers
  const mjtNum* in = s.arrays.data();
  const mjModel* m = model_;
  for (const Shadowed& f : kShadowed) {
    const std::size_t count = static_cast<std::size_t>(m->*f.count) * f.per;
    std::copy_n(in, count, shadow_->*f.array);
    in += count;
  }
  shadow_->time = NsToSeconds(now);
  const mjData* d = shadow_;
  if (s.first) {
    // once at the start: the robot's description
    buf_.clear();
    buf_ += "{\"data\":";
    Str(buf_, robot_text_);
    buf_ += '}';
    Put(ch_robot_, now);
  }
  // each wall's nearest robot geom now, for /scene's tints and /safety
  truth_.WallClearances(d, wall_distance_.data(), wall_geom_.data());
  WriteJointStates(now, d);
  WriteTf(now, d);
  const bool scene_due = s.first || now >= next_scene_;
  if (scene_due) {
    WriteScene(now, d);
    // the next on the grid k * period from the first (a late cycle owes none twice)
    if (s.first) next_scene_ = now;
    while (next_scene_ <= now) next_scene_ += scene_period_;
  }
  WriteHands(now, s, d, scene_due);
  WriteEvents(now, s.step, s.first);
  WriteCommand(now, s.step);
  WriteSafety(now, s);
  WriteVerdicts(now, s, s.first);
}

void McapObserver::WriteJointStates(TimeNs now, const mjData* d) {
  Open(buf_, now);
  buf_ += ",\"frame_id\":\"\",\"name\":[";
  int n = 0;
  for (int i = 0; i < 7; ++i) {
    if (qpos_[i] < 0) continue;
    if (n++) buf_ += ',';
    buf_ += '"';
    buf_ += kJointNames[i];
    buf_ += '"';
  }
  const auto series = [&](const char* key, auto value) {
    buf_ += key;
    int k = 0;
    for (int i = 0; i < 7; ++i) {
      if (qpos_[i] < 0) continue;
      if (k++) buf_ += ',';
      Num(buf_, value(i));
    }
    buf_ += ']';
  };
  buf_ += ']';
  series(",\"position\":[", [&](int i) { return d->qpos[qpos_[i]]; });
  series(",\"velocity\":[", [&](int i) { return d->qvel[dof_[i]]; });
  series(",\"effort\":[", [&](int i) { return actuator_[i] >= 0 ? d->actuator_force[actuator_[i]] : 0.0; });
  buf_ += '}';
  Put(ch_joints_, now);
}

void McapObserver::WriteTf(TimeNs now, const mjData* d) {
  std::array<Isometry3d, std::size(kFrames)> world;
  buf_.clear();
  buf_ += "{\"transforms\":[";
  for (std::size_t k = 0; k < frames_.size(); ++k) {
    const TfFrame& f = frames_[k];
    world[k] = f.body >= 0 ? BodyPose(d, f.body) : SitePose(d, f.site);
    // relative to the parent frame, as the URDF's joints are
    const Isometry3d rel = f.parent >= 0 ? world[f.parent].inverse() * world[k] : world[k];
    if (k) buf_ += ',';
    buf_ += "{\"timestamp\":";
    Time(buf_, now);
    buf_ += ",\"parent_frame_id\":\"";
    buf_ += f.parent >= 0 ? frames_[f.parent].child : std::string_view("world");
    buf_ += "\",\"child_frame_id\":\"";
    buf_ += f.child;
    buf_ += "\",\"translation\":";
    Vec3(buf_, Vector3d(rel.translation()));
    buf_ += ",\"rotation\":";
    Quat(buf_, Eigen::Quaterniond(rel.rotation()));
    buf_ += '}';
  }
  buf_ += "]}";
  Put(ch_tf_, now);
}

void McapObserver::WriteScene(TimeNs now, const mjData* d) {
  buf_.clear();
  buf_ += "{\"deletions\":[],\"entities\":[";
  for (std::size_t k = 0; k < scene_.size(); ++k) {
    const SceneGeom& s = scene_[k];
    float rgba[4] = {s.rgba[0], s.rgba[1], s.rgba[2], s.rgba[3]};
    double clearance = std::numeric_limits<double>::quiet_NaN();
    if (s.wall >= 0 && wall_geom_[s.wall] >= 0) {
      clearance = wall_distance_[s.wall];
      const std::array<float, 4> tint = ClearanceView::TintFor(clearance, info_.wall_margin_m);
      for (int c = 0; c < 3; ++c) rgba[c] = tint[c];
    }
    if (k) buf_ += ',';
    EntityOpen(buf_, now, s.id);
    buf_ += "\"metadata\":[";
    if (std::isfinite(clearance)) {
      buf_ += "{\"key\":\"clearance_m\",\"value\":\"";
      Num(buf_, clearance);
      buf_ += "\"}";
    }
    buf_ += "],\"cubes\":[";
    const Isometry3d pose = GeomPose(d, s.geom);
    Primitive(buf_, pose.translation(), Eigen::Quaterniond(pose.rotation()), s.size, rgba);
    buf_ += "],\"spheres\":[]";
    EntityClose(buf_);
  }
  buf_ += "]}";
  Put(ch_scene_, now);
}

void McapObserver::WriteHands(TimeNs now, const Snapshot& s, const mjData* d, bool markers) {
  const stack::StepResult& step = s.step;
  const mjtNum* tcp = d->site_xpos + 3 * tcp_site_;
  const Vector3d tcp_pos(tcp[0], tcp[1], tcp[2]);
  if (step.engaged && !was_engaged_) anchor_ = tcp_pos;
  was_engaged_ = step.engaged;
  // the mapping's placement (HandView): engaged, about the engage anchor by the
  // offset from the origin teleop captured; else about the TCP by the offset from
  // the sphere's centre
  const Sphere& sphere = step.gestures.sphere;
  const bool engaged = step.engaged;
  const Vector3d base = engaged ? anchor_ : tcp_pos;
  const Vector3d ref = engaged ? s.origin_center : sphere.center;
  const auto place = [&](const Vector3d& p) -> Vector3d { return base + SensorToRobot(p - ref); };
  const HandFrame& frame = s.frame;

  Open(buf_, now);
  buf_ += ",\"fresh\":";
  Bool(buf_, step.gestures.frame_fresh);
  buf_ += ",\"tracking\":";
  Bool(buf_, step.gestures.tracking);
  buf_ += ",\"engaged\":";
  Bool(buf_, engaged);
  buf_ += ",\"sphere_size\":";
  Num(buf_, sphere.valid ? sphere.size : 0.0);
  for (int h = 0; h < 2; ++h) {
    const Hand& hand = frame.hands[h];
    buf_ += h == 0 ? ",\"left\":{\"present\":" : ",\"right\":{\"present\":";
    Bool(buf_, hand.present);
    buf_ += ",\"grab_strength\":";
    Num(buf_, hand.grab_strength);
    for (int robot = 0; robot < 2; ++robot) {
      buf_ += robot ? ",\"robot\":{\"palm_position\":" : ",\"raw\":{\"palm_position\":";
      Vec3(buf_, robot ? place(hand.palm_position) : hand.palm_position);
      buf_ += ",\"palm_normal\":";
      Vec3(buf_, robot ? SensorToRobot(hand.palm_normal) : hand.palm_normal);
      buf_ += ",\"fingertips\":[";
      for (int f = 0; f < kFingersPerHand; ++f) {
        if (f) buf_ += ',';
        const Vector3d& tip = hand.fingers[f].tip_position;
        Vec3(buf_, robot ? place(tip) : tip);
      }
      buf_ += "]}";
    }
    buf_ += '}';
  }
  buf_ += '}';
  Put(ch_hands_, now);
  if (!markers) return;

  // the markers (at the scene's rate): a sphere per palm and fingertip of each
  // tracked hand
  buf_.clear();
  buf_ += "{\"deletions\":[],\"entities\":[";
  for (int h = 0; h < 2; ++h) {
    const Hand& hand = frame.hands[h];
    if (h) buf_ += ',';
    EntityOpen(buf_, now, h == 0 ? "hand_left" : "hand_right");
    buf_ += "\"metadata\":[],\"cubes\":[],\"spheres\":[";
    if (hand.present && step.gestures.tracking) {
      const float* rgba = h == 0 ? kLeftRgba : kRightRgba;
      const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
      const double palm[3] = {kPalmDiameter, kPalmDiameter, kPalmDiameter};
      const double tip[3] = {kTipDiameter, kTipDiameter, kTipDiameter};
      Primitive(buf_, place(hand.palm_position), q, palm, rgba);
      for (int f = 0; f < kFingersPerHand; ++f) {
        buf_ += ',';
        Primitive(buf_, place(hand.fingers[f].tip_position), q, tip, rgba);
      }
    }
    buf_ += ']';
    EntityClose(buf_);
  }
  buf_ += "]}";
  Put(ch_hand_markers_, now);
}

void McapObserver::WriteEvents(TimeNs now, const stack::StepResult& step, bool first) {
  // each on-change channel: its body (no timestamp) formatted into body_, compared
  // with what the channel said last
  const auto emit = [&](std::uint16_t channel, std::string* last) {
    if (!first && body_ == *last) return;
    *last = body_;
    Open(buf_, now);
    buf_ += body_;
    buf_ += '}';
    Put(channel, now);
  };
  const Gestures& g = step.gestures;
  body_.clear();
  body_ += ",\"tracking\":";
  Bool(body_, g.tracking);
  body_ += ",\"clap\":";
  Bool(body_, g.clap);
  body_ += ",\"tap\":";
  Int(body_, g.tap);
  body_ += ",\"left_fist\":";
  Bool(body_, g.left_fist);
  body_ += ",\"right_fist\":";
  Bool(body_, g.right_fist);
  body_ += ",\"left_thumb_shift\":";
  Bool(body_, g.left_thumb_shift);
  body_ += ",\"right_thumb_shift\":";
  Bool(body_, g.right_thumb_shift);
  emit(ch_gestures_, &last_gestures_);

  const teleop::MenuView view = teleop::ViewOf(step.menu, step.options, step.joint);
  body_.clear();
  body_ += ",\"menu\":";
  Str(body_, teleop::MenuName(view.id));
  body_ += ",\"page\":";
  Int(body_, view.page);
  body_ += ",\"page_count\":";
  Int(body_, view.page_count);
  body_ += ",\"items\":[";
  for (int f = 0; f < teleop::kMenuFingers; ++f) {
    if (f) body_ += ',';
    Str(body_, view.items[f].label ? view.items[f].label : "");
  }
  body_ += ']';
  emit(ch_menu_, &last_menu_);

  body_.clear();
  body_ += ",\"mode\":";
  Str(body_, stack::ModeName(step.mode));
  body_ += ",\"engaged\":";
  Bool(body_, step.engaged);
  body_ += ",\"joint\":";
  Int(body_, step.joint + 1);
  body_ += ",\"clutched\":";
  Bool(body_, step.clutched);
  body_ += ",\"notice\":";
  Str(body_, teleop::NoticeText(step.notice));
  emit(ch_mode_, &last_mode_);
}

void McapObserver::WriteCommand(TimeNs now, const stack::StepResult& step) {
  Open(buf_, now);
  buf_ += ",\"request\":{\"kind\":\"";
  buf_ += KindName(step.request.kind);
  buf_ += "\",\"twist\":";
  Nums(buf_, step.request.twist.data(), 6);
  buf_ += ",\"joint_velocity\":";
  Nums(buf_, step.request.joint_velocity.data(), 6);
  buf_ += ",\"gripper\":\"";
  buf_ += GripperName(step.request.gripper);
  buf_ += "\"},\"command\":{\"position\":";
  Nums(buf_, step.command.position.data(), 6);
  buf_ += ",\"velocity\":";
  Nums(buf_, step.command.velocity.data(), 6);
  buf_ += ",\"gripper\":";
  Num(buf_, step.command.gripper);
  buf_ += "},\"softener\":";
  Num(buf_, step.softener);
  buf_ += ",\"speed_scale\":";
  Num(buf_, step.speed_scale);
  buf_ += '}';
  Put(ch_command_, now);
}

void McapObserver::WriteSafety(TimeNs now, const Snapshot& snap) {
  const StepStatus& s = snap.step.status;
  Open(buf_, now);
  buf_ += ",\"worst\":\"";
  buf_ += SafetyCodeName(s.worst);
  buf_ += "\",\"raised\":[";
  int n = 0;
  for (int c = 0; c < kNumSafetyCodes; ++c)
    if (s.Has(static_cast<SafetyCode>(c))) {
      if (n++) buf_ += ',';
      buf_ += '"';
      buf_ += SafetyCodeName(static_cast<SafetyCode>(c));
      buf_ += '"';
    }
  // the constraint acting: the most severe code that limits motion ("" when the
  // command went through or nothing was asked)
  const bool acting = s.worst != SafetyCode::kOk && s.worst != SafetyCode::kHold;
  buf_ += "],\"active_constraint\":\"";
  if (acting) buf_ += SafetyCodeName(s.worst);
  buf_ += "\",\"zone_clearance\":";
  Num(buf_, snap.zone_clearance);
  buf_ += ",\"self_clearance\":";
  Num(buf_, snap.self_clearance);
  // the ground truth: each wall's nearest robot geom, whole body
  int nearest = -1;
  for (int w = 0; w < truth_.num_walls(); ++w)
    if (wall_geom_[w] >= 0 && (nearest < 0 || wall_distance_[w] < wall_distance_[nearest]))
      nearest = w;
  buf_ += ",\"nearest_wall\":";
  Str(buf_, nearest >= 0 ? std::string_view(truth_.zones()[nearest].name) : std::string_view());
  buf_ += ",\"nearest_wall_clearance\":";
  Num(buf_, nearest >= 0 ? wall_distance_[nearest] : std::numeric_limits<double>::quiet_NaN());
  buf_ += ",\"walls\":{";
  for (int w = 0; w < truth_.num_walls(); ++w) {
    if (w) buf_ += ',';
    Str(buf_, truth_.zones()[w].name);
    buf_ += ':';
    Num(buf_, wall_geom_[w] >= 0 ? wall_distance_[w] : std::numeric_limits<double>::quiet_NaN());
  }
  buf_ += "}}";
  Put(ch_safety_, now);
}

void McapObserver::WriteVerdicts(TimeNs now, const Snapshot& s, bool all) {
  for (std::size_t i = 0; i < monitors_.size(); ++i) {
    const bool failing = s.failing[i];
    if (!all && monitor_reported_[i] && failing == static_cast<bool>(monitor_failing_[i])) continue;
    monitor_reported_[i] = 1;
    monitor_failing_[i] = failing;
    Open(buf_, now);
    buf_ += ",\"index\":";
    Int(buf_, static_cast<long long>(i));
    buf_ += ",\"name\":";
    Str(buf_, monitor_names_[i]);
    buf_ += ",\"final\":false,\"failing\":";
    Bool(buf_, failing);
    buf_ += ",\"first_failure_s\":";
    const std::optional<TimeNs>& at = s.first_failure[i];
    if (at) Num(buf_, NsToSeconds(*at));
    else buf_ += "null";
    buf_ += '}';
    Put(ch_expect_, now);
  }
}

void McapObserver::Finish(TimeNs end, const std::vector<ExpectationResult>& results) {
  // every snapshot written first (the thread drains the ring before it stops)
  StopThread();
  if (failed_.load()) std::rethrow_exception(error_);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const ExpectationResult& e = results[i];
    Open(buf_, end);
    buf_ += ",\"index\":";
    Int(buf_, static_cast<long long>(i));
    buf_ += ",\"name\":";
    Str(buf_, e.name);
    buf_ += ",\"final\":true,\"failing\":";
    Bool(buf_, !e.passed);
    buf_ += ",\"passed\":";
    Bool(buf_, e.passed);
    buf_ += ",\"first_failure_s\":";
    if (e.failed_at_s) Num(buf_, *e.failed_at_s);
    else buf_ += "null";
    buf_ += ",\"measured\":";
    Num(buf_, e.measured);
    buf_ += ",\"limit\":";
    Num(buf_, e.limit);
    buf_ += ",\"unit\":";
    Str(buf_, e.unit);
    buf_ += ",\"detail\":";
    Str(buf_, e.detail);
    buf_ += '}';
    Put(ch_expect_, end);
  }
  bool passed = true;
  for (const ExpectationResult& e : results) passed = passed && e.passed;
  writer_.AddMetadata("handjog.run", {{"name", info_.name},
                                      {"file", info_.file},
                                      {"urdf", info_.robot_urdf},
                                      {"passed", passed ? "true" : "false"},
                                      {"sim_time_s", std::to_string(NsToSeconds(end))}});
  writer_.Close();
  finished_ = true;
}

}  // namespace handjog::scenario
