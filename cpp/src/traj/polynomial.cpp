// Polynomials with boundary conditions on position and its first (order-1)/2 derivatives.
//
// Written in normalised time s = (t - t0) / T, the lower half of the coefficients follows
// from the start conditions (b_r = q^(r)(t0) T^r / r!); the upper half solves the small
// system of the end conditions sum_j b_j j!/(j-r)! = q^(r)(t1) T^r, r < (order+1)/2.
// Finally c_j = b_j / T^j (B&M section 2.1.1 for order 3, 2.1.2 and 2.1.3 for 5 and 7).
#include "rvc/traj/polynomial.hpp"

#include <Eigen/LU>
#include <cmath>

#include "rvc/error.hpp"

namespace rvc::traj {
namespace {

constexpr const char* kDerivName[] = {"q", "v", "a", "j"};

// j! / (j - r)!
double falling(int j, int r) {
  double f = 1.0;
  for (int m = 0; m < r; ++m) f *= (j - m);
  return f;
}

Eigen::VectorXd derivative_or_zero(const Eigen::VectorXd& v, Eigen::Index dof, const char* name, const char* end) {
  if (v.size() == 0) return Eigen::VectorXd::Zero(dof);
  if (v.size() != dof) throw InvalidInput(str(name, end, " has ", v.size(), " entries but q0 has ", dof));
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) throw InvalidInput(str(name, end, "[", i, "]=", v[i], " is not finite"));
  return v;
}

}  // namespace

PiecewisePolynomial polynomial(const PolynomialEnd& start, const PolynomialEnd& end, double t0, double t1, int order) {
  if (order != 3 && order != 5 && order != 7) throw InvalidInput(str("order=", order, " must be 3, 5 or 7"));
  if (!std::isfinite(t0)) throw InvalidInput(str("t0=", t0, " is not finite"));
  if (!std::isfinite(t1)) throw InvalidInput(str("t1=", t1, " is not finite"));
  if (!(t1 > t0)) throw InvalidInput(str("t1=", t1, " must be greater than t0=", t0));
  const Eigen::Index dof = start.q.size();
  if (dof < 1) throw InvalidInput("q0 is empty");
  if (end.q.size() != dof) throw InvalidInput(str("q1 has ", end.q.size(), " entries but q0 has ", dof));

  const int m = (order + 1) / 2;  // conditions per end
  const Eigen::VectorXd* s_raw[4] = {&start.q, &start.v, &start.a, &start.j};
  const Eigen::VectorXd* e_raw[4] = {&end.q, &end.v, &end.a, &end.j};
  Eigen::VectorXd s[4], e[4];
  for (int r = 0; r < 4; ++r) {
    s[r] = derivative_or_zero(*s_raw[r], dof, kDerivName[r], "0");
    e[r] = derivative_or_zero(*e_raw[r], dof, kDerivName[r], "1");
    if (r >= m)
      for (Eigen::Index i = 0; i < dof; ++i)
        if (s[r][i] != 0.0 || e[r][i] != 0.0)
          throw InvalidInput(str("order=", order, " imposes derivatives up to ", m - 1, "; ", kDerivName[r],
                                 s[r][i] != 0.0 ? "0" : "1", "[", i, "]=", s[r][i] != 0.0 ? s[r][i] : e[r][i],
                                 " needs order ", 2 * r + 1));
  }

  const double T = t1 - t0;
  Eigen::MatrixXd M(m, m);
  for (int r = 0; r < m; ++r)
    for (int i = 0; i < m; ++i) M(r, i) = falling(m + i, r);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);

  std::vector<double> coeffs(static_cast<std::size_t>(dof) * (order + 1));
  Eigen::VectorXd b(order + 1), rhs(m);
  for (Eigen::Index ax = 0; ax < dof; ++ax) {
    double fact = 1.0, Tr = 1.0;
    for (int r = 0; r < m; ++r) {
      if (r > 0) fact *= r, Tr *= T;
      b[r] = s[r][ax] * Tr / fact;
    }
    Tr = 1.0;
    for (int r = 0; r < m; ++r) {
      if (r > 0) Tr *= T;
      double known = 0.0;
      for (int j = r; j < m; ++j) known += b[j] * falling(j, r);
      rhs[r] = e[r][ax] * Tr - known;
    }
    b.tail(m) = lu.solve(rhs);
    double Tj = 1.0;
    for (int j = 0; j <= order; ++j) {
      coeffs[static_cast<std::size_t>(ax) * (order + 1) + j] = b[j] / Tj;
      Tj *= T;
    }
  }
  return PiecewisePolynomial({t0, t1}, static_cast<int>(dof), order, std::move(coeffs));
}

}  // namespace rvc::traj
