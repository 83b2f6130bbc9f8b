#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "rvc/error.hpp"
#include "rvc/traj/time_optimal.hpp"

using namespace rvc::traj;
using Eigen::VectorXd;

namespace {

VectorXd vec(std::initializer_list<double> x) {
  VectorXd v(x.size());
  std::copy(x.begin(), x.end(), v.data());
  return v;
}

double binom(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

// One random polynomial of degree 5 per joint in s on [breaks.front(), breaks.back()], cut
// into pieces at the breaks (each re-expanded about its own start): a smooth path whose
// breaks have nothing to do with the planner's grid.
PiecewisePolynomial random_path(int dof, unsigned seed, const std::vector<double>& breaks) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coef(-1.0, 1.0);
  const double s0 = breaks.front(), w = breaks.back() - s0;
  std::vector<std::vector<double>> c(dof, std::vector<double>(6));
  for (auto& cj : c)
    for (int m = 0; m <= 5; ++m) cj[m] = coef(rng) / std::pow(w, m);  // in powers of (s - s0)
  std::vector<double> coeffs;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k)
    for (int j = 0; j < dof; ++j)
      for (int m = 0; m <= 5; ++m) {
        double sum = 0.0;
        for (int l = m; l <= 5; ++l) sum += c[j][l] * binom(l, m) * std::pow(breaks[k] - s0, l - m);
        coeffs.push_back(sum);
      }
  return PiecewisePolynomial(breaks, dof, 5, coeffs);
}

// Derivative d of piece k, axis j at local time tau, straight from the coefficients (so that
// the end of a piece is read from that piece, not from the next one).
double piece_derivative(const PiecewisePolynomial& p, int k, int j, double tau, int d) {
  double v = 0.0;
  for (int m = p.degree(); m >= d; --m) {
    double f = 1.0;
    for (int r = 0; r < d; ++r) f *= m - r;
    v = v * tau + f * p.coefficient(k, j, m);
  }
  return v;
}

// The largest |derivative d| / limit_j over 50 samples per piece, ends of each piece included.
double worst_ratio(const PiecewisePolynomial& p, int d, const VectorXd& limit) {
  double worst = 0.0;
  for (int k = 0; k < p.pieces(); ++k) {
    const double h = p.breaks()[k + 1] - p.breaks()[k];
    for (int m = 0; m < 50; ++m)
      for (int j = 0; j < p.dof(); ++j)
        worst = std::max(worst, std::abs(piece_derivative(p, k, j, h * m / 49.0, d)) / limit[j]);
  }
  return worst;
}

double max_abs(const PiecewisePolynomial& path) {
  double m = 1.0;
  for (double c : path.coefficients()) m = std::max(m, std::abs(c));
  return m;
}

// Minimum time of a rest-to-rest trapezoid over h >= 0 with limits v, a (B&M section 3.2).
double trapezoid_time(double h, double v, double a) { return h * a >= v * v ? h / v + v / a : 2.0 * std::sqrt(h / a); }

template <typename E>
void expect_error(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning " << needle;
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

const VectorXd kV6 = vec({1.0, 1.2, 0.8, 1.5, 2.0, 1.1});
const VectorXd kA6 = vec({2.0, 3.0, 2.5, 4.0, 5.0, 3.0});

}  // namespace

