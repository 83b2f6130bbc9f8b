// The UR5 (CB3) arm: DH model, forward kinematics, Jacobian, analytic and numeric IK.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

namespace rvc::robot {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Standard DH parameters of one joint: T = Rz(theta) Tz(d) Tx(a) Rx(alpha).
struct DH {
  double a, alpha, d;
};

/// The UR5 of Universal Robots (CB3 series), standard DH table as published by UR:
/// d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823,
/// alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]. Base: the UR base frame (URDF models' base_link is
/// this frame rotated by pi about z). Flange: DH frame 6 (URDF "tool0"); `tool` maps the
/// flange to the TCP. Joint limits default to +-2 pi.
///
/// The solvers keep preallocated KDL workspaces: per-sample calls do not allocate, and an
/// object must not be used from two threads at once (copy it per thread).
class UR5 {
 public:
  static const std::array<DH, 6> kDH;

  explicit UR5(const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity(),
               const Vector6d& lower = Vector6d::Constant(-2 * M_PI),
               const Vector6d& upper = Vector6d::Constant(2 * M_PI));
  UR5(const UR5& other);
  UR5& operator=(const UR5& other);
  ~UR5();

  const Eigen::Isometry3d& tool() const { return tool_; }
  const Vector6d& lower() const { return lower_; }
  const Vector6d& upper() const { return upper_; }

  /// TCP pose in the base frame (closed-form DH product, no allocation).
  Eigen::Isometry3d fk(const Vector6d& q) const;
  /// The same through KDL's ChainFkSolverPos_recursive (the reference).
  Eigen::Isometry3d fk_kdl(const Vector6d& q) const;
  /// Geometric Jacobian of the TCP ([v; w] in the base frame) by KDL's ChainJntToJacSolver.
  Matrix6d jacobian(const Vector6d& q) const;
  /// sqrt(det(J J^T)).
  double manipulability(const Vector6d& q) const;

  /// All analytic solutions (at most 8) within the joint limits, each checked by FK. Each
  /// joint is reported in (-pi, pi] when that is within its limits, else shifted by 2 pi.
  /// At the wrist singularity (sin q5 = 0) q6 is free and set to `q6_free` (q4 absorbs the
  /// rest). Throws rvc::Unreachable saying how far outside the workspace the pose is.
  std::vector<Vector6d> ik(const Eigen::Isometry3d& T, double q6_free = 0.0) const;
  /// The same into a caller's buffer, without allocation; returns the number of solutions.
  int ik(const Eigen::Isometry3d& T, double q6_free, Vector6d out[8]) const;
  /// The analytic solution nearest q_ref (each joint shifted by 2 pi k within the limits).
  Vector6d ik_nearest(const Eigen::Isometry3d& T, const Vector6d& q_ref) const;

  struct NumericResult {
    Vector6d q;
    bool success;
    int attempts;
    double position_error, rotation_error;
  };
  /// KDL ChainIkSolverPos_LMA from q_seed, then from seeded random restarts within the
  /// limits until a solution inside the limits reproduces T (1e-9 m, 1e-9 rad).
  NumericResult ik_numeric(const Eigen::Isometry3d& T, const Vector6d& q_seed, int restarts = 50,
                           unsigned seed = 0) const;

 private:
  struct Kdl;
  Eigen::Isometry3d tool_, tool_inv_;
  Vector6d lower_, upper_;
  std::unique_ptr<Kdl> kdl_;
};

/// Pose errors: translation distance and rotation angle between two poses.
double position_error(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B);
double rotation_error(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B);

}  // namespace rvc::robot
