// The KDL chain of a SerialRobot and conversions between KDL and Eigen (internal).
#pragma once

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include "rvc/robot/serial_robot.hpp"

namespace rvc::robot {

struct SerialRobot::Kdl {
  KDL::Chain chain;  // one segment per joint, then a fixed segment for the tool (no base)
};

namespace detail {

inline KDL::Frame to_kdl(const Eigen::Isometry3d& T) {
  KDL::Frame F;
  for (int r = 0; r < 3; ++r) {
    F.p(r) = T.translation()[r];
    for (int c = 0; c < 3; ++c) F.M(r, c) = T.linear()(r, c);
  }
  return F;
}

inline Eigen::Isometry3d to_eigen(const KDL::Frame& F) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    T.translation()[r] = F.p(r);
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = F.M(r, c);
  }
  return T;
}

}  // namespace detail
}  // namespace rvc::robot
