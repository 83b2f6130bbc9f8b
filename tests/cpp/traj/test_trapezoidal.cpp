#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rvc/error.hpp"
#include "rvc/traj/trapezoidal.hpp"

using namespace rvc::traj;

namespace {

Eigen::VectorXd vec(double x) { return Eigen::VectorXd::Constant(1, x); }

PiecewisePolynomial plan(double q0, double q1, const TrapezoidalRequest& r) { return trapezoidal(vec(q0), vec(q1), r); }

// Every trapezoid: ends as requested, |qdd| constant per piece, continuous q and qd.
void check_ends(const PiecewisePolynomial& p, double q0, double q1, double v0, double v1_) {
  EXPECT_NEAR(p(p.t0())[0], q0, 1e-12 * std::max(1.0, std::abs(q0)));
  EXPECT_NEAR(p(p.t1())[0], q1, 1e-12 * std::max(1.0, std::abs(q1)));
  EXPECT_NEAR(p(p.t0(), 1)[0], v0, 1e-12 * std::max(1.0, std::abs(v0)));
  EXPECT_NEAR(p(p.t1(), 1)[0], v1_, 1e-12 * std::max(1.0, std::abs(v1_)));
  for (int k = 1; k < p.pieces(); ++k) {
    const double b = p.breaks()[k];
    for (int d = 0; d <= 1; ++d) {
      // value of the left piece at its end vs the right piece at its start
      const double T = b - p.breaks()[k - 1];
      const double c0 = p.coefficient(k - 1, 0, 0), c1 = p.coefficient(k - 1, 0, 1), c2 = p.coefficient(k - 1, 0, 2);
      const double from_left = d == 0 ? c0 + c1 * T + c2 * T * T : c1 + 2 * c2 * T;
      EXPECT_NEAR(from_left, p.coefficient(k, 0, d), 1e-11) << "break " << k << " derivative " << d;
    }
  }
}

}  // namespace

TEST(Trapezoidal, DurationAndAccelerationTimeZeroVelocities) {
  // Report 1.2: ac = h / (tc T - tc^2), vc = ac tc.
  TrapezoidalRequest r;
  r.duration = 10.0, r.tc = 2.0;
  const auto p = plan(0.0, 10.0, r);
  check_ends(p, 0.0, 10.0, 0.0, 0.0);
  const double ac = 10.0 / (2.0 * 10.0 - 4.0);
  EXPECT_NEAR(p(1.0, 2)[0], ac, 1e-12);
  EXPECT_NEAR(p(5.0, 1)[0], ac * 2.0, 1e-12);
  EXPECT_NEAR(p(9.0, 2)[0], -ac, 1e-12);
}

TEST(Trapezoidal, DurationAndAccelerationNonzeroVelocitiesMatchesBM) {
  // B&M (3.16): vc = (v0 + v1 + a T - sqrt(a^2 T^2 - 4 a h + 2 a (v0 + v1) T - (v0 - v1)^2)) / 2.
  const double h = 10.0, T = 8.0, a = 0.5, v0 = 1.0, vf = 0.5;
  TrapezoidalRequest r;
  r.duration = T, r.amax = vec(a), r.v0 = vec(v0), r.v1 = vec(vf);
  const auto p = plan(0.0, h, r);
  check_ends(p, 0.0, h, v0, vf);
  const double vc =
      0.5 * (v0 + vf + a * T - std::sqrt(a * a * T * T - 4 * a * h + 2 * a * (v0 + vf) * T - (v0 - vf) * (v0 - vf)));
  EXPECT_NEAR(p(4.0, 1)[0], vc, 1e-12);
  EXPECT_NEAR(p.breaks()[1], (vc - v0) / a, 1e-12);
}

TEST(Trapezoidal, MinimumTimeWithNonzeroVelocitiesAndSignFlip) {
  // Report Figure 1.14: q0 = 5, q1 = -5, v0 = -3, v1 = 2, vmax = 4, amax = 3.
  TrapezoidalRequest r;
  r.amax = vec(3.0), r.vmax = vec(4.0), r.v0 = vec(-3.0), r.v1 = vec(2.0);
  const auto p = plan(5.0, -5.0, r);
  check_ends(p, 5.0, -5.0, -3.0, 2.0);
  // Planning frame h = 10, v0 = 3, v1 = -2 (ERRATA: the general duration formula).
  const double T = 10.0 / 4.0 + 4.0 / 6.0 * std::pow(1 - 3.0 / 4.0, 2) + 4.0 / 6.0 * std::pow(1 + 2.0 / 4.0, 2);
  EXPECT_NEAR(p.duration(), T, 1e-12);
  EXPECT_NEAR(p(1.0, 1)[0], -4.0, 1e-12);
}

