// The checks of poses that robot models and inverse-kinematics entry points make (internal).
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "rvc/error.hpp"

namespace rvc::robot::detail {

/// Throws rvc::InvalidInput unless T is finite and its rotation block is a proper rotation
/// (|R^T R - I|_F <= tol, det R > 0). `what` names the transform in the message.
inline void require_rigid(const Eigen::Isometry3d& T, const std::string& what, double tol) {
  if (!T.matrix().allFinite()) throw InvalidInput(what + " is not finite");
  const Eigen::Matrix3d R = T.linear();
  const double rerr = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  if (!(rerr <= tol) || R.determinant() < 0)
    throw InvalidInput(str(what, " rotation is not a rotation matrix (|R^T R - I| = ", rerr, " > ", tol,
                           ", det = ", R.determinant(), ")"));
}

/// The check of an IK target: a scaled or sheared rotation block has no joint solution and
/// would otherwise be fitted in a least-squares sense.
inline void require_target(const Eigen::Isometry3d& T) { require_rigid(T, "target pose", 1e-6); }

}  // namespace rvc::robot::detail
