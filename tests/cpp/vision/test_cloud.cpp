// Tests of rvc/vision/cloud.hpp.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/vision/cloud.hpp"
#include "slanted_depth.hpp"

using namespace rvc::vision;

using test_scene::kK;
using test_scene::slanted_depth;

TEST(BackProject, ClosedFormAndRange) {
  const int H = 48, W = 64;
  std::vector<float> d = slanted_depth(H, W);
  d[5] = 0.0f;
  d[7] = NAN;
  d[9] = 5.0f;
  std::vector<float> xyz(3 * d.size());
  std::vector<std::uint8_t> valid(d.size());
  const std::size_t n = back_project(d.data(), H, W, W, kK, {0.5, 2.0, 1.0}, xyz.data(), valid.data());
  EXPECT_EQ(n, d.size() - 3);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::size_t i = v * W + u;
      if (!valid[i]) continue;
      const double z = d[i];
      EXPECT_NEAR(xyz[3 * i], (u - kK.cx) * z / kK.fx, 1e-6);
      EXPECT_NEAR(xyz[3 * i + 1], (v - kK.cy) * z / kK.fy, 1e-6);
      EXPECT_FLOAT_EQ(xyz[3 * i + 2], d[i]);
    }
  EXPECT_FALSE(valid[5] || valid[7] || valid[9]);
  // Millimetres as uint16 give the same cloud.
  std::vector<std::uint16_t> mm(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    mm[i] = std::isfinite(d[i]) ? static_cast<std::uint16_t>(std::lround(d[i] * 1000)) : 0;
  std::vector<float> xyz2(xyz.size());
  std::vector<std::uint8_t> valid2(d.size());
  back_project(mm.data(), H, W, W, kK, {0.5, 2.0, 0.001}, xyz2.data(), valid2.data());
  for (std::size_t i = 0; i < d.size(); ++i)
    if (valid[i]) EXPECT_NEAR(xyz2[3 * i + 2], xyz[3 * i + 2], 6e-4);
}

TEST(BackProject, BadInputThrows) {
  std::vector<float> d(4, 1.0f), xyz(12);
  std::vector<std::uint8_t> valid(4);
  EXPECT_THROW(back_project(d.data(), 2, 2, 2, Intrinsics{0, 1, 0, 0}, {}, xyz.data(), valid.data()),
               rvc::InvalidInput);
  EXPECT_THROW(back_project(d.data(), 2, 2, 2, kK, {2.0, 1.0, 1.0}, xyz.data(), valid.data()), rvc::InvalidInput);
  EXPECT_THROW(back_project(d.data(), 0, 2, 2, kK, {}, xyz.data(), valid.data()), rvc::InvalidInput);
}

TEST(OrganizedNormals, PlaneNormalsFaceTheCameraAndBordersAreNaN) {
  // The plane z = 2 - 0.5 x seen by kK: its normal (0.5, 0, 1)/|.| turned towards the camera.
  const int H = 24, W = 32;
  std::vector<float> xyz(3 * H * W);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const double xn = (u - kK.cx) / kK.fx, yn = (v - kK.cy) / kK.fy;
      const double z = 2.0 / (1.0 + 0.5 * xn);
      float* p = &xyz[3 * (v * W + u)];
      p[0] = static_cast<float>(xn * z), p[1] = static_cast<float>(yn * z), p[2] = static_cast<float>(z);
    }
  for (int k = 0; k < 3; ++k) xyz[3 * (10 * W + 10) + k] = NAN;  // a hole: it and its four neighbours lose their normal
  std::vector<double> n(3 * H * W);
  organized_normals(xyz.data(), H, W, n.data());
  const double len = std::sqrt(1.25);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const double* q = &n[3 * (v * W + u)];
      const bool border = u == 0 || v == 0 || u == W - 1 || v == H - 1;
      const bool next_to_hole = (std::abs(u - 10) + std::abs(v - 10)) <= 1;  // or the hole itself
      if (border || next_to_hole) {
        EXPECT_TRUE(std::isnan(q[0])) << u << ", " << v;
        continue;
      }
      EXPECT_NEAR(q[0], -0.5 / len, 1e-4);
      EXPECT_NEAR(q[1], 0.0, 1e-4);
      EXPECT_NEAR(q[2], -1.0 / len, 1e-4);
    }
  EXPECT_THROW(organized_normals(xyz.data(), 0, W, n.data()), rvc::InvalidInput);
}
