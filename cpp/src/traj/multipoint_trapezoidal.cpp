// Multipoint trapezoidal trajectories: one trapezoid per segment, waypoint velocities by
// the report's heuristic (section 1.2), segments synchronised across axes.
#include <algorithm>
#include <cmath>

#include "rvc/error.hpp"
#include "rvc/traj/trapezoidal.hpp"

namespace rvc::traj {
namespace {

double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

struct Failure {
  Eigen::Index segment = -1, axis = -1;
  std::string what;
};

// Plans the segments from `first` on with the current waypoint velocities V; returns the
// first failure.
Failure plan_from(Eigen::Index first, const Eigen::MatrixXd& q, const Eigen::VectorXd& amax,
                  const Eigen::VectorXd& vmax, const Eigen::MatrixXd& V,
                  std::vector<std::vector<TrapezoidProfile>>& out) {
  const Eigen::Index n = q.rows(), dof = q.cols();
  for (Eigen::Index k = first; k + 1 < n; ++k) {
    std::vector<TrapezoidProfile> seg(dof);
    Eigen::Index slow = 0;
    Eigen::Index i = 0;
    try {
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
    } catch (const Infeasible& e) {
      return {k, i, e.what()};
    }
    out[k] = std::move(seg);
  }
  return {};
}

}  // namespace

PiecewisePolynomial multipoint_trapezoidal(const Eigen::MatrixXd& q, const Eigen::VectorXd& amax,
                                           const Eigen::VectorXd& vmax, const Eigen::VectorXd& v0,
                                           const Eigen::VectorXd& vn, bool heuristic, double t0) {
  const Eigen::Index n = q.rows(), dof = q.cols();
  if (n < 2) throw InvalidInput(str("q has ", n, " waypoints; at least 2 are needed"));
  if (dof < 1) throw InvalidInput("q has no axes");
  if (!std::isfinite(t0)) throw InvalidInput(str("t0=", t0, " is not finite"));
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index i = 0; i < dof; ++i)
      if (!std::isfinite(q(k, i))) throw InvalidInput(str("q[", k, ", ", i, "]=", q(k, i), " is not finite"));
  auto check = [dof](const Eigen::VectorXd& v, const char* name, bool positive) {
    if (v.size() != dof) throw InvalidInput(str(name, " has ", v.size(), " entries but q has ", dof, " axes"));
    for (Eigen::Index i = 0; i < dof; ++i) {
      if (!std::isfinite(v[i])) throw InvalidInput(str(name, "[", i, "]=", v[i], " is not finite"));
      if (positive && !(v[i] > 0.0)) throw InvalidInput(str(name, "[", i, "]=", v[i], " must be positive"));
    }
  };
  check(amax, "amax", true);
  check(vmax, "vmax", true);
  check(v0, "v0", false);
  check(vn, "vn", false);

  // Waypoint velocities: imposed at the ends; inside, the heuristic keeps vmax where the
  // motion goes on in the same direction and stops where it reverses (or stays).
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(n, dof);
  V.row(0) = v0.transpose();
  V.row(n - 1) = vn.transpose();
  if (heuristic)
    for (Eigen::Index k = 1; k + 1 < n; ++k)
      for (Eigen::Index i = 0; i < dof; ++i) {
        const double s_in = sgn(q(k, i) - q(k - 1, i)), s_out = sgn(q(k + 1, i) - q(k, i));
        V(k, i) = s_in == s_out ? s_in * vmax[i] : 0.0;
      }

  std::vector<std::vector<TrapezoidProfile>> segs(n - 1);
  // Lowering the velocities at waypoints k and k + 1 changes segments k - 1 to k + 1 only:
  // the segments before k - 1 keep their plans, so planning resumes there (linear time).
  Eigen::Index first = 0;
  for (;;) {
    const Failure f = plan_from(first, q, amax, vmax, V, segs);
    if (f.segment < 0) break;
    first = std::max<Eigen::Index>(0, f.segment - 1);
    // Lower the heuristic velocities at the failing segment's inner waypoints.
    bool lowered = false;
    for (Eigen::Index k : {f.segment, f.segment + 1}) {
      if (k == 0 || k == n - 1 || V(k, f.axis) == 0.0) continue;
      V(k, f.axis) = std::abs(V(k, f.axis)) < 1e-3 * vmax[f.axis] ? 0.0 : 0.5 * V(k, f.axis);  // at most ~11 halvings
      lowered = true;
    }
    if (!lowered)
      throw Infeasible(str("segment ", f.segment, " (waypoint ", f.segment, " to ", f.segment + 1, ")",
                           dof > 1 ? str(", axis ", f.axis) : std::string(), ": ", f.what));
  }

  std::vector<PiecewisePolynomial> axes;
  axes.reserve(dof);
  std::vector<TrapezoidProfile> axis_segs(n - 1);
  for (Eigen::Index i = 0; i < dof; ++i) {
    for (Eigen::Index k = 0; k + 1 < n; ++k) axis_segs[k] = segs[k][i];
    axes.push_back(to_trajectory(axis_segs, t0));
  }
  return PiecewisePolynomial::stack(axes);
}

}  // namespace rvc::traj
