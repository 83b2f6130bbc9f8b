// Interpolating cubic splines: given, heuristic or computed waypoint velocities, and the
// acceleration formulations (clamped, natural / given end accelerations, periodic, and
// velocities with accelerations via two free points).
//
// Notation: n waypoints, segment lengths T_k = t_{k+1} - t_k. On a segment with end
// values q_k, q_{k+1}, velocities v_k, v_{k+1} and accelerations w_k, w_{k+1}:
//   acceleration continuity at knot k in the velocities (report 1.3.2, B&M (4.24)):
//     T_k v_{k-1} + 2 (T_{k-1} + T_k) v_k + T_{k-1} v_{k+1}
//       = 3 [T_{k-1} (q_{k+1} - q_k) / T_k + T_k (q_k - q_{k-1}) / T_{k-1}]
//   velocity continuity at knot k in the accelerations (report 1.4.1, B&M (4.32)):
//     T_{k-1} w_{k-1} + 2 (T_{k-1} + T_k) w_k + T_k w_{k+1}
//       = 6 [(q_{k+1} - q_k) / T_k - (q_k - q_{k-1}) / T_{k-1}]
//   with end rows 2 T_0 w_0 + T_0 w_1 = 6 [(q_1 - q_0) / T_0 - v_0] and
//   T_{n-2} w_{n-2} + 2 T_{n-2} w_{n-1} = 6 [v_n - (q_{n-1} - q_{n-2}) / T_{n-2}].
#include <cmath>
#include <memory>

#include "rvc/error.hpp"
#include "rvc/traj/linear_solvers.hpp"
#include "spline_support.hpp"

