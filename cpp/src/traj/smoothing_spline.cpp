// Smoothing cubic spline (B&M section 4.4.5) with imposed end velocities.
//
// With node values s_k and node accelerations w_k, the spline's velocity continuity and
// end velocities read A w = 6 (C s + g) (see cubic_spline.cpp), C symmetric tridiagonal,
// g = (-v0, 0, ..., 0, vn), and integral s''^2 = w^T A w / 6. Minimising
//   mu (q - s)^T W (q - s) + (1 - mu) w^T A w / 6
// subject to that constraint gives the stationarity rows mu W (s - q) + (1 - mu) C w = 0.
// Both sets of rows are banded when the unknowns are interleaved (s_0, w_0, s_1, w_1, ...):
// three sub- and super-diagonals, solved by band LU with partial pivoting in O(n). An
// infinite weight replaces its row by s_k = q_k; a zero weight leaves (C w)_k = 0.
#include <cmath>
#include <limits>

#include "rvc/error.hpp"
#include "rvc/traj/linear_solvers.hpp"
#include "spline_support.hpp"

namespace rvc::traj {

PiecewisePolynomial smoothing_spline(Times t, Points q, double mu, AxisValues w, AxisValues v0, AxisValues vn) {
  detail::check_waypoints(t, q);
  const Eigen::Index n = t.size(), dof = q.cols();
  detail::check_axis_vector(v0, dof, "v0");
  detail::check_axis_vector(vn, dof, "vn");
  if (!(mu > 0.0 && mu <= 1.0)) throw InvalidInput(str("mu=", mu, " must be in (0, 1]"));
  if (w.size() != n) throw InvalidInput(str("weights has ", w.size(), " entries but t has ", n));
  bool any_positive = false;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!(w[k] >= 0.0)) throw InvalidInput(str("weights[", k, "]=", w[k], " must be >= 0"));
    if (w[k] == 0.0 && mu == 1.0)
      throw InvalidInput(str("weights[", k, "]=0 with mu=1 leaves s(t[", k, "]) undetermined"));
    any_positive |= w[k] > 0.0;
  }
  if (!any_positive) throw InvalidInput("weights are all zero: at least one must be positive");

  const auto S = [](Eigen::Index k) { return static_cast<std::size_t>(2 * k); };
  const auto Wi = [](Eigen::Index k) { return static_cast<std::size_t>(2 * k + 1); };
  BandMatrix M(static_cast<std::size_t>(2 * n), 3, 3);
  RowMatrix rhs = RowMatrix::Zero(2 * n, dof);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double Tl = k > 0 ? t[k] - t[k - 1] : 0.0, Tr = k + 1 < n ? t[k + 1] - t[k] : 0.0;
    // Row k of C (columns k-1, k, k+1) and of A.
    const double Cl = k > 0 ? 1.0 / Tl : 0.0, Cr = k + 1 < n ? 1.0 / Tr : 0.0, Cc = -(Cl + Cr);
    const double Al = Tl, Ac = 2.0 * (Tl + Tr), Ar = Tr;
    // Stationarity in s_k.
    if (std::isinf(w[k])) {
      M(S(k), S(k)) = 1.0;
      rhs.row(2 * k) = q.row(k);
    } else {
      M(S(k), S(k)) = mu * w[k];
      if (k > 0) M(S(k), Wi(k - 1)) = (1.0 - mu) * Cl;
      M(S(k), Wi(k)) = (1.0 - mu) * Cc;
      if (k + 1 < n) M(S(k), Wi(k + 1)) = (1.0 - mu) * Cr;
      rhs.row(2 * k) = mu * w[k] * q.row(k);
    }
    // Velocity continuity (or the end velocity) at knot k: 6 C s - A w = -6 g.
    if (k > 0) {
      M(Wi(k), S(k - 1)) = 6.0 * Cl;
      M(Wi(k), Wi(k - 1)) = -Al;
    }
    M(Wi(k), S(k)) = 6.0 * Cc;
    M(Wi(k), Wi(k)) = -Ac;
    if (k + 1 < n) {
      M(Wi(k), S(k + 1)) = 6.0 * Cr;
      M(Wi(k), Wi(k + 1)) = -Ar;
    }
    if (k == 0) rhs.row(2 * k + 1) = 6.0 * v0.transpose();
    if (k == n - 1) rhs.row(2 * k + 1) = -6.0 * vn.transpose();
  }
  M.solve(rhs.data(), static_cast<std::size_t>(dof));
  RowMatrix s(n, dof), acc(n, dof);
  for (Eigen::Index k = 0; k < n; ++k) {
    s.row(k) = rhs.row(2 * k);
    acc.row(k) = rhs.row(2 * k + 1);
  }
  return detail::from_accelerations(t, s, acc);
}

}  // namespace rvc::traj
