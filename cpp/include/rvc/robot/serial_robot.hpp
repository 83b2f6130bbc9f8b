// A serial robot: a chain of revolute and prismatic joints with limits, a base and a tool
// transform; forward kinematics, the geometric Jacobian and numeric inverse kinematics for
// any number of joints. Built from a DH table or a URDF file.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace rvc::robot {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

enum class JointType { Revolute, Prismatic };

/// One joint and the link it moves, in the frame of the parent link (KDL's segment model):
///   child = parent * M(q) * tip,
/// where M(q) rotates by q about (revolute) or translates by q along (prismatic) the line
/// through `point` with unit direction `axis`, both in the parent's frame. A URDF joint
/// has point = origin.xyz, axis = origin.R * axis, tip = origin; a standard DH row has
/// point = 0, axis = z, tip = Rz(theta) Tz(d) Tx(a) Rx(alpha).
struct Joint {
  std::string name;
  std::string link;  ///< name of the child link
  JointType type = JointType::Revolute;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();
  double lower = -2 * M_PI, upper = 2 * M_PI;  ///< position limits (rad or m); may be infinite
  double velocity = INFINITY;                  ///< velocity limit (rad/s or m/s); inf if unknown
};

enum class DhConvention {
  Standard,  ///< T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i) (Denavit-Hartenberg; Siciliano et al., Robotics, 2.8.2)
  Modified   ///< T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i) (Craig)
};

/// One row of a DH table. The joint variable adds to theta (revolute) or d (prismatic):
/// the row's theta or d is that joint's offset.
struct DhRow {
  double a = 0, alpha = 0, d = 0, theta = 0;
  JointType type = JointType::Revolute;
};

struct IkNumericOptions {
  int restarts = 50;        ///< random restarts within the limits after the seed
  unsigned seed = 0;        ///< of the restarts' random generator
  double tolerance = 1e-9;  ///< position (m) and rotation (rad) error of a solution
  int candidates = 1;       ///< solutions to find before choosing the one nearest the seed
};

struct IkNumericResult {
  Eigen::VectorXd q;
  bool success = false;
  int attempts = 0;
  double position_error = INFINITY, rotation_error = INFINITY;
};

/// A serial chain of joints. Frames: `base` places the chain's root link in the world, and
/// every pose (fk, fk_all, IK targets) and the Jacobian are in the world frame (the robot's
/// base frame when base is the identity); `tool` maps the last link (the flange) to the TCP.
///
/// Const member functions keep no state: one object may be used from many threads.
class SerialRobot {
 public:
  static constexpr int kMaxDof = 64;

  /// Throws rvc::InvalidInput for no joints, more than kMaxDof, a zero axis, non-rigid
  /// transforms, or limits that are NaN or not lower < upper.
  explicit SerialRobot(std::vector<Joint> joints, const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity(),
                       const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity(), std::string name = "",
                       std::string root_link = "base");
  SerialRobot(const SerialRobot& other);
  SerialRobot& operator=(const SerialRobot& other);
  SerialRobot(SerialRobot&&) noexcept;
  SerialRobot& operator=(SerialRobot&&) noexcept;
  virtual ~SerialRobot();

  /// From a DH table (one row per joint). Joint names default to joint1 ... jointN and
  /// link names to link1 ... linkN; revolute limits default to +-2 pi; prismatic joints
  /// need their limits.
  static SerialRobot from_dh(const std::vector<DhRow>& table, DhConvention convention, std::vector<double> lower = {},
                             std::vector<double> upper = {}, std::vector<double> velocity = {},
                             std::vector<std::string> joint_names = {},
                             const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity(),
                             const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity(), std::string name = "");

  /// From a URDF file: the chain from `base_link` (default: the root) to `tip_link`
  /// (default: the only leaf; an error names the leaves if there are several). Fixed joints
  /// are folded into the next moving joint (or, after the last, into the last link, which
  /// becomes the tip link); revolute, continuous and prismatic joints keep their limits.
  static SerialRobot from_urdf(const std::string& path, const std::string& base_link = "",
                               const std::string& tip_link = "",
                               const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity(),
                               const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity());

  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::string& name() const { return name_; }
  const std::string& root_link() const { return root_link_; }
  const Eigen::Isometry3d& base() const { return base_; }
  const Eigen::Isometry3d& tool() const { return tool_; }
  Eigen::VectorXd lower() const;
  Eigen::VectorXd upper() const;
  Eigen::VectorXd velocity_limits() const;

  /// Throws rvc::InvalidInput unless q has dof() finite entries (`what` names it).
  void require_q(const Eigen::Ref<const Eigen::VectorXd>& q, const char* what = "q") const;

  /// TCP pose in the world frame (no allocation).
  Eigen::Isometry3d fk(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// The world frames of the root link and of every link: frames[0] = base, frames[i] the
  /// link moved by joint i (dof() + 1 frames; the TCP is fk(q)).
  void fk_all(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Isometry3d* frames) const;
  /// The TCP pose through KDL's ChainFkSolverPos_recursive (a reference for tests).
  Eigen::Isometry3d fk_kdl(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Geometric Jacobian (6 x dof): rows [v; w], v the velocity of the TCP origin, both in
  /// the world frame. Into J, which must be 6 x dof (no allocation).
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Jacobian> J) const;
  Jacobian jacobian(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Yoshikawa's sqrt(det(J J^T)) (of J^T J for fewer than 6 joints).
  double manipulability(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Each joint's axis in the world frame: a point on it (row i of points) and its unit
  /// direction (row i of directions); both dof x 3.
  void joint_axes(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixX3d> points,
                  Eigen::Ref<Eigen::MatrixX3d> directions) const;

  /// Numeric IK: KDL's ChainIkSolverPos_LMA from q_seed, then from seeded random restarts
  /// within the limits, each polished by Newton steps. A solution lies within the limits
  /// (revolute joints moved by whole turns, nearest the seed) and reproduces T to the
  /// tolerance; of the first `candidates` solutions the one nearest the seed is returned.
  /// Without a solution, the best attempt with success = false.
  IkNumericResult ik_numeric(const Eigen::Isometry3d& T, const Eigen::Ref<const Eigen::VectorXd>& q_seed,
                             const IkNumericOptions& options = {}) const;

 protected:
  /// The chain's TCP pose relative to the root link (no base).
  Eigen::Isometry3d chain_fk(const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  struct Kdl;
  std::vector<Joint> joints_;
  std::vector<char> z_at_origin_;  // the joint's axis is the parent's z through its origin
  Eigen::Isometry3d base_, tool_, base_inv_;
  std::string name_, root_link_;
  std::unique_ptr<Kdl> kdl_;
};

/// Pose errors: translation distance and rotation angle between two poses.
double position_error(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B);
double rotation_error(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B);

}  // namespace rvc::robot
