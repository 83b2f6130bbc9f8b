// Voxel fusion against a direct grouping, and its limits.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "rvc/camera/fusion.hpp"
#include "rvc/error.hpp"

namespace c = rvc::camera;

TEST(Fusion, MeansPerVoxelMatchADirectGrouping) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const std::size_t n = 2000;
  const double voxel = 0.25;
  std::vector<double> P(3 * n), N(3 * n);
  std::vector<std::uint8_t> C(3 * n);
  for (std::size_t i = 0; i < 3 * n; ++i) {
    P[i] = U(rng);
    N[i] = U(rng);
    C[i] = static_cast<std::uint8_t>(rng() % 256);
  }
  std::map<std::tuple<long, long, long>, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < n; ++i)
    groups[{std::lround(std::floor(P[3 * i] / voxel)), std::lround(std::floor(P[3 * i + 1] / voxel)),
            std::lround(std::floor(P[3 * i + 2] / voxel))}]
        .push_back(i);
  const c::FusedCloud f = c::fuse_voxels(P.data(), N.data(), C.data(), n, voxel);
  ASSERT_EQ(f.points.size(), 3 * groups.size());
  std::size_t k = 0;
  for (const auto& [cell, members] : groups) {  // std::map orders the cells as the key does
    double p[3] = {0, 0, 0}, q[3] = {0, 0, 0}, col[3] = {0, 0, 0};
    for (std::size_t i : members)
      for (int a = 0; a < 3; ++a) p[a] += P[3 * i + a], q[a] += N[3 * i + a], col[a] += C[3 * i + a];
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(f.points[3 * k + a], p[a] / members.size(), 1e-12);
      EXPECT_NEAR(f.normals[3 * k + a], q[a] / len, 1e-12);
      EXPECT_NEAR(f.colors[3 * k + a], col[a] / members.size(), 0.5 + 1e-9);
    }
    ++k;
  }
}

TEST(Fusion, RejectsGridsBeyondA63BitKeyAndBadVoxels) {
  const double P[6] = {0, 0, 0, 1e6, 1e6, 1e6}, N[6] = {0, 0, 1, 0, 0, 1};
  // 1e6 cells per axis: 1e18 keys fit in 63 bits; 1e9 per axis (1e27) do not.
  EXPECT_EQ(c::fuse_voxels(P, N, nullptr, 2, 1.0).points.size(), 6u);
  EXPECT_THROW(c::fuse_voxels(P, N, nullptr, 2, 1e-3), rvc::InvalidInput);
  const double far[3] = {1e300, 0, 0};
  EXPECT_THROW(c::fuse_voxels(far, N, nullptr, 1, 1.0), rvc::InvalidInput);
  const double nan[3] = {NAN, 0, 0};
  EXPECT_THROW(c::fuse_voxels(nan, N, nullptr, 1, 1.0), rvc::InvalidInput);
  EXPECT_THROW(c::fuse_voxels(P, N, nullptr, 2, 0.0), rvc::InvalidInput);
  EXPECT_THROW(c::fuse_voxels(P, N, nullptr, 2, INFINITY), rvc::InvalidInput);
  EXPECT_TRUE(c::fuse_voxels(P, N, nullptr, 0, 1.0).points.empty());
}
