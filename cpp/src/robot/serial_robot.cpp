// SerialRobot: the chain, its checks, forward kinematics, the Jacobian, DH tables.
#include "rvc/robot/serial_robot.hpp"

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/jntarray.hpp>

#include <Eigen/LU>
#include <utility>

#include "kdl_chain.hpp"
#include "rvc/error.hpp"
#include "target.hpp"

namespace rvc::robot {
namespace {

/// M(q) of a joint: rotation by q about, or translation by q along, the line (point, axis).
Eigen::Isometry3d motion(const Joint& j, bool z_at_origin, double q) {
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  if (j.type == JointType::Prismatic) {
    M.translation() = q * j.axis;
  } else if (z_at_origin) {
    const double c = std::cos(q), s = std::sin(q);
    M.linear() << c, -s, 0, s, c, 0, 0, 0, 1;
  } else {
    M.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
    M.translation() = j.point - M.linear() * j.point;
  }
  return M;
}

/// F * M(q) * tip, with the rotation about the parent's z (DH chains) done on the rows of tip.
inline Eigen::Isometry3d advance(const Eigen::Isometry3d& F, const Joint& j, bool z_at_origin, double q) {
  if (!z_at_origin) return F * motion(j, false, q) * j.tip;
  const double c = std::cos(q), s = std::sin(q);
  const auto& T = j.tip.matrix();
  Eigen::Isometry3d A;
  A.matrix().row(0) = c * T.row(0) - s * T.row(1);
  A.matrix().row(1) = s * T.row(0) + c * T.row(1);
  A.matrix().row(2) = T.row(2);
  A.matrix().row(3) << 0, 0, 0, 1;
  return F * A;
}

KDL::Chain build_chain(const std::vector<Joint>& joints, const Eigen::Isometry3d& tool) {
  KDL::Chain c;
  for (const Joint& j : joints) {
    const KDL::Vector p(j.point.x(), j.point.y(), j.point.z()), a(j.axis.x(), j.axis.y(), j.axis.z());
    const auto type = j.type == JointType::Prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
    c.addSegment(KDL::Segment(j.link, KDL::Joint(j.name, p, a, type), detail::to_kdl(j.tip)));
  }
  c.addSegment(KDL::Segment("tool", KDL::Joint(KDL::Joint::None), detail::to_kdl(tool)));
  return c;
}

}  // namespace

SerialRobot::SerialRobot(std::vector<Joint> joints, const Eigen::Isometry3d& base, const Eigen::Isometry3d& tool,
                         std::string name, std::string root_link)
    : joints_(std::move(joints)), base_(base), tool_(tool), name_(std::move(name)), root_link_(std::move(root_link)) {
  if (joints_.empty()) throw InvalidInput("a robot needs at least one joint");
  if (dof() > kMaxDof) throw InvalidInput(str("the chain has ", dof(), " joints; at most ", kMaxDof, " are supported"));
  detail::require_rigid(base_, "base transform", 1e-9);
  detail::require_rigid(tool_, "tool transform", 1e-9);
  for (int i = 0; i < dof(); ++i) {
    Joint& j = joints_[i];
    const std::string who = str("joint ", i, j.name.empty() ? "" : " (" + j.name + ")");
    if (!j.point.allFinite()) throw InvalidInput(who + ": axis point is not finite");
    const double n = j.axis.norm();
    if (!std::isfinite(n) || n < 1e-12)
      throw InvalidInput(str(who, ": axis [", j.axis.transpose(), "] is not a direction"));
    j.axis /= n;
    detail::require_rigid(j.tip, who + ": link transform", 1e-9);
    if (std::isnan(j.lower) || std::isnan(j.upper) || !(j.lower < j.upper))
      throw InvalidInput(str(who, ": limits [", j.lower, ", ", j.upper, "] must satisfy lower < upper"));
    if (!(j.velocity > 0)) throw InvalidInput(str(who, ": velocity limit ", j.velocity, " must be positive (or inf)"));
    if (j.name.empty()) j.name = str("joint", i + 1);
    if (j.link.empty()) j.link = str("link", i + 1);
    z_at_origin_.push_back(j.type == JointType::Revolute && j.point.isZero(0) && j.axis == Eigen::Vector3d::UnitZ());
  }
  base_inv_ = base_.inverse(Eigen::Isometry);
  kdl_ = std::make_unique<Kdl>(Kdl{build_chain(joints_, tool_)});
}

SerialRobot::SerialRobot(const SerialRobot& o)
    : joints_(o.joints_),
      z_at_origin_(o.z_at_origin_),
      base_(o.base_),
      tool_(o.tool_),
      base_inv_(o.base_inv_),
      name_(o.name_),
      root_link_(o.root_link_),
      kdl_(std::make_unique<Kdl>(*o.kdl_)) {}
SerialRobot& SerialRobot::operator=(const SerialRobot& o) {
  if (this != &o) *this = SerialRobot(o);
  return *this;
}
SerialRobot::SerialRobot(SerialRobot&&) noexcept = default;
SerialRobot& SerialRobot::operator=(SerialRobot&&) noexcept = default;
SerialRobot::~SerialRobot() = default;

Eigen::VectorXd SerialRobot::lower() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].lower;
  return v;
}
Eigen::VectorXd SerialRobot::upper() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].upper;
  return v;
}
Eigen::VectorXd SerialRobot::velocity_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].velocity;
  return v;
}

