// The Franka Emika Panda: seven revolute joints from the modified DH table, joint limits and
// speeds Franka publishes; numeric IK (SerialRobot::ik_numeric) covers it.
#pragma once

#include "rvc/robot/serial_robot.hpp"

namespace rvc::robot {

/// The Panda as a SerialRobot: modified (Craig) DH rows a, alpha, d of Franka's "Robot and
/// interface specifications", frame 0 = the URDF's panda_link0, the last link frame the
/// flange (URDF panda_link8, 0.107 m beyond frame 7). Joint names panda_joint1 ... 7.
SerialRobot franka_panda(const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity(),
                         const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

}  // namespace rvc::robot
