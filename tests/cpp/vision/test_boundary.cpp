// Tests of rvc/vision/boundary.hpp.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/vision/boundary.hpp"
#include "rvc/vision/cloud.hpp"
#include "rvc/vision/fitting.hpp"
#include "slanted_depth.hpp"

using namespace rvc::vision;

using test_scene::kK;

TEST(Boundary, SquareMaskCorners) {
  // A fronto-parallel plane at z = 1 with a square mask: the corners are the outer pixels'.
  const int H = 60, W = 80;
  std::vector<float> d(H * W, 1.0f), xyz(3 * H * W);
  std::vector<std::uint8_t> valid(H * W), mask(H * W, 0);
  back_project(d.data(), H, W, W, kK, {}, xyz.data(), valid.data());
  for (int v = 10; v <= 40; ++v)
    for (int u = 20; u <= 60; ++u) mask[v * W + u] = 1;
  BoundaryOptions o;
  o.line_threshold = 0.001;
  const Boundary b = fit_boundary(xyz.data(), valid.data(), mask.data(), H, W, std::nullopt, o);
  ASSERT_EQ(b.corners.size(), 4u);
  for (const Eigen::Vector3d& c : b.corners) {
    const double u = c.x() * kK.fx / c.z() + kK.cx, v = c.y() * kK.fy / c.z() + kK.cy;
    EXPECT_TRUE((std::fabs(u - 20) < 1e-6 || std::fabs(u - 60) < 1e-6) &&
                (std::fabs(v - 10) < 1e-6 || std::fabs(v - 40) < 1e-6))
        << u << ", " << v;
  }
}
