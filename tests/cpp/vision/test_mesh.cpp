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
#include "slanted_depth.hpp"

using namespace rvc::vision;

using test_scene::kK;
using test_scene::slanted_depth;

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
