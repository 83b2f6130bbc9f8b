// Multipoint trapezoidal trajectories: one trapezoid per segment, waypoint velocities by
// the report's heuristic (section 1.2), segments synchronised across axes.
#include <cmath>

#include "rvc/error.hpp"
#include "rvc/traj/trapezoidal.hpp"
#include "waypoints.hpp"

namespace rvc::traj {
namespace detail {

void check_waypoints(const Eigen::MatrixXd& q, double t0) {
  const Eigen::Index n = q.rows(), dof = q.cols();
  if (n < 2) throw InvalidInput(str("q has ", n, " waypoints; at least 2 are needed"));
  if (dof < 1) throw InvalidInput("q has no axes");
  if (!std::isfinite(t0)) throw InvalidInput(str("t0=", t0, " is not finite"));
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index i = 0; i < dof; ++i)
      if (!std::isfinite(q(k, i))) throw InvalidInput(str("q[", k, ", ", i, "]=", q(k, i), " is not finite"));
}

void check_axes(const Eigen::VectorXd& v, Eigen::Index dof, const char* name, bool positive) {
  if (v.size() != dof) throw InvalidInput(str(name, " has ", v.size(), " entries but q has ", dof, " axes"));
  for (Eigen::Index i = 0; i < dof; ++i) {
    if (!std::isfinite(v[i])) throw InvalidInput(str(name, "[", i, "]=", v[i], " is not finite"));
    if (positive && !(v[i] > 0.0)) throw InvalidInput(str(name, "[", i, "]=", v[i], " must be positive"));
  }
}

Eigen::MatrixXd waypoint_velocities(const Eigen::MatrixXd& q, const Eigen::VectorXd& vmax, const Eigen::VectorXd& v0,
                                    const Eigen::VectorXd& vn, bool heuristic) {
  const Eigen::Index n = q.rows(), dof = q.cols();
  auto sgn = [](double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); };
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(n, dof);
  V.row(0) = v0.transpose();
  V.row(n - 1) = vn.transpose();
  if (heuristic)
    for (Eigen::Index k = 1; k + 1 < n; ++k)
      for (Eigen::Index i = 0; i < dof; ++i) {
        const double s_in = sgn(q(k, i) - q(k - 1, i)), s_out = sgn(q(k + 1, i) - q(k, i));
        V(k, i) = s_in == s_out ? s_in * vmax[i] : 0.0;
      }
  return V;
}

}  // namespace detail

PiecewisePolynomial multipoint_trapezoidal(const Eigen::MatrixXd& q, const Eigen::VectorXd& amax,
                                           const Eigen::VectorXd& vmax, const Eigen::VectorXd& v0,
                                           const Eigen::VectorXd& vn, bool heuristic, double t0) {
  detail::check_waypoints(q, t0);
  const Eigen::Index dof = q.cols();
  detail::check_axes(amax, dof, "amax", true);
  detail::check_axes(vmax, dof, "vmax", true);
  detail::check_axes(v0, dof, "v0", false);
  detail::check_axes(vn, dof, "vn", false);

  // Each segment: minimum time per axis, then every axis re-planned for the slowest's duration.
  auto plan = [&](Eigen::Index k, const Eigen::MatrixXd& V, std::vector<TrapezoidProfile>& seg, Eigen::Index& i) {
    Eigen::Index slow = 0;
    for (i = 0; i < dof; ++i) {
      TrapezoidSpec s;
      s.amax = amax[i], s.vmax = vmax[i], s.v0 = V(k, i), s.v1 = V(k + 1, i);
      seg[i] = plan_trapezoid(q(k, i), q(k + 1, i), s);
      if (seg[i].T > seg[slow].T) slow = i;
    }
    const double T = seg[slow].T;
    for (i = 0; i < dof; ++i) {
      if (seg[i].T == T) continue;
      TrapezoidSpec s;
      s.duration = T, s.amax = amax[i], s.v0 = V(k, i), s.v1 = V(k + 1, i);
      seg[i] = plan_trapezoid(q(k, i), q(k + 1, i), s);
      if (std::abs(seg[i].vc) > vmax[i] * (1.0 + 1e-12))
        throw Infeasible(str("synchronised to T=", T, ", the cruise velocity |vc|=", std::abs(seg[i].vc),
                             " exceeds vmax=", vmax[i]));
    }
  };
  const auto segs =
      detail::plan_segments<TrapezoidProfile>(q, vmax, detail::waypoint_velocities(q, vmax, v0, vn, heuristic), plan);

  return detail::stack_segments(segs, t0);
}

}  // namespace rvc::traj
