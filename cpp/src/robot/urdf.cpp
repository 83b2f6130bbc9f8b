// SerialRobot::from_urdf: a chain of a URDF file, parsed by urdfdom, with the KDL chain
// built here from urdfdom's model (kdl_parser would bring ROS 1 client libraries along).
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "rvc/error.hpp"
#include "rvc/robot/serial_robot.hpp"

namespace rvc::robot {
namespace {

/// Collects urdfdom's error and warning messages instead of printing them.
class Capture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

urdf::ModelInterfaceSharedPtr parse(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InvalidInput(str("URDF file '", path, "' does not exist"));
  if (!fs::is_regular_file(path, ec)) throw InvalidInput(str("URDF path '", path, "' is not a file"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(str("URDF file '", path, "' cannot be read"));
  std::ostringstream text;
  text << in.rdbuf();
  static std::mutex mutex;  // console_bridge's output handler is global
  const std::lock_guard<std::mutex> lock(mutex);
  Capture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text.str());
  } catch (...) {
    model.reset();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model)
    throw InvalidInput(str("'", path, "' is not a valid URDF file",
                           capture.messages.empty() ? std::string() : ": " + capture.messages));
  return model;
}

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  T.translation() << p.position.x, p.position.y, p.position.z;
  return T;
}

urdf::LinkConstSharedPtr link_named(const urdf::ModelInterface& model, const std::string& name, const char* role) {
  urdf::LinkConstSharedPtr link = model.getLink(name);
  if (!link) throw InvalidInput(str(role, " '", name, "' is not a link of the URDF model '", model.getName(), "'"));
  return link;
}

void leaves(const urdf::LinkConstSharedPtr& link, std::vector<std::string>& out) {
  if (link->child_links.empty()) out.push_back(link->name);
  for (const auto& c : link->child_links) leaves(c, out);
}

/// The only leaf below `base`, or an error naming the first branching link and the leaves.
urdf::LinkConstSharedPtr only_leaf(urdf::LinkConstSharedPtr link) {
  while (!link->child_links.empty()) {
    if (link->child_links.size() > 1) {
      std::vector<std::string> names;
      leaves(link, names);
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw InvalidInput(str("the URDF tree branches at link '", link->name, "' (leaves: ", list,
                             "): give tip_link to choose the chain"));
    }
    link = link->child_links.front();
  }
  return link;
}

}  // namespace

SerialRobot SerialRobot::from_urdf(const std::string& path, const std::string& base_link, const std::string& tip_link,
                                   const Eigen::Isometry3d& base, const Eigen::Isometry3d& tool) {
  const urdf::ModelInterfaceSharedPtr model = parse(path);
  const urdf::LinkConstSharedPtr root =
      base_link.empty() ? model->getRoot() : link_named(*model, base_link, "base_link");
  if (!root) throw InvalidInput(str("the URDF model '", model->getName(), "' has no root link"));
  const urdf::LinkConstSharedPtr tip = tip_link.empty() ? only_leaf(root) : link_named(*model, tip_link, "tip_link");

  // The joints from tip up to the root, then reversed.
  std::vector<urdf::JointConstSharedPtr> path_joints;
  for (urdf::LinkConstSharedPtr l = tip; l != root; l = l->getParent()) {
    if (!l->getParent())
      throw InvalidInput(str("tip_link '", tip->name, "' is not below base_link '", root->name, "'"));
    path_joints.push_back(l->parent_joint);
  }
  std::reverse(path_joints.begin(), path_joints.end());

  std::vector<Joint> joints;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed joints since the last moving one
  for (const auto& uj : path_joints) {
    const Eigen::Isometry3d origin = pending * to_eigen(uj->parent_to_joint_origin_transform);
    if (uj->type == urdf::Joint::FIXED) {
      pending = origin;
      continue;
    }
    if (uj->type != urdf::Joint::REVOLUTE && uj->type != urdf::Joint::CONTINUOUS && uj->type != urdf::Joint::PRISMATIC)
      throw InvalidInput(str("joint '", uj->name,
                             "' is floating or planar: a serial chain has revolute, continuous, prismatic and "
                             "fixed joints"));
    Joint j;
    j.name = uj->name;
    j.link = uj->child_link_name;
    j.type = uj->type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
    j.point = origin.translation();
    j.axis = origin.linear() * Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
    j.tip = origin;
    if (uj->type == urdf::Joint::CONTINUOUS) {
      j.lower = -INFINITY, j.upper = INFINITY;
    } else if (uj->limits) {
      j.lower = uj->limits->lower, j.upper = uj->limits->upper;
    }
    if (uj->limits && uj->limits->velocity > 0) j.velocity = uj->limits->velocity;
    joints.push_back(j);
    pending = Eigen::Isometry3d::Identity();
  }
  if (joints.empty())
    throw InvalidInput(str("there is no moving joint between '", root->name, "' and '", tip->name, "'"));
  joints.back().tip = joints.back().tip * pending;  // trailing fixed joints: the tip link is the last link
  joints.back().link = tip->name;
  return SerialRobot(std::move(joints), base, tool, model->getName(), root->name);
}

}  // namespace rvc::robot
