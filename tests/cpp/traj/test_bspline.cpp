#include "rvc/traj/bspline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rvc/error.hpp"
#include "rvc/traj/cubic_spline.hpp"

using namespace rvc::traj;

namespace {

struct Data {
  Eigen::VectorXd t;
  Eigen::MatrixXd q;
};

Data spline_data(int n, int dof, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.1, 1.0), value(-1.0, 1.0);
  Data d{Eigen::VectorXd(n), Eigen::MatrixXd(n, dof)};
  double x = 0.0;
  for (int i = 0; i < n; ++i) {
    d.t[i] = x += step(rng);
    for (int a = 0; a < dof; ++a) d.q(i, a) = value(rng);
  }
  return d;
}

}  // namespace

TEST(BSpline, InterpolatesEveryDegreeWithContinuousDerivatives) {
  const Data d = spline_data(15, 2, 1);
  for (int k = 1; k <= 7; ++k) {
    const PiecewisePolynomial s = bspline(d.t, d.q, k, not_a_knot_knots(d.t, k));
    ASSERT_EQ(s.degree(), k);
    for (int i = 0; i < d.t.size(); ++i) EXPECT_TRUE(s(d.t[i]).isApprox(d.q.row(i).transpose(), 1e-10)) << k;
    // C^(k-1) at every break (derivatives up to the evaluator's 4).
    for (int b = 1; b < s.pieces(); ++b) {
      const double x = s.breaks()[b], L = x - s.breaks()[b - 1];
      for (int der = 0; der < std::min(k, 5); ++der) {
        double left = 0.0;  // derivative `der` of piece b - 1 at its end
        for (int a = 0; a < 2; ++a) {
          left = 0.0;
          for (int p = k; p >= der; --p) {
            double f = 1.0;
            for (int m = 0; m < der; ++m) f *= p - m;
            left += f * s.coefficient(b - 1, a, p) * std::pow(L, p - der);
          }
          double fact = 1.0;
          for (int m = 2; m <= der; ++m) fact *= m;
          EXPECT_NEAR(left, fact * s.coefficient(b, a, der), 1e-8 * std::max(1.0, std::abs(left))) << k << " " << der;
        }
      }
    }
  }
}

TEST(BSpline, ClampedCubicIsTheCubicSplineOfZeroEndVelocities) {
  // An independent solver: the Thomas algorithm on the waypoint velocities.
  const Data d = spline_data(20, 1, 2);
  const BSplineEnd zero{{1, Eigen::VectorXd::Zero(1)}};
  const PiecewisePolynomial b = bspline(d.t, d.q, 3, end_condition_knots(d.t, 3), zero, zero);
  const PiecewisePolynomial c = cubic_spline_velocities(d.t, d.q, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  for (double x = d.t[0]; x <= d.t[19]; x += 0.01)
    for (int der = 0; der <= 2; ++der) EXPECT_NEAR(b(x, der)[0], c(x, der)[0], 1e-10);
}

TEST(BSpline, EliminationWithoutPivotingEqualsThePivotedNormalEquations) {
  // Interpolation at the points alone (elimination without pivoting, rows formed in blocks of
  // spans on every core) against least squares on the same knots with as many points as
  // control points (the normal equations by partial pivoting): the same square system, so the
  // same control points. (Both share the conversion to pieces, which the interpolation check
  // below and the comparisons with scipy test.)
  for (const int dof : {1, 2})
    for (const int k : {2, 3, 5, 7}) {
      const Data d = spline_data(40000, dof, 10 + k);
      const Eigen::VectorXd U = not_a_knot_knots(d.t, k);
      const PiecewisePolynomial a = bspline(d.t, d.q, k, U), b = bspline_fit(d.t, d.q, k, U, Eigen::VectorXd(), 0.0);
      ASSERT_EQ(a.pieces(), b.pieces());
      double worst = 0.0;
      for (int p = 0; p < a.pieces(); p += 7)
        for (int ax = 0; ax < dof; ++ax)
          for (int j = 0; j <= k; ++j)
            worst = std::max(worst, std::abs(a.coefficient(p, ax, j) - b.coefficient(p, ax, j)) /
                                        std::max(1.0, std::abs(b.coefficient(p, ax, j))));
      EXPECT_LT(worst, 1e-7) << "degree " << k << ", " << dof << " axes";
      for (int i = 0; i < d.t.size(); i += 13) EXPECT_TRUE(a(d.t[i]).isApprox(d.q.row(i).transpose(), 1e-9));
    }
}

TEST(BSpline, LeastSquaresOfASplineIsThatSpline) {
  // Data sampled from a spline of the same knots is fitted exactly, whatever the weights.
  const Data d = spline_data(8, 1, 3);
  const Eigen::VectorXd U = uniform_knots(d.t[0], d.t[7], 8, 3);
  const PiecewisePolynomial ref = bspline_fit(d.t, d.q, 3, U, Eigen::VectorXd(), 0.0);
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(200, d.t[0], d.t[7]), w(200);
  Eigen::MatrixXd y(200, 1);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.1, 2.0);
  for (int i = 0; i < 200; ++i) y(i, 0) = ref(x[i])[0], w[i] = u(rng);
  const PiecewisePolynomial fit = bspline_fit(x, y, 3, U, w, 0.0);
  for (int i = 0; i < 200; ++i) EXPECT_NEAR(fit(x[i])[0], y(i, 0), 1e-10);
}

TEST(BSpline, BadInputNamesTheValue) {
  const Data d = spline_data(6, 1, 5);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const rvc::InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] {
              bspline(d.t.head(3), d.q.topRows(3), 3, not_a_knot_knots(d.t.head(3), 3));
            }).find("needs at least 4 points"),
            std::string::npos);
  Eigen::VectorXd U = not_a_knot_knots(d.t, 3);
  U[4] = U[0] - 1.0;
  EXPECT_NE(message([&] { bspline(d.t, d.q, 3, U); }).find("must not decrease"), std::string::npos);
  EXPECT_NE(message([&] { bspline(d.t, d.q, 9, U); }).find("degree=9"), std::string::npos);
}