TEST(TimeOptimal, StraightLineIsTheSynchronisedTrapezoid) {
  // q(s) = q0 + s d: sd <= V = min vmax_j / |d_j| (joint 0), |s''| <= A = min amax_j / |d_j|
  // (joint 1), so the optimum is the trapezoid in s over h = 1 with V and A. The grid
  // timing is feasible for the continuous problem, so it cannot be faster. It is exact
  // except on the two intervals holding a kink of x(s) = sd^2 (end of the acceleration,
  // start of the deceleration), where x is the chord of min(2 A s, V^2): the gap is at most
  // A ds / 2, its mean half that, and 1/sqrt is convex, so each costs at most
  // ds * (A ds / 4) / (2 x_min^1.5) with x_min >= V^2 - 2 A ds: an error of O(1/N^2).
  const VectorXd q0 = vec({0.2, 1.0, -0.5}), d = vec({1.5, -0.8, 0.6});
  const VectorXd vmax = vec({1.0, 2.0, 1.0}), amax = vec({2.0, 1.0, 3.0});
  std::vector<double> c;
  for (int j = 0; j < 3; ++j) c.insert(c.end(), {q0[j], d[j]});
  const PiecewisePolynomial line({0.0, 1.0}, 3, 1, c);
  const double V = 1.0 / 1.5, A = 1.0 / 0.8;
  const double T = trapezoid_time(1.0, V, A);
  ASSERT_LT(V * V / A, 1.0);  // a cruise phase; its kinks at s = 0.178 and 0.822 are off both grids
  double err[2];
  const int grids[2] = {500, 2000};
  for (int g = 0; g < 2; ++g) {
    TimeOptimalOptions o;
    o.grid = grids[g];
    const PiecewisePolynomial p = time_optimal(line, vmax, amax, o);
    const double ds = 1.0 / grids[g];
    const double bound = 2.0 * A * ds * ds / (8.0 * std::pow(V * V - 2.0 * A * ds, 1.5));
    err[g] = p.duration() - T;
    EXPECT_GE(err[g], -1e-12) << grids[g];
    EXPECT_LE(err[g], bound) << grids[g];
    EXPECT_LE(worst_ratio(p, 1, vmax), 1.0 + 1e-9);
    EXPECT_LE(worst_ratio(p, 2, amax), 1.0 + 1e-9);
    // Cruise at V along d in the middle, the end at q0 + d.
    EXPECT_NEAR(p(0.5 * p.duration(), 1)[0], V * d[0], 1e-9);
    EXPECT_NEAR((p(p.duration()) - (q0 + d)).norm(), 0.0, 1e-12);
  }
  EXPECT_GT(err[0], 0.0);
  EXPECT_LT(err[1], err[0]);
}

TEST(TimeOptimal, RandomPathsWithinLimitsOnThePathAndTimeOptimal) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> scale(0.7, 1.4);
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const PiecewisePolynomial path = random_path(6, seed, {0.5, 0.87, 1.31, 1.9, 2.5});
    VectorXd vmax = kV6, amax = kA6;
    for (int j = 0; j < 6; ++j) vmax[j] *= scale(rng), amax[j] *= scale(rng);
    TimeOptimalProfile pr;
    const PiecewisePolynomial p = time_optimal(path, vmax, amax, {}, &pr);
    const int n = 1000;
    ASSERT_EQ(p.pieces(), n);
    ASSERT_EQ(pr.s.size(), n + 1u);
    ASSERT_EQ(pr.u.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(pr.t, p.breaks());
    EXPECT_EQ(p.degree(), 5);
    EXPECT_EQ(p.t0(), 0.0);
    // Within the limits at every sample, to 1e-9 relative.
    EXPECT_LE(worst_ratio(p, 1, vmax), 1.0 + 1e-9) << seed;
    EXPECT_LE(worst_ratio(p, 2, amax), 1.0 + 1e-9) << seed;
    // On the path: at each break exactly, at mid-time where s is known in closed form
    // (u constant: s = s_i + sd_i h/2 + u_i h^2/8).
    const double qs = max_abs(path);
    for (int i = 0; i <= n; ++i)
      ASSERT_LE((p(pr.t[i]) - path(pr.s[i])).lpNorm<Eigen::Infinity>(), 1e-12 * qs) << seed << " " << i;
    for (int i = 0; i < n; ++i) {
      const double h = pr.t[i + 1] - pr.t[i];
      const double sm = pr.s[i] + pr.sd[i] * h / 2 + pr.u[i] * h * h / 8;
      ASSERT_LE((p(pr.t[i] + h / 2) - path(sm)).lpNorm<Eigen::Infinity>(), 1e-8 * qs) << seed << " " << i;
    }
    // At rest at both ends.
    EXPECT_LE(p(0.0, 1).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_LE(p(p.t1(), 1).lpNorm<Eigen::Infinity>(), 1e-12);
    // Time optimal: some joint is within 1% of a limit at almost every sample.
    int active = 0, total = 0;
    for (int k = 0; k < p.pieces(); ++k) {
      const double h = p.breaks()[k + 1] - p.breaks()[k];
      for (int m = 1; m < 10; ++m, ++total) {
        double r = 0.0;
        for (int j = 0; j < 6; ++j)
          r = std::max({r, std::abs(piece_derivative(p, k, j, h * m / 10, 1)) / vmax[j],
                        std::abs(piece_derivative(p, k, j, h * m / 10, 2)) / amax[j]});
        active += r >= 0.99;
      }
    }
    EXPECT_GT(active, 0.9 * total) << seed;
    // Two lower bounds that hold for any timing within the limits: each joint's own
    // rest-to-rest trapezoid over its net displacement, and int max_j |q'_j| / vmax_j ds
    // (sd <= vmax_j / |q'_j| everywhere), by Simpson's rule on 20000 intervals.
    const VectorXd dq = path(path.t1()) - path(path.t0());
    for (int j = 0; j < 6; ++j) EXPECT_GE(p.duration(), trapezoid_time(std::abs(dq[j]), vmax[j], amax[j])) << seed;
    const int m = 20000;
    const double hs = path.duration() / m;
    double integral = 0.0;
    for (int i = 0; i <= m; ++i) {
      const double w = i == 0 || i == m ? 1.0 : i % 2 ? 4.0 : 2.0;
      integral += w * (path(path.t0() + i * hs, 1).cwiseAbs().cwiseQuotient(vmax)).maxCoeff();
    }
    integral *= hs / 3.0;
    EXPECT_GE(p.duration(), integral * (1.0 - 1e-6)) << seed;
  }
}

