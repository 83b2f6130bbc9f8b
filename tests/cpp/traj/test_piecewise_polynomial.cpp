#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rvc/error.hpp"
#include "rvc/traj/piecewise_polynomial.hpp"

using rvc::traj::PiecewisePolynomial;

namespace {

// q(t) = 1 + 2 (t - 0) + 3 (t - 0)^2 on [0, 1]; q(t) = 6 + 8 (t - 1) - (t - 1)^3 on [1, 3].
PiecewisePolynomial two_pieces() { return PiecewisePolynomial({0.0, 1.0, 3.0}, 1, 3, {1, 2, 3, 0, 6, 8, 0, -1}); }

double direct(double t, int k) {  // independent evaluation of two_pieces()
  if (t < 0.0) return k == 0 ? 1.0 : 0.0;
  if (t > 3.0) return k == 0 ? direct(3.0, 0) : 0.0;
  if (t < 1.0) {
    const double v[] = {1 + 2 * t + 3 * t * t, 2 + 6 * t, 6, 0, 0};
    return v[k];
  }
  const double u = t - 1.0;
  const double v[] = {6 + 8 * u - u * u * u, 8 - 3 * u * u, -6 * u, -6, 0};
  return v[k];
}

}  // namespace

TEST(PiecewisePolynomial, EvaluatesEveryDerivativeAtUnsortedTimes) {
  const auto pp = two_pieces();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 4.0);
  std::vector<double> t(3000);
  for (double& x : t) x = u(rng);
  t[0] = 1.0, t[1] = 3.0, t[2] = 0.0;
  std::vector<std::vector<double>> out(5, std::vector<double>(t.size()));
  double* outs[5] = {out[0].data(), out[1].data(), out[2].data(), out[3].data(), out[4].data()};
  pp.evaluate(t.data(), t.size(), 4, outs);
  for (std::size_t i = 0; i < t.size(); ++i)
    for (int k = 0; k <= 4; ++k) ASSERT_NEAR(out[k][i], direct(t[i], k), 1e-12) << "t=" << t[i] << " k=" << k;
}

TEST(PiecewisePolynomial, HoldsEndPositionOutsideWithZeroDerivatives) {
  const auto pp = two_pieces();
  EXPECT_DOUBLE_EQ(pp(-5.0)[0], 1.0);
  EXPECT_DOUBLE_EQ(pp(10.0)[0], 6 + 16 - 8);
  for (int k = 1; k <= 4; ++k) {
    EXPECT_EQ(pp(-5.0, k)[0], 0.0);
    EXPECT_EQ(pp(10.0, k)[0], 0.0);
  }
}

TEST(PiecewisePolynomial, RejectsBadInput) {
  EXPECT_THROW(PiecewisePolynomial({0.0, 0.0, 1.0}, 1, 1, {0, 0, 0, 0}), rvc::InvalidInput);
  EXPECT_THROW(PiecewisePolynomial({0.0, NAN}, 1, 1, {0, 0}), rvc::InvalidInput);
  EXPECT_THROW(PiecewisePolynomial({0.0, 1.0}, 1, 8, std::vector<double>(9)), rvc::InvalidInput);
  EXPECT_THROW(PiecewisePolynomial({0.0, 1.0}, 1, 1, {0, 0, 0}), rvc::InvalidInput);
  EXPECT_THROW(PiecewisePolynomial({0.0, 1.0}, 1, 1, {0, INFINITY}), rvc::InvalidInput);
  const double t = NAN;
  double out;
  double* outs[1] = {&out};
  EXPECT_THROW(two_pieces().evaluate(&t, 1, 0, outs), rvc::InvalidInput);
}

TEST(PiecewisePolynomial, ShiftConcatenateStack) {
  const auto pp = two_pieces();
  const auto s = pp.shifted(2.5);
  EXPECT_DOUBLE_EQ(s.t0(), 2.5);
  EXPECT_NEAR(s(3.7)[0], pp(1.2)[0], 1e-12);

  const auto c = PiecewisePolynomial::concatenate({pp, pp});
  EXPECT_EQ(c.pieces(), 4);
  EXPECT_DOUBLE_EQ(c.duration(), 6.0);
  EXPECT_NEAR(c(4.5)[0], pp(1.5)[0], 1e-12);

  // Stack with a line on [0, 3] split differently: breaks are merged and re-expanded.
  const PiecewisePolynomial line({0.0, 2.0, 3.0}, 1, 1, {0.0, 1.0, 2.0, 1.0});
  const auto st = PiecewisePolynomial::stack({pp, line});
  EXPECT_EQ(st.dof(), 2);
  EXPECT_EQ(st.pieces(), 3);
  for (double t : {0.0, 0.3, 1.0, 1.7, 2.0, 2.9, 3.0}) {
    EXPECT_NEAR(st(t)[0], pp(t)[0], 1e-12);
    EXPECT_NEAR(st(t)[1], t, 1e-12);
    EXPECT_NEAR(st(t, 1)[0], pp(t, 1)[0], 1e-12);
  }
  EXPECT_THROW(PiecewisePolynomial::stack({pp, pp.shifted(1.0)}), rvc::InvalidInput);
}
