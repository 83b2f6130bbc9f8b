#include "spline_support.hpp"

#include <cmath>

#include "rvc/error.hpp"

namespace rvc::traj::detail {

void check_waypoints(const Eigen::VectorXd& t, const RowMatrix& q) {
  const Eigen::Index n = t.size();
  if (n < 2) throw InvalidInput(str("t has ", n, " entries; at least 2 waypoints are needed"));
  if (q.rows() != n) throw InvalidInput(str("q has ", q.rows(), " waypoints but t has ", n));
  if (q.cols() < 1) throw InvalidInput("q has no axes");
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!std::isfinite(t[k])) throw InvalidInput(str("t[", k, "]=", t[k], " is not finite"));
    if (k > 0 && !(t[k] > t[k - 1]))
      throw InvalidInput(str("t must be strictly increasing: t[", k, "]=", t[k], " <= t[", k - 1, "]=", t[k - 1]));
    for (Eigen::Index a = 0; a < q.cols(); ++a)
      if (!std::isfinite(q(k, a)))
        throw InvalidInput(q.cols() == 1 ? str("q[", k, "]=", q(k, a), " is not finite")
                                         : str("q[", k, ", ", a, "]=", q(k, a), " is not finite"));
  }
}

void check_axis_vector(const Eigen::VectorXd& v, Eigen::Index dof, const char* name) {
  if (v.size() != dof) throw InvalidInput(str(name, " has ", v.size(), " entries but q has ", dof, " axes"));
  for (Eigen::Index a = 0; a < dof; ++a)
    if (!std::isfinite(v[a])) throw InvalidInput(str(name, "[", a, "]=", v[a], " is not finite"));
}

PiecewisePolynomial from_velocities(const Eigen::VectorXd& t, const RowMatrix& s, const RowMatrix& v) {
  const Eigen::Index n = t.size(), dof = s.cols();
  std::vector<double> c(static_cast<std::size_t>(n - 1) * dof * 4);
  double* p = c.data();
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double T = t[k + 1] - t[k];
    for (Eigen::Index a = 0; a < dof; ++a, p += 4) {
      const double dq = s(k + 1, a) - s(k, a);
      p[0] = s(k, a);
      p[1] = v(k, a);
      p[2] = (3.0 * dq / T - 2.0 * v(k, a) - v(k + 1, a)) / T;
      p[3] = (-2.0 * dq / T + v(k, a) + v(k + 1, a)) / (T * T);
    }
  }
  return PiecewisePolynomial(std::vector<double>(t.data(), t.data() + n), static_cast<int>(dof), 3,
                             std::move(c));
}

PiecewisePolynomial from_accelerations(const Eigen::VectorXd& t, const RowMatrix& s, const RowMatrix& w) {
  const Eigen::Index n = t.size(), dof = s.cols();
  std::vector<double> c(static_cast<std::size_t>(n - 1) * dof * 4);
  double* p = c.data();
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double T = t[k + 1] - t[k];
    for (Eigen::Index a = 0; a < dof; ++a, p += 4) {
      p[0] = s(k, a);
      p[1] = (s(k + 1, a) - s(k, a)) / T - T * (2.0 * w(k, a) + w(k + 1, a)) / 6.0;
      p[2] = 0.5 * w(k, a);
      p[3] = (w(k + 1, a) - w(k, a)) / (6.0 * T);
    }
  }
  return PiecewisePolynomial(std::vector<double>(t.data(), t.data() + n), static_cast<int>(dof), 3,
                             std::move(c));
}

}  // namespace rvc::traj::detail
