// A depth image of a box on a table, seen by a pinhole camera: cloud, mesh, table plane,
// the box's top face, its canonical frame and corners.
#include <cmath>
#include <cstdio>
#include <vector>

#include "rvc/vision/boundary.hpp"
#include "rvc/vision/cloud.hpp"
#include "rvc/vision/fitting.hpp"
#include "rvc/vision/mesh.hpp"
#include "rvc/vision/pca.hpp"

int main() {
  using namespace rvc::vision;
  const int H = 240, W = 320;
  const Intrinsics K{260, 260, (W - 1) / 2.0, (H - 1) / 2.0};
  // Camera looking straight down at a table 1 m away; a 0.2 x 0.12 m box 0.1 m tall.
  std::vector<float> depth(H * W);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const double xr = (u - K.cx) / K.fx, yr = (v - K.cy) / K.fy;
      const double z = 0.9;  // top of the box
      const double x = xr * z, y = yr * z;
      const bool box = std::fabs(x - 0.05) <= 0.10 && std::fabs(y + 0.02) <= 0.06;
      depth[v * W + u] = static_cast<float>(box ? 0.9 : 1.0);
    }
  std::vector<float> xyz(3 * H * W);
  std::vector<std::uint8_t> valid(H * W);
  const std::size_t n = back_project(depth.data(), H, W, W, K, {0.3, 1.5, 1.0}, xyz.data(), valid.data());
  const Mesh mesh = mesh_from_organized(xyz.data(), valid.data(), H, W);
  std::vector<double> pts(3 * n);
  std::vector<std::int64_t> pix(n);
  gather_valid(xyz.data(), valid.data(), H * W, pts.data(), pix.data());
  RansacOptions o;
  o.threshold = 0.005;
  const auto planes = fit_planes(pts.data(), n, 2, 500, o);
  std::printf("cloud: %zu points; mesh: %zu vertices, %zu faces\n", n, mesh.vertex_count(), mesh.face_count());
  for (const Plane& p : planes)
    std::printf("plane: normal (%.4f, %.4f, %.4f), d = %.4f, %zu inliers\n", p.normal.x(), p.normal.y(), p.normal.z(),
                p.d, p.inliers.size());
  if (planes.size() < 2) return 1;
  const Plane& top = planes[0].d < planes[1].d ? planes[0] : planes[1];
  std::vector<std::uint8_t> mask(H * W, 0);
  std::vector<double> face;
  for (std::int64_t i : top.inliers) {
    mask[pix[i]] = 1;
    face.insert(face.end(), {pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]});
  }
  const Frame f = canonical_frame(face.data(), face.size() / 3);
  std::printf("top face: centroid (%.4f, %.4f, %.4f), main axis (%.4f, %.4f, %.4f)\n", f.centroid.x(), f.centroid.y(),
              f.centroid.z(), f.axes(0, 0), f.axes(1, 0), f.axes(2, 0));
  const Boundary b = fit_boundary(xyz.data(), valid.data(), mask.data(), H, W, top, {});
  std::printf("boundary: %zu sides, %zu corners\n", b.lines.size(), b.corners.size());
  for (const auto& c : b.corners) std::printf("  corner (%.4f, %.4f, %.4f)\n", c.x(), c.y(), c.z());
  return b.corners.size() == 4 ? 0 : 1;
}