TEST(TimeOptimal, GridRefinementConverges) {
  for (unsigned seed = 11; seed <= 13; ++seed) {
    const PiecewisePolynomial path = random_path(6, seed, {0.0, 0.4, 1.0});
    TimeOptimalOptions coarse, fine;
    coarse.grid = 1000;
    fine.grid = 4000;
    const double t1 = time_optimal(path, kV6, kA6, coarse).duration();
    const double t4 = time_optimal(path, kV6, kA6, fine).duration();
    EXPECT_LT(std::abs(t4 - t1), 0.005 * t4) << seed;
  }
}

TEST(TimeOptimal, StraightLineWithJerkLimitIsTheDoubleS) {
  // On a line the averaged trapezoid is B&M's double-S with Tj = A / J: when V J >= A^2
  // its minimum time is h / V + V / A + A / J (B&M section 3.4, vmax and amax reached).
  // Joint 1 sets both A and J, so the search's first width A / J is the answer; the grid
  // adds the trapezoid's O(1/N^2) error bounded as in StraightLineIsTheSynchronisedTrapezoid.
  const VectorXd d = vec({1.5, -0.8, 0.6});
  const VectorXd vmax = vec({1.0, 2.0, 1.0}), amax = vec({2.0, 1.0, 3.0}), jmax = vec({40.0, 8.0, 40.0});
  std::vector<double> c;
  for (int j = 0; j < 3; ++j) c.insert(c.end(), {0.0, d[j]});
  const PiecewisePolynomial line({0.0, 1.0}, 3, 1, c);
  const double V = 1.0 / 1.5, A = 1.0 / 0.8, J = 8.0 / 0.8;
  ASSERT_GE(V * J, A * A);
  TimeOptimalOptions o;
  o.grid = 200;
  o.jmax = jmax;
  const PiecewisePolynomial p = time_optimal(line, vmax, amax, o);
  const double ds = 1.0 / o.grid;
  const double bound = 2.0 * A * ds * ds / (8.0 * std::pow(V * V - 2.0 * A * ds, 1.5));
  const double T = 1.0 / V + V / A + A / J;
  EXPECT_GE(p.duration(), T - 1e-12);
  EXPECT_LE(p.duration(), T + bound);
  EXPECT_LE(worst_ratio(p, 3, jmax), 1.0 + 1e-9);
  EXPECT_GE(worst_ratio(p, 3, jmax), 1.0 - 1e-6);  // the jerk limit is reached
}

