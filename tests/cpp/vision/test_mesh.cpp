// Tests of rvc/vision/mesh.hpp.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/vision/cloud.hpp"
#include "rvc/vision/mesh.hpp"

using namespace rvc::vision;

namespace {

const Intrinsics kK{300.0, 310.0, 31.5, 23.5};

std::vector<float> slanted_depth(int H, int W) {
  std::vector<float> d(static_cast<std::size_t>(H) * W);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) d[v * W + u] = 1.0f + 0.002f * u + 0.001f * v;
  return d;
}

}  // namespace

TEST(Mesh, TwoTrianglesPerCellAndNoneOnHoles) {
  const int H = 30, W = 40;
  std::vector<float> d = slanted_depth(H, W);
  std::vector<float> xyz(3 * d.size());
  std::vector<std::uint8_t> valid(d.size());
  back_project(d.data(), H, W, W, kK, {}, xyz.data(), valid.data());
  Mesh m = mesh_from_organized(xyz.data(), valid.data(), H, W);
  EXPECT_EQ(m.face_count(), 2u * (H - 1) * (W - 1));
  valid[10 * W + 10] = 0;  // a hole removes the 6 triangles of its 4 cells... except the 4 regained
  Mesh h = mesh_from_organized(xyz.data(), valid.data(), H, W);
  // Each of the 4 cells around the hole keeps 1 triangle of 2.
  EXPECT_EQ(h.face_count(), m.face_count() - 4);
  for (std::size_t f = 0; f < h.faces.size(); ++f) EXPECT_NE(h.pixel[h.faces[f]], 10 * W + 10);
}