namespace rvc::traj {

using detail::check_axis_vector;
using detail::check_waypoints;
using detail::from_accelerations;
using detail::from_velocities;

namespace {

double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

// Validated waypoints and end velocities: the (n, dof) velocity matrix with its end rows set.
RowMatrix end_velocities(Times t, Points q, AxisValues v0, AxisValues vn) {
  check_waypoints(t, q);
  check_axis_vector(v0, q.cols(), "v0");
  check_axis_vector(vn, q.cols(), "vn");
  RowMatrix v(t.size(), q.cols());
  v.row(0) = v0.transpose();
  v.row(t.size() - 1) = vn.transpose();
  return v;
}

// Velocity-continuity rows for knots 1..n-2 (and the clamped end rows when `clamped`):
// returns w (n, dof). Knowns w_0 = a0, w_{n-1} = an are used when !clamped.
RowMatrix solve_accelerations(Times t, Points q, bool clamped, AxisValues e0, AxisValues e1) {
  const Eigen::Index n = t.size(), dof = q.cols();
  RowMatrix w(n, dof);
  const Eigen::Index first = clamped ? 0 : 1, last = clamped ? n - 1 : n - 2;
  if (!clamped) {
    w.row(0) = e0.transpose();
    w.row(n - 1) = e1.transpose();
  }
  if (last < first) return w;
  const std::size_t m = static_cast<std::size_t>(last - first + 1);
  std::vector<double> sub(m, 0.0), diag(m), sup(m, 0.0);
  RowMatrix rhs(static_cast<Eigen::Index>(m), dof);
  for (Eigen::Index k = first; k <= last; ++k) {
    const std::size_t r = static_cast<std::size_t>(k - first);
    const double Tl = k > 0 ? t[k] - t[k - 1] : 0.0, Tr = k + 1 < n ? t[k + 1] - t[k] : 0.0;
    sub[r] = Tl;
    sup[r] = Tr;
    diag[r] = 2.0 * (Tl + Tr);
    for (Eigen::Index a = 0; a < dof; ++a) {
      const double sr = k + 1 < n ? (q(k + 1, a) - q(k, a)) / Tr : e1[a];  // end rows: v0, vn
      const double sl = k > 0 ? (q(k, a) - q(k - 1, a)) / Tl : e0[a];
      double b = 6.0 * (sr - sl);
      if (!clamped && k == first) b -= Tl * e0[a];
      if (!clamped && k == last) b -= Tr * e1[a];
      rhs(static_cast<Eigen::Index>(r), a) = b;
    }
  }
  thomas(sub.data(), diag.data(), sup.data(), rhs.data(), m, static_cast<std::size_t>(dof));
  w.middleRows(first, static_cast<Eigen::Index>(m)) = rhs;
  return w;
}

}  // namespace

PiecewisePolynomial cubic_hermite(Times t, Points q, Points v) {
  check_waypoints(t, q);
  if (v.rows() != q.rows() || v.cols() != q.cols())
    throw InvalidInput(
        str("velocities has shape (", v.rows(), ", ", v.cols(), ") but q has (", q.rows(), ", ", q.cols(), ")"));
  for (Eigen::Index k = 0; k < v.rows(); ++k)
    for (Eigen::Index a = 0; a < v.cols(); ++a)
      if (!std::isfinite(v(k, a))) throw InvalidInput(str("velocities[", k, "]=", v(k, a), " is not finite"));
  return from_velocities(t, q, v);
}

RowMatrix heuristic_velocities(Times t, Points q, AxisValues v0, AxisValues vn) {
  RowMatrix v = end_velocities(t, q, v0, vn);
  const Eigen::Index n = t.size(), dof = q.cols();
  for (Eigen::Index k = 1; k + 1 < n; ++k)
    for (Eigen::Index a = 0; a < dof; ++a) {
      const double dl = (q(k, a) - q(k - 1, a)) / (t[k] - t[k - 1]);
      const double dr = (q(k + 1, a) - q(k, a)) / (t[k + 1] - t[k]);
      v(k, a) = sgn(dl) == sgn(dr) ? 0.5 * (dl + dr) : 0.0;
    }
  return v;
}

PiecewisePolynomial cubic_spline_velocities(Times t, Points q, AxisValues v0, AxisValues vn) {
  RowMatrix v = end_velocities(t, q, v0, vn);
  const Eigen::Index n = t.size(), dof = q.cols();
  const std::size_t m = static_cast<std::size_t>(n - 2);  // unknowns v_1 .. v_{n-2}
  if (m > 0) {
    const std::unique_ptr<double[]> band(new double[3 * m]);  // every entry is written below
    double *sub = band.get(), *diag = sub + m, *sup = diag + m;
    RowMatrix rhs(static_cast<Eigen::Index>(m), dof);
    double Tl = t[1] - t[0];
    for (Eigen::Index k = 1; k + 1 < n; ++k) {
      const std::size_t r = static_cast<std::size_t>(k - 1);
      const double Tr = t[k + 1] - t[k];
      sub[r] = Tr;
      diag[r] = 2.0 * (Tl + Tr);
      sup[r] = Tl;
      const double fl = 3.0 * Tl / Tr, fr = 3.0 * Tr / Tl;
      for (Eigen::Index a = 0; a < dof; ++a)
        rhs(static_cast<Eigen::Index>(r), a) = fl * (q(k + 1, a) - q(k, a)) + fr * (q(k, a) - q(k - 1, a));
      Tl = Tr;
    }
    for (Eigen::Index a = 0; a < dof; ++a) {
      rhs(0, a) -= sub[0] * v0[a];
      rhs(static_cast<Eigen::Index>(m) - 1, a) -= sup[m - 1] * vn[a];
    }
    thomas(sub, diag, sup, rhs.data(), m, static_cast<std::size_t>(dof));
    v.middleRows(1, static_cast<Eigen::Index>(m)) = rhs;
  }
  return from_velocities(t, q, v);
}

PiecewisePolynomial cubic_spline_accelerations(Times t, Points q, AxisValues v0, AxisValues vn) {
  check_waypoints(t, q);
  check_axis_vector(v0, q.cols(), "v0");
  check_axis_vector(vn, q.cols(), "vn");
  return from_accelerations(t, q, solve_accelerations(t, q, true, v0, vn));
}

PiecewisePolynomial cubic_spline_end_accelerations(Times t, Points q, AxisValues a0, AxisValues an) {
  check_waypoints(t, q);
  check_axis_vector(a0, q.cols(), "a0");
  check_axis_vector(an, q.cols(), "an");
  return from_accelerations(t, q, solve_accelerations(t, q, false, a0, an));
}

PiecewisePolynomial cubic_spline_periodic(Times t, Points q) {
  check_waypoints(t, q);
  const Eigen::Index n = t.size(), dof = q.cols(), m = n - 1;  // unknowns w_0 .. w_{n-2}
  for (Eigen::Index a = 0; a < dof; ++a) {
    const double scale = std::max(1.0, std::abs(q(0, a)));
    if (std::abs(q(n - 1, a) - q(0, a)) > 1e-12 * scale)
      throw InvalidInput(str("periodic spline: q[", n - 1, "]=", q(n - 1, a), " must equal q[0]=", q(0, a),
                             dof > 1 ? str(" (axis ", a, ")") : std::string()));
  }
  RowMatrix w = RowMatrix::Zero(n, dof);
  if (m >= 2) {
    auto T = [&](Eigen::Index k) { return t[(k + m) % m + 1] - t[(k + m) % m]; };
    auto Q = [&](Eigen::Index k, Eigen::Index a) { return q((k + m) % m, a); };
    std::vector<double> sub(m), diag(m), sup(m);
    RowMatrix rhs(m, dof);
    for (Eigen::Index k = 0; k < m; ++k) {
      sub[k] = T(k - 1);
      sup[k] = T(k);
      diag[k] = 2.0 * (T(k - 1) + T(k));
      for (Eigen::Index a = 0; a < dof; ++a)
        rhs(k, a) = 6.0 * ((Q(k + 1, a) - Q(k, a)) / T(k) - (Q(k, a) - Q(k - 1, a)) / T(k - 1));
    }
    if (m == 2) {  // both neighbours are the same unknown: a 2x2 system
      const double a00 = diag[0], a01 = sub[0] + sup[0], a10 = sub[1] + sup[1], a11 = diag[1];
      const double det = a00 * a11 - a01 * a10;
      for (Eigen::Index a = 0; a < dof; ++a) {
        const double r0 = rhs(0, a), r1 = rhs(1, a);
        rhs(0, a) = (a11 * r0 - a01 * r1) / det;
        rhs(1, a) = (a00 * r1 - a10 * r0) / det;
      }
    } else {
      cyclic_thomas(sub.data(), diag.data(), sup.data(), rhs.data(), static_cast<std::size_t>(m),
                    static_cast<std::size_t>(dof));
    }
    w.topRows(m) = rhs;
    w.row(n - 1) = w.row(0);
  }
  RowMatrix qp = q;
  qp.row(n - 1) = qp.row(0);  // exactly periodic
  return from_accelerations(t, qp, w);
}

PiecewisePolynomial cubic_spline_velocities_accelerations(Times t, Points q, AxisValues v0, AxisValues vn,
                                                          AxisValues a0, AxisValues an) {
  check_waypoints(t, q);
  const Eigen::Index n = t.size(), dof = q.cols();
  check_axis_vector(v0, dof, "v0");
  check_axis_vector(vn, dof, "vn");
  check_axis_vector(a0, dof, "a0");
  check_axis_vector(an, dof, "an");
  // Extended knots tau_0..tau_{N-1}, N = n + 2, with free points at tau_1 and tau_{N-2}.
  const Eigen::Index N = n + 2;
  Eigen::VectorXd tau(N);
  tau[0] = t[0];
  tau.segment(2, n - 2) = t.segment(1, n - 2);
  tau[N - 1] = t[n - 1];
  if (n == 2) {
    tau[1] = t[0] + (t[1] - t[0]) / 3.0;
    tau[2] = t[0] + 2.0 * (t[1] - t[0]) / 3.0;
  } else {
    tau[1] = 0.5 * (t[0] + t[1]);
    tau[N - 2] = 0.5 * (t[n - 2] + t[n - 1]);
  }
  RowMatrix s(N, dof);
  s.row(0) = q.row(0);
  s.middleRows(2, n - 2) = q.middleRows(1, n - 2);
  s.row(N - 1) = q.row(n - 1);
  // Free points from the end rows: s_1 = alpha + beta w_1, s_{N-2} = alpha' + beta' w_{N-2}.
  const double h0 = tau[1] - tau[0], hl = tau[N - 1] - tau[N - 2];
  const double beta0 = h0 * h0 / 6.0, beta1 = hl * hl / 6.0;
  RowMatrix alpha(2, dof);
  for (Eigen::Index a = 0; a < dof; ++a) {
    alpha(0, a) = q(0, a) + h0 * v0[a] + h0 * h0 * a0[a] / 3.0;
    alpha(1, a) = q(n - 1, a) - hl * vn[a] + hl * hl * an[a] / 3.0;
  }
  // Rows 1..N-2 in the unknowns w_1..w_{N-2}; a free s_i moves 6 C_ji beta_i to the left.
  const std::size_t m = static_cast<std::size_t>(N - 2);
  std::vector<double> sub(m, 0.0), diag(m, 0.0), sup(m, 0.0);
  RowMatrix rhs = RowMatrix::Zero(static_cast<Eigen::Index>(m), dof);
  for (Eigen::Index j = 1; j <= N - 2; ++j) {
    const std::size_t r = static_cast<std::size_t>(j - 1);
    const double hlft = tau[j] - tau[j - 1], hrgt = tau[j + 1] - tau[j];
    const double A[3] = {hlft, 2.0 * (hlft + hrgt), hrgt};
    const double C[3] = {1.0 / hlft, -(1.0 / hlft + 1.0 / hrgt), 1.0 / hrgt};
    double lhs[3] = {A[0], A[1], A[2]};
    for (int d = 0; d < 3; ++d) {
      const Eigen::Index i = j - 1 + d;
      const bool free0 = i == 1, free1 = i == N - 2;
      if (free0 || free1) {
        lhs[d] -= 6.0 * C[d] * (free0 ? beta0 : beta1);
        for (Eigen::Index a = 0; a < dof; ++a) rhs(r, a) += 6.0 * C[d] * alpha(free0 ? 0 : 1, a);
      } else {
        for (Eigen::Index a = 0; a < dof; ++a) rhs(r, a) += 6.0 * C[d] * s(i, a);
      }
      if (i == 0 || i == N - 1) {  // known end accelerations
        for (Eigen::Index a = 0; a < dof; ++a) rhs(r, a) -= lhs[d] * (i == 0 ? a0[a] : an[a]);
        lhs[d] = 0.0;
      }
    }
    sub[r] = lhs[0];
    diag[r] = lhs[1];
    sup[r] = lhs[2];
  }
  thomas(sub.data(), diag.data(), sup.data(), rhs.data(), m, static_cast<std::size_t>(dof));
  RowMatrix w(N, dof);
  w.row(0) = a0.transpose();
  w.row(N - 1) = an.transpose();
  w.middleRows(1, static_cast<Eigen::Index>(m)) = rhs;
  for (Eigen::Index a = 0; a < dof; ++a) {
    s(1, a) = alpha(0, a) + beta0 * w(1, a);
    s(N - 2, a) = alpha(1, a) + beta1 * w(N - 2, a);
  }
  return from_accelerations(tau, s, w);
}

}  // namespace rvc::traj
