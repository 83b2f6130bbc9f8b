// The rasteriser: depth of a plane against the ray-plane intersection, colours, occlusion,
// bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "rvc/camera/render.hpp"
#include "rvc/error.hpp"

namespace v = rvc::camera;

namespace {

struct Quad {
  std::vector<double> V;
  std::vector<std::int64_t> F{0, 1, 2, 0, 2, 3};
  std::vector<std::uint8_t> colors;
  Quad(double half, double z, std::uint8_t r, std::uint8_t g, std::uint8_t b)
      : V{-half, -half, z, half, -half, z, half, half, z, -half, half, z} {
    for (int i = 0; i < 4; ++i) colors.insert(colors.end(), {r, g, b});
  }
  v::MeshView view() const {
    v::MeshView m;
    m.vertices = V.data();
    m.vertex_count = 4;
    m.faces = F.data();
    m.face_count = 2;
    m.colors = colors.data();
    return m;
  }
};

}  // namespace

TEST(Render, DepthOfATiltedPlaneIsTheRayIntersection) {
  const Quad q(3.0, 0.0, 200, 200, 200);
  const v::Intrinsics K{300, 300, 79.5, 59.5};
  v::Pose pose;
  pose.R = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 0.4, 0).normalized()).toRotationMatrix();
  pose.t = Eigen::Vector3d(0.1, -0.2, 2.0);
  v::RenderOptions o;
  o.width = 160;
  o.height = 120;
  std::vector<std::uint8_t> img(160 * 120 * 3);
  std::vector<float> depth(160 * 120);
  v::render_mesh(q.view(), K, pose, o, img.data(), depth.data());
  const Eigen::Vector3d n = pose.R.col(2);  // the plane's normal z in camera coordinates
  const double d = n.dot(pose.t);
  int hits = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) {
      const float z = depth[y * 160 + x];
      if (!std::isfinite(z)) continue;
      ++hits;
      const Eigen::Vector3d ray((x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.0);
      EXPECT_NEAR(z, d / n.dot(ray), 1e-6 * z);
    }
  EXPECT_GT(hits, 160 * 120 / 2);
}

TEST(Render, TheNearerSurfaceWins) {
  Quad far(1.0, 0.0, 255, 0, 0), near(0.3, 0.5, 0, 0, 255);
  for (std::size_t i = 0; i < near.F.size(); ++i) near.F[i] += 4;
  std::vector<double> V = far.V;
  V.insert(V.end(), near.V.begin(), near.V.end());
  std::vector<std::int64_t> F = far.F;
  F.insert(F.end(), near.F.begin(), near.F.end());
  std::vector<std::uint8_t> C = far.colors;
  C.insert(C.end(), near.colors.begin(), near.colors.end());
  v::MeshView m;
  m.vertices = V.data();
  m.vertex_count = 8;
  m.faces = F.data();
  m.face_count = 4;
  m.colors = C.data();
  v::Pose pose;
  pose.R = Eigen::Vector3d(1, -1, -1).asDiagonal();  // looking down the world z axis
  pose.t = Eigen::Vector3d(0, 0, 2.0);
  v::RenderOptions o;
  o.width = 64;
  o.height = 48;
  o.ambient = 1.0;
  std::vector<std::uint8_t> img(64 * 48 * 3);
  std::vector<float> depth(64 * 48);
  v::render_mesh(m, v::Intrinsics{60, 60, 31.5, 23.5}, pose, o, img.data(), depth.data());
  const int c = 24 * 64 + 32;
  EXPECT_EQ(img[3 * c], 0);
  EXPECT_EQ(img[3 * c + 2], 255);
  EXPECT_NEAR(depth[c], 1.5, 1e-6);
  EXPECT_EQ(img[3 * (24 * 64 + 8)], 255);  // the far quad around it
}

TEST(Render, RejectsBadMeshes) {
  Quad q(1.0, 0.0, 1, 2, 3);
  q.F[4] = 9;
  std::vector<std::uint8_t> img(16 * 16 * 3);
  v::RenderOptions o;
  o.width = o.height = 16;
  v::Pose pose;
  pose.t = Eigen::Vector3d(0, 0, 3);
  EXPECT_THROW(v::render_mesh(q.view(), v::Intrinsics{10, 10, 8, 8}, pose, o, img.data(), nullptr), rvc::InvalidInput);
  const Quad ok(1.0, 0.0, 1, 2, 3);
  o.supersample = 0;
  EXPECT_THROW(v::render_mesh(ok.view(), v::Intrinsics{10, 10, 8, 8}, pose, o, img.data(), nullptr), rvc::InvalidInput);
}