void SerialRobot::require_q(const Eigen::Ref<const Eigen::VectorXd>& q, const char* what) const {
  if (q.size() != dof()) throw InvalidInput(str(what, " has ", q.size(), " entries; the robot has ", dof(), " joints"));
  for (int i = 0; i < dof(); ++i)
    if (!std::isfinite(q[i])) throw InvalidInput(str(what, "[", i, "]=", q[i], " is not finite"));
}

Eigen::Isometry3d SerialRobot::chain_fk(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  Eigen::Isometry3d F = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i) F = advance(F, joints_[i], z_at_origin_[i], q[i]);
  return F * tool_;
}

Eigen::Isometry3d SerialRobot::fk(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  require_q(q);
  return base_ * chain_fk(q);
}

void SerialRobot::fk_all(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Isometry3d* frames) const {
  require_q(q);
  frames[0] = base_;
  for (int i = 0; i < dof(); ++i) frames[i + 1] = advance(frames[i], joints_[i], z_at_origin_[i], q[i]);
}

Eigen::Isometry3d SerialRobot::fk_kdl(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  require_q(q);
  KDL::ChainFkSolverPos_recursive solver(kdl_->chain);
  KDL::JntArray jq(dof());
  for (int i = 0; i < dof(); ++i) jq(i) = q[i];
  KDL::Frame F;
  solver.JntToCart(jq, F);
  return base_ * detail::to_eigen(F);
}

void SerialRobot::joint_axes(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixX3d> points,
                             Eigen::Ref<Eigen::MatrixX3d> directions) const {
  require_q(q);
  if (points.rows() != dof() || directions.rows() != dof()) throw InvalidInput("joint_axes: outputs must be dof x 3");
  Eigen::Isometry3d F = base_;
  for (int i = 0; i < dof(); ++i) {
    points.row(i) = (F * joints_[i].point).transpose();
    directions.row(i) = (F.linear() * joints_[i].axis).transpose();
    F = advance(F, joints_[i], z_at_origin_[i], q[i]);
  }
}

