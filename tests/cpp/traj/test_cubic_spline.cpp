#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rvc/error.hpp"
#include "rvc/traj/cubic_spline.hpp"

using namespace rvc::traj;

namespace {

Eigen::VectorXd vec(std::initializer_list<double> x) {
  Eigen::VectorXd v(x.size());
  int i = 0;
  for (double e : x) v[i++] = e;
  return v;
}
RowMatrix col(const Eigen::VectorXd& v) { return v; }
Eigen::VectorXd one(double x) { return Eigen::VectorXd::Constant(1, x); }

// Value and first two derivatives are continuous at every break.
void expect_c2(const PiecewisePolynomial& p) {
  for (int k = 1; k < p.pieces(); ++k) {
    const double b = p.breaks()[k], L = b - p.breaks()[k - 1];
    for (int a = 0; a < p.dof(); ++a) {
      double left[3] = {0, 0, 0};
      for (int j = 0; j <= p.degree(); ++j) {
        const double c = p.coefficient(k - 1, a, j);
        left[0] += c * std::pow(L, j);
        if (j >= 1) left[1] += j * c * std::pow(L, j - 1);
        if (j >= 2) left[2] += j * (j - 1) * c * std::pow(L, j - 2);
      }
      const double right[3] = {p.coefficient(k, a, 0), p.coefficient(k, a, 1), 2 * p.coefficient(k, a, 2)};
      for (int d = 0; d < 3; ++d) EXPECT_NEAR(left[d], right[d], 1e-9 * (1 + std::abs(right[d]))) << k << " " << d;
    }
  }
}

}  // namespace

TEST(CubicSpline, VelocityAndAccelerationFormulationsAgree) {
  const Eigen::VectorXd t = vec({0, 2, 4, 8, 10});
  const RowMatrix q = col(vec({10, 20, 0, 30, 40}));
  const auto a = cubic_spline_velocities(t, q, one(5.0), one(2.0));
  const auto b = cubic_spline_accelerations(t, q, one(5.0), one(2.0));
  expect_c2(a);
  for (double x = 0; x <= 10; x += 0.01)
    for (int d = 0; d <= 3; ++d) ASSERT_NEAR(a(x, d)[0], b(x, d)[0], 1e-9) << x;
  EXPECT_NEAR(a(0.0, 1)[0], 5.0, 1e-12);
  EXPECT_NEAR(a(10.0, 1)[0], 2.0, 1e-12);
}

TEST(CubicSpline, NaturalPeriodicAndVelocityAcceleration) {
  const Eigen::VectorXd t = vec({0, 1, 2.5, 3, 4.5});
  const RowMatrix q = col(vec({1, -1, 2, 0.5, 1}));
  const auto nat = cubic_spline_end_accelerations(t, q, one(0.0), one(0.0));
  expect_c2(nat);
  EXPECT_NEAR(nat(0.0, 2)[0], 0.0, 1e-12);
  EXPECT_NEAR(nat(4.5, 2)[0], 0.0, 1e-12);
  const auto per = cubic_spline_periodic(t, q);
  expect_c2(per);
  for (int d = 0; d <= 2; ++d) EXPECT_NEAR(per(0.0, d)[0], per(4.5, d)[0], 1e-11) << d;
  const auto va = cubic_spline_velocities_accelerations(t, q, one(1.0), one(-2.0), one(3.0), one(0.5));
  expect_c2(va);
  EXPECT_EQ(va.pieces(), 6);
  EXPECT_NEAR(va(0.0, 1)[0], 1.0, 1e-11);
  EXPECT_NEAR(va(4.5, 1)[0], -2.0, 1e-11);
  EXPECT_NEAR(va(0.0, 2)[0], 3.0, 1e-10);
  EXPECT_NEAR(va(4.5, 2)[0], 0.5, 1e-10);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(va(t[k])[0], q(k, 0), 1e-12);
}

TEST(CubicSpline, RejectsBadWaypoints) {
  EXPECT_THROW(cubic_spline_velocities(vec({0}), col(vec({1})), one(0), one(0)), rvc::InvalidInput);
  EXPECT_THROW(cubic_spline_velocities(vec({0, 0}), col(vec({1, 2})), one(0), one(0)), rvc::InvalidInput);
  EXPECT_THROW(cubic_spline_velocities(vec({0, NAN}), col(vec({1, 2})), one(0), one(0)), rvc::InvalidInput);
  EXPECT_THROW(cubic_spline_periodic(vec({0, 1, 2}), col(vec({1, 2, 3}))), rvc::InvalidInput);
  EXPECT_THROW(smoothing_spline(vec({0, 1}), col(vec({1, 2})), 0.0, vec({1, 1}), one(0), one(0)), rvc::InvalidInput);
  EXPECT_THROW(smoothing_spline(vec({0, 1}), col(vec({1, 2})), 0.5, vec({1, -1}), one(0), one(0)), rvc::InvalidInput);
}

TEST(SmoothingSpline, InterpolatesAtMuOneAndHonoursInfiniteWeights) {
  const Eigen::VectorXd t = vec({0, 1, 2, 3, 4, 5, 6});
  const RowMatrix q = col(vec({0, 2, 1, 3, 2.5, 4, 3}));
  const Eigen::VectorXd w = vec({INFINITY, 1, 5, 1, 1, 1, INFINITY});
  const auto interp = smoothing_spline(t, q, 1.0, w, one(0.5), one(-0.5));
  const auto ref = cubic_spline_velocities(t, q, one(0.5), one(-0.5));
  for (double x = 0; x <= 6; x += 0.05) ASSERT_NEAR(interp(x)[0], ref(x)[0], 1e-10);
  const auto sm = smoothing_spline(t, q, 0.3, w, one(0.5), one(-0.5));
  expect_c2(sm);
  EXPECT_NEAR(sm(0.0)[0], 0.0, 1e-12);
  EXPECT_NEAR(sm(6.0)[0], 3.0, 1e-12);
  EXPECT_NEAR(sm(0.0, 1)[0], 0.5, 1e-10);
  EXPECT_NEAR(sm(6.0, 1)[0], -0.5, 1e-10);
  EXPECT_GT(std::abs(sm(3.0)[0] - 3.0), 1e-3);  // it does smooth
}
