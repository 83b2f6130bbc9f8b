// Numeric inverse kinematics of any SerialRobot: KDL's Levenberg-Marquardt solver with
// random restarts, a Newton polish, and solutions brought within the joint limits.
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/jntarray.hpp>

#include <Eigen/QR>
#include <random>

#include "kdl_chain.hpp"
#include "rvc/error.hpp"
#include "rvc/robot/serial_robot.hpp"
#include "target.hpp"

namespace rvc::robot {
namespace {

/// The interval restarts are drawn from: the limits where finite, else one turn (revolute)
/// or one metre (prismatic) next to the finite limit or about zero.
std::pair<double, double> sampling_range(const Joint& j) {
  const double span = j.type == JointType::Revolute ? 2 * M_PI : 1.0;
  double a = j.lower, b = j.upper;
  if (!std::isfinite(a)) a = std::isfinite(b) ? b - span : -span / 2;
  if (!std::isfinite(b)) b = a + span;
  return {a, b};
}

}  // namespace

IkNumericResult SerialRobot::ik_numeric(const Eigen::Isometry3d& T, const Eigen::Ref<const Eigen::VectorXd>& q_seed,
                                        const IkNumericOptions& opt) const {
  require_q(q_seed, "q_seed");
  detail::require_target(T);
  if (opt.restarts < 0) throw InvalidInput(str("restarts=", opt.restarts, " must be >= 0"));
  if (opt.candidates < 1) throw InvalidInput(str("candidates=", opt.candidates, " must be >= 1"));
  if (!(opt.tolerance >= 1e-14 && opt.tolerance <= 1e-2))
    throw InvalidInput(str("tolerance=", opt.tolerance, " must lie in [1e-14, 1e-2]"));
  const int n = dof();
  // The solver's own stopping threshold is below the tolerance: the polish takes it further.
  KDL::ChainIkSolverPos_LMA lma(kdl_->chain, Eigen::Matrix<double, 6, 1>::Ones(), std::min(1e-9, opt.tolerance), 200,
                                1e-15);
  const KDL::Frame target = detail::to_kdl(base_inv_ * T);
  KDL::JntArray q_init(n), q_out(n);
  Eigen::VectorXd q(n), dq(n);
  Jacobian J(6, n);
  std::mt19937 rng(opt.seed);
  // The fallback is the best attempt within the limits: the seed itself only if it is inside.
  bool seed_inside = true;
  for (int i = 0; i < n; ++i) seed_inside &= q_seed[i] >= joints_[i].lower && q_seed[i] <= joints_[i].upper;
  const Eigen::Isometry3d F0 = fk(q_seed);
  IkNumericResult best{q_seed, false, 0, seed_inside ? position_error(F0, T) : INFINITY,
                       seed_inside ? rotation_error(F0, T) : INFINITY};
  IkNumericResult chosen;
  int found = 0, runs = 0;
  double chosen_distance = INFINITY;
  for (int attempt = 0; attempt <= opt.restarts; ++attempt) {
    ++runs;
    for (int i = 0; i < n; ++i) {
      const auto [a, b] = sampling_range(joints_[i]);
      q_init(i) = attempt == 0 ? q_seed[i] : std::uniform_real_distribution<double>(a, b)(rng);
    }
    lma.CartToJnt(q_init, target, q_out);
    for (int i = 0; i < n; ++i) q[i] = std::isfinite(q_out(i)) ? q_out(i) : q_init(i);
    // Newton polish with the geometric Jacobian (least norm for redundant chains): LMA stops
    // near its threshold, two or three steps reach rounding.
    for (int it = 0; it < 3; ++it) {
      const Eigen::Isometry3d F = fk(q);
      const Eigen::AngleAxisd aa(T.linear() * F.linear().transpose());
      Vector6d e;
      e.head<3>() = T.translation() - F.translation();
      e.tail<3>() = aa.angle() * aa.axis();
      if (e.norm() < 1e-14) break;
      jacobian(q, J);
      dq = J.completeOrthogonalDecomposition().solve(e);
      if (!dq.allFinite() || dq.norm() > 0.1) break;  // far from a solution: Newton would wander
      q += dq;
    }
    bool inside = true;
    for (int i = 0; i < n; ++i) {
      const Joint& j = joints_[i];
      double x = q[i];
      if (j.type == JointType::Revolute) {  // whole turns, nearest the seed, then into the limits
        x = q_seed[i] + std::remainder(x - q_seed[i], 2 * M_PI);
        if (x > j.upper) x -= 2 * M_PI;
        if (x < j.lower) x += 2 * M_PI;
      }
      inside &= x >= j.lower && x <= j.upper;
      q[i] = x;
    }
    const Eigen::Isometry3d F = fk(q);
    const double pe = position_error(F, T), re = rotation_error(F, T);
    const bool ok = inside && pe <= opt.tolerance && re <= opt.tolerance;
    if (!ok) {
      if (!inside) continue;  // the best failure is one within the limits
      if (pe + re < best.position_error + best.rotation_error) best = {q, false, 0, pe, re};
      continue;
    }
    const double distance = (q - q_seed).norm();
    if (distance < chosen_distance) chosen = {q, true, 0, pe, re}, chosen_distance = distance;
    if (++found == opt.candidates) break;
  }
  IkNumericResult& r = found > 0 ? chosen : best;
  r.attempts = runs;
  return r;
}

}  // namespace rvc::robot