void SerialRobot::jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Jacobian> J) const {
  require_q(q);
  if (J.cols() != dof()) throw InvalidInput(str("jacobian: the output has ", J.cols(), " columns, not ", dof()));
  Eigen::Vector3d p[kMaxDof], z[kMaxDof];
  Eigen::Isometry3d F = base_;
  for (int i = 0; i < dof(); ++i) {
    p[i] = F * joints_[i].point;
    z[i] = F.linear() * joints_[i].axis;
    F = advance(F, joints_[i], z_at_origin_[i], q[i]);
  }
  const Eigen::Vector3d pe = F * tool_.translation();
  for (int i = 0; i < dof(); ++i) {
    if (joints_[i].type == JointType::Prismatic) {
      J.col(i) << z[i], Eigen::Vector3d::Zero();
    } else {
      J.col(i) << z[i].cross(pe - p[i]), z[i];
    }
  }
}

Jacobian SerialRobot::jacobian(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  Jacobian J(6, dof());
  jacobian(q, J);
  return J;
}

double SerialRobot::manipulability(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const Jacobian J = jacobian(q);
  const double det = dof() >= 6 ? (J * J.transpose()).determinant() : (J.transpose() * J).determinant();
  return std::sqrt(std::max(0.0, det));
}

SerialRobot SerialRobot::from_dh(const std::vector<DhRow>& table, DhConvention convention, std::vector<double> lower,
                                 std::vector<double> upper, std::vector<double> velocity,
                                 std::vector<std::string> joint_names, const Eigen::Isometry3d& base,
                                 const Eigen::Isometry3d& tool, std::string name) {
  const std::size_t n = table.size();
  if (n == 0) throw InvalidInput("the DH table has no rows");
  auto sized = [n](const auto& v, const char* what) {
    if (!v.empty() && v.size() != n)
      throw InvalidInput(str(what, " has ", v.size(), " entries; the DH table has ", n, " rows"));
  };
  sized(lower, "lower limits"), sized(upper, "upper limits"), sized(velocity, "velocity limits");
  sized(joint_names, "joint_names");
  std::vector<Joint> joints(n);
  for (std::size_t i = 0; i < n; ++i) {
    const DhRow& r = table[i];
    for (double v : {r.a, r.alpha, r.d, r.theta})
      if (!std::isfinite(v)) throw InvalidInput(str("DH row ", i, " has a value that is not finite (", v, ")"));
    Joint& j = joints[i];
    j.type = r.type;
    const Eigen::Isometry3d Rz(Eigen::AngleAxisd(r.theta, Eigen::Vector3d::UnitZ()));
    const Eigen::Isometry3d Rx(Eigen::AngleAxisd(r.alpha, Eigen::Vector3d::UnitX()));
    const Eigen::Translation3d Tz(0, 0, r.d), Tx(r.a, 0, 0);
    if (convention == DhConvention::Standard) {
      j.tip = Rz * Tz * Tx * Rx;  // the joint moves about (or along) the parent's z through its origin
    } else {
      const Eigen::Isometry3d pre = Rx * Tx;  // the joint's axis is z of Rx(alpha) Tx(a)
      j.point = pre.translation();
      j.axis = pre.linear().col(2);
      j.tip = pre * Rz * Tz;
    }
    j.tip.makeAffine();
    if (r.type == JointType::Prismatic && (lower.empty() || upper.empty()))
      throw InvalidInput(str("DH row ", i, " is a prismatic joint: give its limits"));
    if (!lower.empty()) j.lower = lower[i];
    if (!upper.empty()) j.upper = upper[i];
    if (!velocity.empty()) j.velocity = velocity[i];
    if (!joint_names.empty()) j.name = joint_names[i];
  }
  return SerialRobot(std::move(joints), base, tool, std::move(name), "link0");
}

double position_error(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  return (A.translation() - B.translation()).norm();
}

double rotation_error(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  // Angle of R = A^T B by atan2(|axis sin|, cos): accurate near 0, unlike acos of the trace.
  const Eigen::Matrix3d R = A.linear().transpose() * B.linear();
  const Eigen::Vector3d s(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * s.norm(), 0.5 * (R.trace() - 1.0));
}

}  // namespace rvc::robot
