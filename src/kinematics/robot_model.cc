#include "kinematics/robot_model.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "core/errors.h"

namespace handjog::kinematics {
namespace {

// collects urdfdom's error messages while a parse runs, so the InputError can say
// what the parser disliked; restores the previous handler on scope exit
class ParserLog : public console_bridge::OutputHandler {
 public:
  ParserLog() : previous_(console_bridge::getOutputHandler()) {
    console_bridge::useOutputHandler(this);
  }
  ~ParserLog() override { console_bridge::useOutputHandler(previous_); }
  ParserLog(const ParserLog&) = delete;
  ParserLog& operator=(const ParserLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!errors_.empty()) errors_ += "; ";
    errors_ += text;
  }
  const std::string& errors() const { return errors_; }

 private:
  console_bridge::OutputHandler* previous_;
  std::string errors_;
};

std::uint64_t Fnv1a64(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

Isometry3d ToIsometry(const urdf::Pose& pose) {
  Isometry3d t = Isometry3d::Identity();
  Quaterniond r(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  t.linear() = r.normalized().toRotationMatrix();
  t.translation() = Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

const char* JointTypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

// the joints from link `from` up to link `to`, child-most first; false when `to`
// is not an ancestor of (or equal to) `from`
bool PathToAncestor(const urdf::ModelInterface& urdf, const std::string& from,
                    const std::string& to, std::vector<urdf::JointConstSharedPtr>* path) {
  path->clear();
  urdf::LinkConstSharedPtr link = urdf.getLink(from);
  while (link && link->name != to) {
    urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) return false;
    path->push_back(joint);
    link = urdf.getLink(joint->parent_link_name);
  }
  return link != nullptr;
}

}  // namespace

RobotModel RobotModel::FromUrdfFile(const std::string& path, const std::string& base_link,
                                    const std::string& tool0_link,
                                    const std::string& tcp_link) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "cannot read URDF file");
  return FromUrdfString(text.str(), path, base_link, tool0_link, tcp_link);
}

RobotModel RobotModel::FromUrdfString(const std::string& xml, const std::string& origin,
                                      const std::string& base_link,
                                      const std::string& tool0_link,
                                      const std::string& tcp_link) {
  // parse, keeping urdfdom's complaints for the message
  urdf::ModelInterfaceSharedPtr urdf;
  std::string parser_errors;
  {
    ParserLog log;
    urdf = urdf::parseURDF(xml);
    parser_errors = log.errors();
  }
  if (!urdf) {
    std::string what = "URDF parse failed";
    if (!parser_errors.empty()) what += ": " + parser_errors;
    throw InputError(origin, 0, what);
  }

  for (const std::string* name : {&base_link, &tool0_link, &tcp_link}) {
    if (!urdf->getLink(*name)) {
      throw InputError(origin, 0, "URDF has no link named '" + *name + "'");
    }
  }

  // walk tcp -> base_link, then reverse to base -> tcp order
  std::vector<urdf::JointConstSharedPtr> chain;
  if (!PathToAncestor(*urdf, tcp_link, base_link, &chain)) {
    throw InputError(origin, 0,
                     "link '" + tcp_link + "' is not below link '" + base_link + "' in the URDF");
  }
  std::vector<urdf::JointConstSharedPtr> down(chain.rbegin(), chain.rend());

  // classify joints and count the moving ones
  int moving = 0;
  for (const auto& joint : down) {
    if (joint->type == urdf::Joint::FIXED) continue;
    if (joint->type != urdf::Joint::REVOLUTE) {
      throw InputError(origin, 0,
                       "joint '" + joint->name + "' between '" + base_link + "' and '" +
                           tcp_link + "' is " + JointTypeName(joint->type) +
                           "; only revolute (with limits) and fixed joints are supported");
    }
    ++moving;
  }
  if (moving != kNumJoints) {
    throw InputError(origin, 0,
                     "the chain '" + base_link + "' -> '" + tcp_link + "' has " +
                         std::to_string(moving) + " revolute joints; expected " +
                         std::to_string(kNumJoints));
  }

  // fold fixed joints into the offsets around each revolute joint
  RobotModel model;
  model.name_ = urdf->getName();
  model.hash_ = Fnv1a64(xml);
  Isometry3d pending = Isometry3d::Identity();
  int index = 0;
  std::string last_child;
  for (const auto& joint : down) {
    const Isometry3d origin_tf = ToIsometry(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) {
      pending = pending * origin_tf;
      continue;
    }
    JointInfo& info = model.joints_[index];
    info.name = joint->name;
    if (index == 0) {
      model.base_offset_ = pending;
      info.origin = origin_tf;
    } else {
      info.origin = pending * origin_tf;
    }
    pending = Isometry3d::Identity();

    const Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (!(axis.norm() > 1e-12)) {
      throw InputError(origin, 0, "joint '" + joint->name + "' has a zero axis");
    }
    info.axis = axis.normalized();

    if (!joint->limits) {
      throw InputError(origin, 0, "joint '" + joint->name + "' has no <limit>");
    }
    info.lower = joint->limits->lower;
    info.upper = joint->limits->upper;
    info.max_velocity = joint->limits->velocity;
    info.max_effort = joint->limits->effort;
    if (!(info.lower < info.upper)) {
      throw InputError(origin, 0,
                       "joint '" + joint->name + "' has limit lower >= upper (missing "
                       "lower/upper attributes?)");
    }
    if (!(info.max_velocity > 0.0)) {
      throw InputError(origin, 0, "joint '" + joint->name + "' has no positive limit velocity");
    }
    if (!(info.max_effort > 0.0)) {
      throw InputError(origin, 0, "joint '" + joint->name + "' has no positive limit effort");
    }
    model.lower_[index] = info.lower;
    model.upper_[index] = info.upper;
    model.max_velocity_[index] = info.max_velocity;
    last_child = joint->child_link_name;
    ++index;
  }
  model.tcp_offset_ = pending;

  // tool0 must hang off the last moving link through fixed joints only
  std::vector<urdf::JointConstSharedPtr> tool_path;
  if (!PathToAncestor(*urdf, tool0_link, last_child, &tool_path)) {
    throw InputError(origin, 0,
                     "link '" + tool0_link + "' is not rigidly attached below link '" +
                         last_child + "' (the child of joint '" +
                         model.joints_[kNumJoints - 1].name + "')");
  }
  Isometry3d tool0 = Isometry3d::Identity();
  for (auto it = tool_path.rbegin(); it != tool_path.rend(); ++it) {
    if ((*it)->type != urdf::Joint::FIXED) {
      throw InputError(origin, 0,
                       "link '" + tool0_link + "' is attached through " +
                           JointTypeName((*it)->type) + " joint '" + (*it)->name +
                           "'; expected fixed joints only after the last revolute joint");
    }
    tool0 = tool0 * ToIsometry((*it)->parent_to_joint_origin_transform);
  }
  model.tool0_offset_ = tool0;
  return model;
}

}  // namespace handjog::kinematics
