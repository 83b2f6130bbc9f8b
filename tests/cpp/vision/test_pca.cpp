// Tests of rvc/vision/pca.hpp.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/vision/pca.hpp"

using namespace rvc::vision;

TEST(Pca, MatchesTwoPassCovarianceAndSignRule) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  std::exponential_distribution<double> e(1.0);
  const std::size_t n = 300000;  // above the threaded size
  std::vector<double> p(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    p[3 * i] = 0.3 * g(rng) + 0.1 * e(rng) + 50;
    p[3 * i + 1] = 0.1 * g(rng) + 0.05 * e(rng) - 20;
    p[3 * i + 2] = 0.02 * g(rng) + 0.01 * e(rng) + 3;
  }
  Frame f = canonical_frame(p.data(), n);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) mean += Eigen::Map<Eigen::Vector3d>(&p[3 * i]);
  mean /= n;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = Eigen::Map<Eigen::Vector3d>(&p[3 * i]) - mean;
    C += d * d.transpose();
  }
  C /= n;
  EXPECT_LT((f.centroid - mean).norm(), 1e-12);
  EXPECT_LT((f.covariance - C).norm(), 1e-12 * C.norm());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.eigenvalues[k], eig.eigenvalues()[2 - k], 1e-12 * eig.eigenvalues()[2 - k]);
  EXPECT_NEAR(f.axes.determinant(), 1.0, 1e-12);
  EXPECT_GT(f.skewness[0], 0);
  EXPECT_GT(f.skewness[1], 0);
  EXPECT_GT(f.axes(0, 0), 0.99);  // the heavier tail of x is +x
}
