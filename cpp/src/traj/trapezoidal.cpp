// From trapezoidal profiles to PiecewisePolynomial, and synchronised multi-axis requests.
#include <algorithm>
#include <cmath>
#include <limits>

#include "phases.hpp"
#include "rvc/error.hpp"
#include "rvc/traj/trapezoidal.hpp"

namespace rvc::traj {
namespace {

// The three phases of a profile that starts at time `ts`, in the real frame: acceleration
// and cruise from their start state, deceleration from the end state (q1, v1). Returns the
// profile's largest speed.
double append_phases(const TrapezoidProfile& pr, double ts, std::vector<detail::Phase>& out) {
  const double s = pr.sigma;
  const double p1 = pr.v0 * pr.ta + 0.5 * pr.a_acc * pr.ta * pr.ta;  // planning frame
  const double b1 = ts + pr.ta, b2 = ts + pr.T - pr.td, b3 = ts + pr.T;
  out.push_back({ts, b1, pr.q0, s * pr.v0, s * pr.a_acc, 0.0, false});
  out.push_back({b1, b2, pr.q0 + s * p1, s * pr.vc, 0.0, 0.0, false});
  out.push_back({b2, b3, pr.q1, s * pr.v1, s * pr.a_dec, 0.0, true});
  return std::max({std::abs(pr.v0), std::abs(pr.vc), std::abs(pr.v1)});
}

}  // namespace

PiecewisePolynomial to_trajectory(const std::vector<TrapezoidProfile>& segments, double t0) {
  return detail::profiles_to_trajectory(segments, t0, 2, append_phases,
                                        "lower amax or vmax, or lengthen tc or the duration");
}

PiecewisePolynomial trapezoidal(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const TrapezoidalRequest& r,
                                double t0) {
  const Eigen::Index dof = q0.size();
  if (dof < 1) throw InvalidInput("q0 is empty");
  auto check_size = [dof](const Eigen::VectorXd& v, const char* name) {
    if (v.size() != 0 && v.size() != dof) throw InvalidInput(str(name, " has ", v.size(), " entries but q0 has ", dof));
  };
  check_size(q1, "q1");
  if (q1.size() == 0) throw InvalidInput("q1 is empty");
  check_size(r.v0, "v0");
  check_size(r.v1, "v1");
  if (r.amax) check_size(*r.amax, "amax");
  if (r.vmax) check_size(*r.vmax, "vmax");

  auto spec_for = [&](Eigen::Index i) {
    TrapezoidSpec s;
    s.duration = r.duration;
    s.tc = r.tc;
    if (r.amax) s.amax = (*r.amax)[i];
    if (r.vmax) s.vmax = (*r.vmax)[i];
    s.v0 = r.v0.size() ? r.v0[i] : 0.0;
    s.v1 = r.v1.size() ? r.v1[i] : 0.0;
    return s;
  };
  auto with_axis = [dof](Eigen::Index i, const Infeasible& e) {
    return dof == 1 ? Infeasible(e.what()) : Infeasible(str("axis ", i, ": ", e.what()));
  };

  std::vector<TrapezoidProfile> prof(dof);
  for (Eigen::Index i = 0; i < dof; ++i) {
    try {
      prof[i] = plan_trapezoid(q0[i], q1[i], spec_for(i));
    } catch (const Infeasible& e) {
      throw with_axis(i, e);
    }
  }
  if (!r.duration && dof > 1) {
    // (amax, vmax): every axis takes the duration of the slowest one.
    Eigen::Index slow = 0;
    for (Eigen::Index i = 1; i < dof; ++i)
      if (prof[i].T > prof[slow].T) slow = i;
    const double T = prof[slow].T;
    for (Eigen::Index i = 0; i < dof; ++i) {
      if (i == slow || prof[i].T == T) continue;
      TrapezoidSpec s = spec_for(i);
      s.duration = T;
      s.vmax.reset();
      try {
        prof[i] = plan_trapezoid(q0[i], q1[i], s);
      } catch (const Infeasible& e) {
        throw Infeasible(str("axis ", i, ": synchronised to the duration T=", T, " of axis ", slow, ": ", e.what()));
      }
      if (std::abs(prof[i].vc) > (*r.vmax)[i] * (1.0 + 1e-12))
        throw Infeasible(str("axis ", i, ": synchronised to the duration T=", T, " of axis ", slow,
                             ", its cruise velocity |vc|=", std::abs(prof[i].vc), " exceeds vmax=", (*r.vmax)[i]));
    }
  }
  std::vector<PiecewisePolynomial> axes;
  axes.reserve(dof);
  for (Eigen::Index i = 0; i < dof; ++i) {
    try {
      axes.push_back(to_trajectory({prof[i]}, t0));
    } catch (const InvalidInput& e) {
      throw dof == 1 ? InvalidInput(e.what()) : InvalidInput(str("axis ", i, ": ", e.what()));
    }
  }
  return PiecewisePolynomial::stack(axes);
}

}  // namespace rvc::traj
