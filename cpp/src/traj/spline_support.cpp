#include "spline_support.hpp"

#include <algorithm>
#include <cmath>

#include "../clones.hpp"
#include "rvc/error.hpp"

namespace rvc::traj::detail {

void check_waypoints(Times t, Points q) {
  const Eigen::Index n = t.size();
  if (n < 2) throw InvalidInput(str("t has ", n, " entries; at least 2 waypoints are needed"));
  if (q.rows() != n) throw InvalidInput(str("q has ", q.rows(), " waypoints but t has ", n));
  if (q.cols() < 1) throw InvalidInput("q has no axes");
  // One branch-free pass; the offending entry is searched for only when something is wrong.
  bool ok = std::isfinite(t[0]);
  for (Eigen::Index k = 1; k < n; ++k) ok &= (t[k] > t[k - 1]) & (t[k] - t[k] == 0.0);
  const double* qd = q.data();
  const Eigen::Index nq = q.size();
  for (Eigen::Index i = 0; i < nq; ++i) ok &= (qd[i] - qd[i] == 0.0);
  const double tmax = PiecewisePolynomial::kMaxTime;
  ok &= (std::abs(t[0]) <= tmax) & (std::abs(t[n - 1]) <= tmax);
  if (ok) return;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!std::isfinite(t[k])) throw InvalidInput(str("t[", k, "]=", t[k], " is not finite"));
    if (!(std::abs(t[k]) <= tmax))
      throw InvalidInput(str("t[", k, "]=", t[k], " is beyond the time range +-", tmax, " s of a trajectory"));
    if (k > 0 && !(t[k] > t[k - 1]))
      throw InvalidInput(str("t must be strictly increasing: t[", k, "]=", t[k], " <= t[", k - 1, "]=", t[k - 1]));
    for (Eigen::Index a = 0; a < q.cols(); ++a)
      if (!std::isfinite(q(k, a)))
        throw InvalidInput(q.cols() == 1 ? str("q[", k, "]=", q(k, a), " is not finite")
                                         : str("q[", k, ", ", a, "]=", q(k, a), " is not finite"));
  }
}

void check_axis_vector(AxisValues v, Eigen::Index dof, const char* name) {
  if (v.size() != dof) throw InvalidInput(str(name, " has ", v.size(), " entries but q has ", dof, " axes"));
  for (Eigen::Index a = 0; a < dof; ++a)
    if (!std::isfinite(v[a])) throw InvalidInput(str(name, "[", a, "]=", v[a], " is not finite"));
}

namespace {

// Spline coefficients come from validated finite input; they can only go wrong when the
// arithmetic overflows. overflow_flag() is 0 unless the piece's derivatives up to snap can
// overflow (the bound of PiecewisePolynomial's own check, times 0: NaN for inf or NaN).
inline double overflow_flag(const double* p, double L) {
  const double M = std::max(1.0, L);
  const double bound = std::abs(p[0]) + M * (std::abs(p[1]) + M * (std::abs(p[2]) + M * std::abs(p[3])));
  return bound * 81.0 * 0.0;  // 81 = degree^4 bounds the derivative factors
}

PiecewisePolynomial adopt(Times t, Eigen::Index dof, std::vector<double> c, double bad) {
  if (bad != 0.0)
    throw InvalidInput(
        "the spline overflows double precision: the waypoints are too large or the times too close together");
  return PiecewisePolynomial::unchecked(std::vector<double>(t.data(), t.data() + t.size()), static_cast<int>(dof), 3,
                                        std::move(c));
}

// One axis: independent iterations over contiguous arrays, which the compiler vectorises.
RVC_CLONES double hermite_pieces(const double* __restrict t, const double* __restrict s, const double* __restrict v,
                                 Eigen::Index n, double* __restrict p) {
  double bad = 0.0;
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double T = t[k + 1] - t[k], iT = 1.0 / T;
    const double d = (s[k + 1] - s[k]) * iT, v0 = v[k], v1 = v[k + 1];
    double* c = p + 4 * k;
    c[0] = s[k];
    c[1] = v0;
    c[2] = (3.0 * d - 2.0 * v0 - v1) * iT;
    c[3] = (-2.0 * d + v0 + v1) * iT * iT;
    bad += overflow_flag(c, T);
  }
  return bad;
}

}  // namespace

PiecewisePolynomial from_velocities(Times t, Points s, Points v) {
  const Eigen::Index n = t.size(), dof = s.cols();
  std::vector<double> c(static_cast<std::size_t>(n - 1) * dof * 4);
  double* p = c.data();
  if (dof == 1 && s.outerStride() == 1 && v.outerStride() == 1 && t.innerStride() == 1)
    return adopt(t, dof, std::move(c), hermite_pieces(t.data(), s.data(), v.data(), n, p));
  double bad = 0.0;
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double iT = 1.0 / (t[k + 1] - t[k]);
    for (Eigen::Index a = 0; a < dof; ++a, p += 4) {
      const double d = (s(k + 1, a) - s(k, a)) * iT, v0 = v(k, a), v1 = v(k + 1, a);
      p[0] = s(k, a);
      p[1] = v0;
      p[2] = (3.0 * d - 2.0 * v0 - v1) * iT;
      p[3] = (-2.0 * d + v0 + v1) * iT * iT;
      bad += overflow_flag(p, t[k + 1] - t[k]);
    }
  }
  return adopt(t, dof, std::move(c), bad);
}

PiecewisePolynomial from_accelerations(Times t, Points s, Points w) {
  const Eigen::Index n = t.size(), dof = s.cols();
  std::vector<double> c(static_cast<std::size_t>(n - 1) * dof * 4);
  double* p = c.data();
  double bad = 0.0;
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double T = t[k + 1] - t[k];
    for (Eigen::Index a = 0; a < dof; ++a, p += 4) {
      p[0] = s(k, a);
      p[1] = (s(k + 1, a) - s(k, a)) / T - T * (2.0 * w(k, a) + w(k + 1, a)) / 6.0;
      p[2] = 0.5 * w(k, a);
      p[3] = (w(k + 1, a) - w(k, a)) / (6.0 * T);
      bad += overflow_flag(p, T);
    }
  }
  return adopt(t, dof, std::move(c), bad);
}

}  // namespace rvc::traj::detail
