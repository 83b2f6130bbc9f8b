// The Franka Emika Panda's modified DH table, limits and speeds.
#include "rvc/robot/franka_panda.hpp"

namespace rvc::robot {

SerialRobot franka_panda(const Eigen::Isometry3d& tool, const Eigen::Isometry3d& base) {
  const std::vector<DhRow> table = {{0, 0, 0.333, 0},         {0, -M_PI / 2, 0, 0},           {0, M_PI / 2, 0.316, 0},
                                    {0.0825, M_PI / 2, 0, 0}, {-0.0825, -M_PI / 2, 0.384, 0}, {0, M_PI / 2, 0, 0},
                                    {0.088, M_PI / 2, 0, 0}};
  const std::vector<double> lower = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const std::vector<double> upper = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  const std::vector<double> speed = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
  std::vector<std::string> names;
  for (int i = 1; i <= 7; ++i) names.push_back("panda_joint" + std::to_string(i));
  const SerialRobot dh =
      SerialRobot::from_dh(table, DhConvention::Modified, lower, upper, speed, names, base, tool, "panda");
  // The flange 0.107 m along z of frame 7 belongs to the last link.
  std::vector<Joint> joints = dh.joints();
  Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
  flange.translation().z() = 0.107;
  joints.back().tip = joints.back().tip * flange;
  for (int i = 0; i < 7; ++i) joints[i].link = "panda_link" + std::to_string(i + 1);
  joints.back().link = "panda_link8";
  return SerialRobot(std::move(joints), base, tool, "panda", "panda_link0");
}

}  // namespace rvc::robot