TEST(TimeOptimal, StraightLineWhereOnlyTheJerkLimitBindsIsNearTheJerkOptimum) {
  // With |qddd| <= J alone, the fastest rest-to-rest move over h has jerk +J, -J, +J for
  // T/4, T/2, T/4: h = J T^3 / 32, peak velocity J T^2 / 16, peak acceleration J T / 4. Where
  // those stay within vmax and amax this is the optimum under all three limits, so the
  // approximation cannot beat it; it comes within 1.5% (the timing that is averaged slowed to
  // the optimum's own peaks).
  const PiecewisePolynomial line({0.0, 1.0}, 1, 1, {0.0, 1.0});
  const VectorXd vmax = vec({1.0}), amax = vec({2.0});
  for (double J : {0.1, 3.0}) {
    const double T = std::cbrt(32.0 / J);
    ASSERT_LE(J * T * T / 16.0, vmax[0]);
    ASSERT_LE(J * T / 4.0, amax[0]);
    TimeOptimalOptions o;
    o.jmax = vec({J});
    const PiecewisePolynomial p = time_optimal(line, vmax, amax, o);
    EXPECT_GE(p.duration(), T * (1.0 - 1e-9)) << J;
    EXPECT_LE(p.duration(), 1.015 * T) << J;
    EXPECT_LE(worst_ratio(p, 3, o.jmax.value()), 1.0 + 1e-9);
    EXPECT_LE(worst_ratio(p, 1, vmax), 1.0 + 1e-9);
    EXPECT_LE(worst_ratio(p, 2, amax), 1.0 + 1e-9);
  }
}

TEST(TimeOptimal, JerkLimitBoundsTheJerkOfRandomPaths) {
  for (unsigned seed = 21; seed <= 24; ++seed) {
    const PiecewisePolynomial path = random_path(6, seed, {0.0, 0.3, 0.65, 1.0});
    const VectorXd jmax = 12.0 * kA6;
    TimeOptimalOptions o;
    o.jmax = jmax;
    TimeOptimalProfile pr;
    const PiecewisePolynomial p = time_optimal(path, kV6, kA6, o, &pr);
    const double free = time_optimal(path, kV6, kA6).duration();
    EXPECT_GE(p.duration(), free) << seed;
    EXPECT_LE(worst_ratio(p, 1, kV6), 1.0 + 1e-9) << seed;
    EXPECT_LE(worst_ratio(p, 2, kA6), 1.0 + 1e-9) << seed;
    const double jr = worst_ratio(p, 3, jmax);
    EXPECT_LE(jr, 1.0 + 1e-9) << seed;
    EXPECT_GE(jr, 0.8) << seed;  // the filter is not wider than it needs to be
    // On the path at the breaks; acceleration continuous; at rest with zero acceleration.
    ASSERT_EQ(pr.t, p.breaks());
    const double qs = max_abs(path);
    for (std::size_t i = 0; i < pr.t.size(); ++i)
      ASSERT_LE((p(pr.t[i]) - path(pr.s[i])).lpNorm<Eigen::Infinity>(), 1e-12 * qs) << seed << " " << i;
    for (int k = 1; k < p.pieces(); ++k) {
      const double h = p.breaks()[k] - p.breaks()[k - 1];
      for (int j = 0; j < 6; ++j)
        ASSERT_NEAR(piece_derivative(p, k - 1, j, h, 2), p.coefficient(k, j, 2) * 2.0, 1e-9 * kA6[j]) << k;
    }
    for (double t : {0.0, p.t1()}) {
      EXPECT_LE(p(t, 1).lpNorm<Eigen::Infinity>(), 1e-12);
      EXPECT_LE(p(t, 2).lpNorm<Eigen::Infinity>(), 1e-9);
    }
  }
}

