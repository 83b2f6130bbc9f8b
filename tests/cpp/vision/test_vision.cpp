// The vision core in C++: closed forms and independent computations as oracles.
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
#include "rvc/vision/io.hpp"
#include "rvc/vision/mesh.hpp"
#include "rvc/vision/pca.hpp"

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
  for (std::size_t i = 0; i < d.size(); ++i) mm[i] = std::isfinite(d[i]) ? static_cast<std::uint16_t>(std::lround(d[i] * 1000)) : 0;
  std::vector<float> xyz2(xyz.size());
  std::vector<std::uint8_t> valid2(d.size());
  back_project(mm.data(), H, W, W, kK, {0.5, 2.0, 0.001}, xyz2.data(), valid2.data());
  for (std::size_t i = 0; i < d.size(); ++i)
    if (valid[i]) EXPECT_NEAR(xyz2[3 * i + 2], xyz[3 * i + 2], 6e-4);
}

TEST(BackProject, BadInputThrows) {
  std::vector<float> d(4, 1.0f), xyz(12);
  std::vector<std::uint8_t> valid(4);
  EXPECT_THROW(back_project(d.data(), 2, 2, 2, Intrinsics{0, 1, 0, 0}, {}, xyz.data(), valid.data()), rvc::InvalidInput);
  EXPECT_THROW(back_project(d.data(), 2, 2, 2, kK, {2.0, 1.0, 1.0}, xyz.data(), valid.data()), rvc::InvalidInput);
  EXPECT_THROW(back_project(d.data(), 0, 2, 2, kK, {}, xyz.data(), valid.data()), rvc::InvalidInput);
}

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
  EXPECT_NEAR(pl.d, 0.5, 1e-3);       // normal (0, 0, -1) faces the origin: -z + 0.5 = 0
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
    EXPECT_TRUE((std::fabs(u - 20) < 1e-6 || std::fabs(u - 60) < 1e-6) && (std::fabs(v - 10) < 1e-6 || std::fabs(v - 40) < 1e-6))
        << u << ", " << v;
  }
  std::vector<std::int32_t> labels(H * W);
  EXPECT_EQ(label(mask.data(), H, W, 8, labels.data()), 1);
}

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