TEST(Trapezoidal, TriangularWhenVmaxNotReached) {
  TrapezoidalRequest r;
  r.amax = vec(2.0), r.vmax = vec(10.0);
  const auto p = plan(1.0, 9.0, r);
  check_ends(p, 1.0, 9.0, 0.0, 0.0);
  EXPECT_NEAR(p.duration(), 2.0 * std::sqrt(8.0 / 2.0), 1e-12);
  EXPECT_EQ(p.pieces(), 2);
}

TEST(Trapezoidal, InfeasibleRequestsNameTheLimit) {
  TrapezoidalRequest r;
  r.duration = 2.0, r.amax = vec(1.0);
  try {
    plan(0.0, 10.0, r);
    FAIL() << "expected Infeasible";
  } catch (const rvc::Infeasible& e) {
    EXPECT_NE(std::string(e.what()).find("minimum 10"), std::string::npos) << e.what();  // 4h/T^2
  }
  TrapezoidalRequest t;
  t.duration = 2.0, t.tc = 1.5;
  EXPECT_THROW(plan(0.0, 1.0, t), rvc::Infeasible);
  TrapezoidalRequest v;
  v.duration = 10.0, v.vmax = vec(0.5);
  EXPECT_THROW(plan(0.0, 10.0, v), rvc::Infeasible);
  v.vmax = vec(2.5);
  EXPECT_THROW(plan(0.0, 10.0, v), rvc::Infeasible);
  TrapezoidalRequest bad;
  bad.duration = 2.0;
  EXPECT_THROW(plan(0.0, 1.0, bad), rvc::InvalidInput);
  bad.amax = vec(-1.0);
  EXPECT_THROW(plan(0.0, 1.0, bad), rvc::InvalidInput);
}

TEST(Trapezoidal, SeededCampaignRespectsLimits) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> pos(-10, 10), lim(0.1, 5), frac(-1, 1);
  int planned = 0;
  for (int n = 0; n < 3000; ++n) {
    const double q0 = pos(rng), q1 = pos(rng), a = lim(rng), vm = lim(rng);
    const double v0 = frac(rng) * vm, vf = frac(rng) * vm;
    TrapezoidalRequest r;
    r.amax = vec(a), r.vmax = vec(vm), r.v0 = vec(v0), r.v1 = vec(vf);
    try {
      const auto p = plan(q0, q1, r);
      ++planned;
      check_ends(p, q0, q1, v0, vf);
      for (int i = 0; i <= 50; ++i) {
        const double t = p.t0() + p.duration() * i / 50.0;
        ASSERT_LE(std::abs(p(t, 1)[0]), vm * (1 + 1e-9));
        ASSERT_LE(std::abs(p(t, 2)[0]), a * (1 + 1e-9));
      }
    } catch (const rvc::Infeasible&) {
      // |v0^2 - v1^2| > 2 a h: checked below
      const double h = std::abs(q1 - q0);
      EXPECT_LT(h * a, 0.5 * std::abs(v0 * v0 - vf * vf) + 1e-9);
    }
  }
  EXPECT_GT(planned, 1000);
}

TEST(MultipointTrapezoidal, PassesWaypointsSynchronised) {
  Eigen::MatrixXd q(4, 2);
  q << 0, 0, 3, -1, 8, 2, 6, 2;
  const auto p = multipoint_trapezoidal(q, Eigen::Vector2d(2, 1), Eigen::Vector2d(2, 1.5), Eigen::Vector2d::Zero(),
                                        Eigen::Vector2d::Zero(), true);
  EXPECT_EQ(p.dof(), 2);
  // Each waypoint is reached by both axes at the same break time.
  int found = 0;
  for (double b : p.breaks()) {
    const Eigen::VectorXd x = p(b);
    for (int k = 0; k < 4; ++k)
      if ((x - q.row(k).transpose()).norm() < 1e-9) ++found;
  }
  EXPECT_GE(found, 4);
}
