#include "rvc/traj/double_s.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rvc/error.hpp"

using namespace rvc::traj;

namespace {

DoubleSSpec spec(double vmax, double amax, double jmax, double v0 = 0.0, double v1 = 0.0) {
  DoubleSSpec s;
  s.vmax = vmax, s.amax = amax, s.jmax = jmax, s.v0 = v0, s.v1 = v1;
  return s;
}

// Ends, continuity of q, qd, qdd across every break and the limits at both ends of every piece.
void check(const PiecewisePolynomial& p, double q0, double q1, const DoubleSSpec& s) {
  const double tol = 1e-9;
  EXPECT_NEAR(p(p.t0())[0], q0, 1e-12 * std::max(1.0, std::abs(q0)));
  EXPECT_NEAR(p(p.t1())[0], q1, 1e-12 * std::max(1.0, std::abs(q1)));
  EXPECT_NEAR(p(p.t0(), 1)[0], s.v0, 1e-10 * s.vmax);
  EXPECT_NEAR(p(p.t1(), 1)[0], s.v1, 1e-10 * s.vmax);
  for (int k = 0; k < p.pieces(); ++k) {
    const double L = p.breaks()[k + 1] - p.breaks()[k];
    const double c0 = p.coefficient(k, 0, 0), c1 = p.coefficient(k, 0, 1), c2 = p.coefficient(k, 0, 2),
                 c3 = p.coefficient(k, 0, 3);
    EXPECT_LE(std::abs(6 * c3), s.jmax * (1 + tol));
    for (double tau : {0.0, L}) {
      EXPECT_LE(std::abs(c1 + 2 * c2 * tau + 3 * c3 * tau * tau), s.vmax * (1 + tol));
      EXPECT_LE(std::abs(2 * c2 + 6 * c3 * tau), s.amax * (1 + tol));
    }
    if (k + 1 < p.pieces()) {
      EXPECT_NEAR(c0 + L * (c1 + L * (c2 + L * c3)), p.coefficient(k + 1, 0, 0), 1e-11);
      EXPECT_NEAR(c1 + L * (2 * c2 + 3 * L * c3), p.coefficient(k + 1, 0, 1), 1e-10);
      EXPECT_NEAR(2 * c2 + 6 * L * c3, 2 * p.coefficient(k + 1, 0, 2), 1e-9);
    }
  }
}

PiecewisePolynomial one(double q0, double q1, const DoubleSSpec& s) {
  return to_trajectory({plan_double_s(q0, q1, s)}, 0.0);
}

}  // namespace

TEST(DoubleS, TextbookExampleWithCruise) {
  // B&M Example 3.9: Tj = a/j, Ta = Tj + (vmax - v0)/a, Td = Tj + vmax/a,
  // Tv = h/vmax - Ta/2 (1 + v0/vmax) - Td/2.
  const DoubleSSpec s = spec(5, 10, 30, 1, 0);
  const DoubleSProfile p = plan_double_s(0, 10, s);
  const double Tj = 1.0 / 3.0, Ta = Tj + 0.4, Td = Tj + 0.5, Tv = 2.0 - Ta / 2 * 1.2 - Td / 2;
  EXPECT_NEAR(p.Tj1, Tj, 1e-15);
  EXPECT_NEAR(p.Ta, Ta, 1e-15);
  EXPECT_NEAR(p.Td, Td, 1e-15);
  EXPECT_NEAR(p.Tv, Tv, 1e-14);
  EXPECT_DOUBLE_EQ(p.vp, 5.0);
  check(one(0, 10, s), 0, 10, s);
}

TEST(DoubleS, RestToRestClosedFormWithoutAmax) {
  // h = 2 vp sqrt(vp/j) when neither vmax nor amax is reached.
  const double h = 0.3, j = 50;
  const DoubleSProfile p = plan_double_s(0, h, spec(10, 100, j));
  const double vp = std::cbrt(h * h * j / 4);
  EXPECT_NEAR(p.vp, vp, 1e-14);
  EXPECT_NEAR(p.T, 4 * std::sqrt(vp / j), 1e-14);
}

