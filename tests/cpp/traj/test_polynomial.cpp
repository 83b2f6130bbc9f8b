#include <gtest/gtest.h>

#include <cmath>

#include "rvc/error.hpp"
#include "rvc/traj/polynomial.hpp"

using namespace rvc::traj;

namespace {
Eigen::VectorXd vec(double x) { return Eigen::VectorXd::Constant(1, x); }
}  // namespace

TEST(Polynomial, MeetsBoundaryConditionsOfEveryOrder) {
  for (int order : {3, 5, 7}) {
    PolynomialEnd s{vec(2.0), vec(1.0), vec(order >= 5 ? 2.0 : 0.0), vec(order == 7 ? 2.0 : 0.0)};
    PolynomialEnd e{vec(1.0), vec(-0.5), vec(order >= 5 ? 2.0 : 0.0), vec(order == 7 ? -1.0 : 0.0)};
    const auto p = polynomial(s, e, 1.0, 2.0, order);
    const int m = (order + 1) / 2;
    const Eigen::VectorXd* sv[] = {&s.q, &s.v, &s.a, &s.j};
    const Eigen::VectorXd* ev[] = {&e.q, &e.v, &e.a, &e.j};
    for (int r = 0; r < m; ++r) {
      EXPECT_NEAR(p(1.0, r)[0], (*sv[r])[0], 1e-12) << "order " << order << " r " << r;
      EXPECT_NEAR(p(2.0, r)[0], (*ev[r])[0], 1e-12) << "order " << order << " r " << r;
    }
  }
}

TEST(Polynomial, CubicMatchesClosedForm) {
  // B&M (2.2): a2 = (3h - (2 v0 + v1) T) / T^2, a3 = (-2h + (v0 + v1) T) / T^3.
  const double q0 = 0.5, q1 = 3.0, v0 = 0.7, v1 = -0.2, T = 2.5, h = q1 - q0;
  const auto p = polynomial({vec(q0), vec(v0), {}, {}}, {vec(q1), vec(v1), {}, {}}, 0.0, T, 3);
  EXPECT_NEAR(p.coefficient(0, 0, 2), (3 * h - (2 * v0 + v1) * T) / (T * T), 1e-13);
  EXPECT_NEAR(p.coefficient(0, 0, 3), (-2 * h + (v0 + v1) * T) / (T * T * T), 1e-13);
}

TEST(Polynomial, RejectsBadInput) {
  const PolynomialEnd a{vec(0.0), {}, {}, {}}, b{vec(1.0), {}, {}, {}};
  EXPECT_THROW(polynomial(a, b, 0.0, 1.0, 4), rvc::InvalidInput);
  EXPECT_THROW(polynomial(a, b, 1.0, 1.0, 5), rvc::InvalidInput);
  EXPECT_THROW(polynomial(a, {vec(NAN), {}, {}, {}}, 0.0, 1.0, 5), rvc::InvalidInput);
  EXPECT_THROW(polynomial({vec(0.0), {}, vec(1.0), {}}, b, 0.0, 1.0, 3), rvc::InvalidInput);
  EXPECT_THROW(polynomial(a, {Eigen::VectorXd::Zero(2), {}, {}, {}}, 0.0, 1.0, 5), rvc::InvalidInput);
}
