// Tests of rvc/vision/io.hpp.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/vision/io.hpp"

using namespace rvc::vision;

TEST(Io, CloudAndMeshRoundTrip) {
  CloudData c;
  c.points = {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.5f};
  c.colors = {255, 0, 0, 0, 255, 0, 0, 0, 255};
  const std::string base = testing::TempDir() + "rvc_io_test";
  for (const char* ext : {".ply", ".pcd"}) {
    write_cloud(base + ext, c, true);
    const CloudData r = read_cloud(base + ext);
    EXPECT_EQ(r.points, c.points);
    EXPECT_EQ(r.colors, c.colors);
    std::remove((base + ext).c_str());
  }
  MeshData m;
  m.vertices = c.points;
  m.faces = {0, 1, 2};
  for (const char* ext : {".ply", ".obj"}) {
    write_mesh(base + "_mesh" + ext, m, false);
    const MeshData r = read_mesh(base + "_mesh" + ext);
    EXPECT_EQ(r.faces, m.faces);
    ASSERT_EQ(r.vertices.size(), m.vertices.size());
    for (std::size_t i = 0; i < r.vertices.size(); ++i) EXPECT_NEAR(r.vertices[i], m.vertices[i], 1e-7);
    std::remove((base + "_mesh" + ext).c_str());
  }
  EXPECT_THROW(read_cloud(base + "_missing.ply"), rvc::InvalidInput);
}
