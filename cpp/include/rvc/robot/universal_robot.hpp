// The Universal Robots arms (CB3: UR3, UR5, UR10; e-Series: UR3e, UR5e, UR10e, UR16e): the
// DH tables UR publishes, their velocity limits, and analytic inverse kinematics (all
// branches) on top of SerialRobot.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rvc/robot/serial_robot.hpp"

namespace rvc::robot {

enum class UrModel { UR3, UR5, UR10, UR3e, UR5e, UR10e, UR16e };

/// The non-zero entries of a UR arm's standard DH table (metres): d = [d1, 0, 0, d4, d5, d6],
/// a = [0, a2, a3, 0, 0, 0], alpha = [pi/2, 0, 0, pi/2, -pi/2, 0], theta offsets 0.
struct UrGeometry {
  double d1, a2, a3, d4, d5, d6;
};

/// Every model, in the order of the enum.
const std::vector<UrModel>& ur_models();
const UrGeometry& ur_geometry(UrModel model);
/// "UR5", "UR10e", ...
const char* ur_name(UrModel model);
/// The model of a name, case-insensitive ("ur5e" or "UR5e"); rvc::InvalidInput names the
/// known ones otherwise.
UrModel ur_model(const std::string& name);
/// Maximum joint speeds of the controller (rad/s), from UR's technical specifications.
Vector6d ur_velocity_limits(UrModel model);

/// A UR arm as a SerialRobot of its DH chain. Base: the UR base frame (URDF models'
/// base_link is this frame rotated by pi about z). Flange: DH frame 6 (URDF "tool0");
/// `tool` maps the flange to the TCP. Joint limits default to +-2 pi. Joint names are the
/// URDF's (shoulder_pan_joint ... wrist_3_joint).
class UniversalRobot : public SerialRobot {
 public:
  explicit UniversalRobot(UrModel model = UrModel::UR5, const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity(),
                          const Vector6d& lower = Vector6d::Constant(-2 * M_PI),
                          const Vector6d& upper = Vector6d::Constant(2 * M_PI),
                          const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

  UrModel model() const { return model_; }
  const UrGeometry& geometry() const { return ur_geometry(model_); }
  /// The standard DH table, one row per joint.
  std::array<DhRow, 6> dh() const;

  /// All analytic solutions (at most 8) within the joint limits, each checked by FK. Each
  /// joint is reported in (-pi, pi] when that is within its limits, else shifted by 2 pi.
  /// At the wrist singularity (sin q5 = 0) q6 is free and set to `q6_free` (q4 absorbs the
  /// rest). Throws rvc::Unreachable saying how far outside the workspace the pose is.
  std::vector<Vector6d> ik(const Eigen::Isometry3d& T, double q6_free = 0.0) const;
  /// The same into a caller's buffer, without allocation; returns the number of solutions.
  int ik(const Eigen::Isometry3d& T, double q6_free, Vector6d out[8]) const;
  /// The analytic solution nearest q_ref (each joint shifted by 2 pi k within the limits).
  Vector6d ik_nearest(const Eigen::Isometry3d& T, const Vector6d& q_ref) const;

 private:
  UrModel model_;
  Eigen::Isometry3d base_inv_, tool_inv_;
};

}  // namespace rvc::robot
