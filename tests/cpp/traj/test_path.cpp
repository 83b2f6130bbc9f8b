#include <gtest/gtest.h>

#include <cmath>

#include "rvc/error.hpp"
#include "rvc/traj/path.hpp"
#include "rvc/traj/trapezoidal.hpp"

using namespace rvc::traj;
using Eigen::Vector3d;

TEST(Path, UnitSpeedAndContinuityOfABlendedPolyline) {
  const Path sharp({line({0, 0, 0}, {1, 0, 0}), line({1, 0, 0}, {1, 1, 0}), line({1, 1, 0}, {1, 1, 1})});
  const Path p = sharp.blended(0.2);
  ASSERT_EQ(p.segments().size(), 5u);
  EXPECT_NEAR(p.length(), 3.0 - 4 * 0.2 + 2 * 0.2 * M_PI / 2, 1e-14);
  std::vector<double> s(200);
  for (int i = 0; i < 200; ++i) s[i] = p.length() * i / 199.0;
  std::vector<double> d0(600), d1(600), d2(600), d3(600), F(1800);
  double* d[4] = {d0.data(), d1.data(), d2.data(), d3.data()};
  p.evaluate(s.data(), s.size(), d, F.data());
  for (int i = 0; i < 200; ++i) {
    EXPECT_NEAR(Eigen::Map<Vector3d>(&d1[3 * i]).norm(), 1.0, 1e-12);
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(&F[9 * i]);
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  }
  for (std::size_t k = 1; k < p.segments().size(); ++k)
    EXPECT_LT((p.segments()[k].start() - p.segments()[k - 1].end()).norm(), 1e-12) << k;
}

TEST(Path, RejectsGapsAndBadGeometry) {
  EXPECT_THROW(Path({line({0, 0, 0}, {1, 0, 0}), line({1, 0.5, 0}, {2, 0, 0})}), rvc::InvalidInput);
  EXPECT_THROW(line({1, 1, 1}, {1, 1, 1}), rvc::InvalidInput);
  EXPECT_THROW(arc({0, 0, 0}, {1, 0, 0}, {1, 0, 0}, 1.0), rvc::InvalidInput);
  EXPECT_THROW(arc_through({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), rvc::InvalidInput);
  EXPECT_THROW(sphere_path({0, 0, 0}, 1.0, {{1, 0, 0}, {-1, 0, 0}}), rvc::InvalidInput);
  EXPECT_THROW(sphere_path({0, 0, 0}, 1.0, {{1, 0, 0}, {0, 2, 0}}), rvc::InvalidInput);
}

TEST(CartesianTrajectory, SphereFramePointsToTheCentre) {
  const Vector3d c(0.2, -0.1, 0.4);
  const double R = 0.7;
  const Path g = sphere_path(c, R, {c + R * Vector3d(1, 0, 0), c + R * Vector3d(0, 1, 0), c + R * Vector3d(0, 0, 1)});
  EXPECT_NEAR(g.length(), R * M_PI, 1e-12);  // two quarter great circles
  TrapezoidalRequest r;
  r.amax = Eigen::VectorXd::Constant(1, 1.0);
  r.vmax = Eigen::VectorXd::Constant(1, 0.5);
  const CartesianTrajectory ct(g, trapezoidal(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, g.length()), r),
                               Orientation::Normal);
  std::vector<double> t(101), p(303), Rm(909);
  for (int i = 0; i <= 100; ++i) t[i] = ct.timing().t1() * i / 100.0;
  ct.sample(t.data(), t.size(), nullptr, p.data(), nullptr, nullptr, nullptr, Rm.data(), nullptr);
  for (int i = 0; i <= 100; ++i) {
    const Vector3d pi = Eigen::Map<Vector3d>(&p[3 * i]);
    const Vector3d z(Rm[9 * i + 2], Rm[9 * i + 5], Rm[9 * i + 8]);
    EXPECT_NEAR((pi - c).norm(), R, 1e-12);
    EXPECT_NEAR((z - (c - pi) / R).norm(), 0.0, 1e-12);
  }
}
