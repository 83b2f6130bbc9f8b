// Tests of rvc/vision/fitting.hpp.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/vision/fitting.hpp"

using namespace rvc::vision;

TEST(Ransac, PlaneWithOutliersAndLine) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0, 0.001);
  std::vector<double> p;
  for (int i = 0; i < 7000; ++i) p.insert(p.end(), {u(rng), u(rng), 0.5 + 0.2 * u(rng) * 0 + g(rng)});
  for (int i = 0; i < 3000; ++i) p.insert(p.end(), {u(rng), u(rng), u(rng)});
  RansacOptions o;
  o.threshold = 0.004;
  const Plane pl = fit_plane(p.data(), p.size() / 3, o);
  EXPECT_LT(std::acos(std::min(1.0, std::fabs(pl.normal.z()))) * 180 / M_PI, 0.01);
  EXPECT_NEAR(pl.d, 0.5, 1e-3);  // normal (0, 0, -1) faces the origin: -z + 0.5 = 0
  EXPECT_LT(pl.normal.z(), 0);
  EXPECT_GE(pl.inliers.size(), 6900u);
  const Plane again = fit_plane(p.data(), p.size() / 3, o);
  EXPECT_EQ(again.inliers, pl.inliers);
  EXPECT_EQ(again.normal, pl.normal);

  std::vector<double> q;
  for (int i = 0; i < 500; ++i) {
    const double s = u(rng);
    q.insert(q.end(), {s, 2 * s + g(rng), -s + g(rng)});
  }
  for (int i = 0; i < 200; ++i) q.insert(q.end(), {u(rng), u(rng), u(rng)});
  const Line l = fit_line(q.data(), q.size() / 3, o);
  const Eigen::Vector3d truth = Eigen::Vector3d(1, 2, -1).normalized();
  EXPECT_GT(std::fabs(l.direction.dot(truth)), std::cos(0.2 * M_PI / 180));
  EXPECT_THROW(fit_plane(p.data(), 2, o), rvc::InvalidInput);
  o.threshold = -1;
  EXPECT_THROW(fit_plane(p.data(), 100, o), rvc::InvalidInput);
}