TEST(DoubleS, DisplacementEquationHoldsOverARandomCampaign) {
  // Integrating the pieces must give q1 exactly; both changes may or may not reach amax.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int planned = 0;
  for (int n = 0; n < 20000; ++n) {
    const double vmax = 0.1 + 10 * u(rng), amax = 0.3 + 30 * u(rng), jmax = 3 + 300 * u(rng);
    const double h = u(rng) < 0.5 ? 1e-3 + 0.1 * u(rng) : 0.1 + 10 * u(rng);
    const DoubleSSpec s = spec(vmax, amax, jmax, vmax * u(rng), vmax * u(rng));
    try {
      check(one(0, h, s), 0, h, s);
      ++planned;
    } catch (const rvc::Infeasible& e) {
      EXPECT_NE(std::string(e.what()).find("feasibility"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(planned, 10000);
}

TEST(DoubleS, GivenDurationKeepsTheEndsAndTheLimits) {
  for (double v0 : {0.0, 0.5, -0.5})
    for (double v1 : {0.0, 0.7}) {
      const DoubleSSpec fast = spec(1, 2, 8, v0, v1);
      const double Tmin = plan_double_s(0, 2, fast).T;
      for (double f : {1.0, 1.01, 1.5}) {
        DoubleSSpec s = fast;
        s.duration = f * Tmin;
        const PiecewisePolynomial p = one(0, 2, s);
        EXPECT_NEAR(p.duration(), f * Tmin, 1e-13);
        check(p, 0, 2, s);
      }
    }
}

TEST(DoubleS, SynchronisedAxesShareTheSlowestDuration) {
  DoubleSRequest r;
  r.vmax = Eigen::Vector3d(1, 2, 1.5), r.amax = Eigen::Vector3d(2, 4, 3), r.jmax = Eigen::Vector3d(10, 40, 8);
  const Eigen::Vector3d q0(0, 1, -2), q1(2, 0.5, 3);
  const PiecewisePolynomial p = double_s(q0, q1, r);
  double slowest = 0;
  for (int i = 0; i < 3; ++i)
    slowest = std::max(slowest, plan_double_s(q0[i], q1[i], spec(r.vmax[i], r.amax[i], r.jmax[i])).T);
  EXPECT_NEAR(p.duration(), slowest, 1e-14);
  EXPECT_TRUE(p(p.t1()).isApprox(q1, 1e-13));
}

TEST(DoubleS, BadInputNamesTheValue) {
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const rvc::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([] { plan_double_s(0, 1, spec(0, 1, 1)); }).find("vmax=0 must be positive"), std::string::npos);
  EXPECT_NE(message([] { plan_double_s(0, 1, spec(1, 1, NAN)); }).find("jmax=nan is not finite"), std::string::npos);
  EXPECT_NE(message([] { plan_double_s(0, 1, spec(1, 1, 1, 2)); }).find("|v0|=2 exceeds vmax=1"), std::string::npos);
  EXPECT_THROW(plan_double_s(0, 0.001, spec(1, 1, 1, 1, 0)), rvc::Infeasible);
  DoubleSSpec s = spec(1, 1, 1);
  s.duration = 0.5;
  EXPECT_NE(message([&] { plan_double_s(0, 1, s); }).find("below the minimum time"), std::string::npos);
}

TEST(DoubleS, DurationWhereNoCruiseBetweenTheEndVelocitiesFits) {
  // h = 4, v0 = 0, v1 = 2, jmax = 1 (amax not reached): the minimum time is 3.38 s, and for
  // durations up to 4 s two velocity changes through a cruise between 0 and 2 take longer than
  // the duration. The profile then holds v0, changes once to v1 (2 sqrt(2) s) and holds v1.
  DoubleSSpec s = spec(10, 100, 1, 0, 2);
  s.duration = 3.5;
  const DoubleSProfile p = plan_double_s(0, 4, s);
  const double Tc = 2 * std::sqrt(2.0), R = 3.5 - Tc;
  // Holds Tv0 at 0 and Tv at 2 with Tv0 + Tv = R and 2 Tv + (0 + 2) Tc / 2 = 4.
  EXPECT_NEAR(p.Tv, (4 - Tc) / 2, 1e-12);
  EXPECT_NEAR(p.Tv0, R - (4 - Tc) / 2, 1e-12);
  EXPECT_NEAR(p.Ta, Tc, 1e-12);
  const PiecewisePolynomial tr = one(0, 4, s);
  EXPECT_NEAR(tr.duration(), 3.5, 1e-13);
  check(tr, 0, 4, s);
  // Every duration of that range is continuous and exact.
  for (double T = 3.39; T < 4.1; T += 0.01) {
    s.duration = T;
    check(one(0, 4, s), 0, 4, s);
  }
}