TEST(TimeOptimal, PathAtRestInSAtItsEnds) {
  // q(s) = q0 + (3 s^2 - 2 s^3) d: q' = 0 at s = 0 and 1 only.
  const VectorXd d = vec({1.0, -2.0});
  std::vector<double> c;
  for (int j = 0; j < 2; ++j) c.insert(c.end(), {0.0, 0.0, 3.0 * d[j], -2.0 * d[j]});
  const PiecewisePolynomial path({0.0, 1.0}, 2, 3, c);
  const VectorXd vmax = vec({1.0, 1.0}), amax = vec({2.0, 2.0});
  const PiecewisePolynomial p = time_optimal(path, vmax, amax);
  EXPECT_LE(worst_ratio(p, 1, vmax), 1.0 + 1e-9);
  EXPECT_LE(worst_ratio(p, 2, amax), 1.0 + 1e-9);
  EXPECT_NEAR((p(p.t1()) - d).norm(), 0.0, 1e-12);
  // Joint 1 alone, as a straight line at rest in s, cannot beat its own trapezoid.
  EXPECT_GE(p.duration(), trapezoid_time(2.0, 1.0, 2.0));
}

TEST(TimeOptimal, PathWithoutMotionHasZeroDuration) {
  const PiecewisePolynomial path({0.0, 1.0}, 2, 1, {0.3, 0.0, -0.2, 0.0});
  const PiecewisePolynomial p = time_optimal(path, vec({1, 1}), vec({1, 1}));
  EXPECT_EQ(p.duration(), 0.0);
  EXPECT_EQ(p(0.0), vec({0.3, -0.2}));
}

TEST(TimeOptimal, RefusesBadInput) {
  const PiecewisePolynomial path = random_path(2, 3, {0.0, 1.0});
  const VectorXd ok = vec({1.0, 1.0});
  using rvc::InvalidInput;
  expect_error<InvalidInput>([&] { time_optimal(path, vec({1.0}), ok); }, "vmax has 1 entries");
  expect_error<InvalidInput>([&] { time_optimal(path, ok, vec({1.0, 2.0, 3.0})); }, "amax has 3 entries");
  expect_error<InvalidInput>([&] { time_optimal(path, vec({1.0, NAN}), ok); }, "vmax[1]=nan");
  expect_error<InvalidInput>([&] { time_optimal(path, vec({1.0, INFINITY}), ok); }, "vmax[1]=inf");
  expect_error<InvalidInput>([&] { time_optimal(path, ok, vec({-0.5, 1.0})); }, "amax[0]=-0.5");
  expect_error<InvalidInput>([&] { time_optimal(path, ok, vec({1.0, 0.0})); }, "amax[1]=0");
  TimeOptimalOptions o;
  o.jmax = vec({1.0, -3.0});
  expect_error<InvalidInput>([&] { time_optimal(path, ok, ok, o); }, "jmax[1]=-3");
  o.jmax = vec({1.0});
  expect_error<InvalidInput>([&] { time_optimal(path, ok, ok, o); }, "jmax has 1 entries");
  TimeOptimalOptions g1, g2;
  g1.grid = 1;
  g2.grid = 2000000;
  expect_error<InvalidInput>([&] { time_optimal(path, ok, ok, g1); }, "grid=1 ");
  expect_error<InvalidInput>([&] { time_optimal(path, ok, ok, g2); }, "grid=2000000");
  const PiecewisePolynomial point({0.7, 0.7}, 2, 1, {0.0, 1.0, 0.0, 1.0});
  expect_error<InvalidInput>([&] { time_optimal(point, ok, ok); }, "t0=t1=0.7");
  // A cusp at s = 0.5, a grid point: q(s) = (s - 0.5)^2 (1, 2).
  const PiecewisePolynomial cusp({0.0, 1.0}, 2, 2, {0.25, -1.0, 1.0, 0.5, -2.0, 2.0});
  expect_error<InvalidInput>([&] { time_optimal(cusp, ok, ok); }, "vanishes at s=0.5");
  // A corner at s = 0.25: two lines meeting at an angle.
  const PiecewisePolynomial corner({0.0, 0.25, 1.0}, 2, 1, {0.0, 1.0, 0.0, 0.0, 0.25, 0.0, 0.0, 1.0});
  expect_error<InvalidInput>([&] { time_optimal(corner, ok, ok); }, "jumps at s=0.25");
  const PiecewisePolynomial gap({0.0, 0.5, 1.0}, 2, 1, {0.0, 1.0, 0.0, 1.0, 0.6, 1.0, 0.5, 1.0});
  expect_error<InvalidInput>([&] { time_optimal(gap, ok, ok); }, "jumps at s=0.5");
}
