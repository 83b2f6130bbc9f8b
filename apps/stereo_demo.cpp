// Dense depth from calibrated views: a textured plane seen by three cameras, depth maps
// of the first from the two pairs (rectified, SGBM), kept where they agree, compared with
// the ray-plane intersection; then a Poisson mesh of the back-projected points.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "rvc/camera/render.hpp"
#include "rvc/camera/stereo.hpp"
#include "rvc/camera/surface.hpp"

namespace v = rvc::camera;

v::Pose look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  v::Pose p;
  p.R.row(0) = x.transpose();
  p.R.row(1) = y.transpose();
  p.R.row(2) = z.transpose();
  p.t = -p.R * eye;
  return p;
}

int main() {
  // A 0.6 m square in the plane z = 0 with a random-blob texture.
  const int T = 512;
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<std::uint8_t> tex(T * T * 3);
  std::vector<double> noise(T * T);
  for (auto& n : noise) n = U(g);
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      double s = 0;  // a little smoothing so that the texture survives resampling
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) s += noise[std::clamp(y + dy, 0, T - 1) * T + std::clamp(x + dx, 0, T - 1)];
      const auto c = static_cast<std::uint8_t>(std::lround(255 * s / 9));
      for (int ch = 0; ch < 3; ++ch) tex[3 * (y * T + x) + ch] = c;
    }
  const double V[] = {-0.3, 0.3, 0, 0.3, 0.3, 0, 0.3, -0.3, 0, -0.3, -0.3, 0};
  const std::int64_t F[] = {0, 1, 2, 0, 2, 3};
  const double UV[] = {0, 0, 1, 0, 1, 1, 0, 1};
  v::MeshView mesh;
  mesh.vertices = V;
  mesh.vertex_count = 4;
  mesh.faces = F;
  mesh.face_count = 2;
  mesh.uv = UV;
  mesh.texture = tex.data();
  mesh.tex_width = mesh.tex_height = T;
  const v::Intrinsics K{500, 500, 319.5, 239.5};
  v::RenderOptions ro;
  ro.ambient = 1.0;
  const int W = 640, H = 480;
  std::vector<std::vector<std::uint8_t>> grey(3, std::vector<std::uint8_t>(W * H));
  std::vector<v::Pose> poses;
  for (int k = 0; k < 3; ++k) {
    const double a = 0.25 * (k == 2 ? -1 : k);
    poses.push_back(look_at(Eigen::Vector3d(0.6 * std::sin(a), -0.6 * std::cos(a), 0.55), Eigen::Vector3d::Zero()));
    std::vector<std::uint8_t> rgb(W * H * 3);
    v::render_mesh(mesh, K, poses[k], ro, rgb.data(), nullptr);
    for (int i = 0; i < W * H; ++i) grey[k][i] = rgb[3 * i];
  }
  v::StereoOptions so;
  so.zmin = 0.5;
  so.zmax = 1.4;
  std::vector<float> d1(W * H), d2(W * H), d(W * H);
  v::pair_depth({grey[0].data(), W, H, K, poses[0]}, {grey[1].data(), W, H, K, poses[1]}, so, d1.data());
  v::pair_depth({grey[0].data(), W, H, K, poses[0]}, {grey[2].data(), W, H, K, poses[2]}, so, d2.data());
  const int kept = v::consistent_depth(d1.data(), d2.data(), W * H, 0.01, d.data());
  // Truth: the ray of each pixel meets the plane z = 0.
  const Eigen::Vector3d n = poses[0].R.col(2);
  const double dist = n.dot(poses[0].t);
  std::vector<double> rel, pts, normals;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float z = d[y * W + x];
      if (!std::isfinite(z)) continue;
      const Eigen::Vector3d ray((x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.0);
      const double truth = dist / n.dot(ray);
      rel.push_back(std::abs(z - truth) / truth);
      if ((x + y) % 4 == 0) {
        const Eigen::Vector3d w = poses[0].R.transpose() * (z * ray - poses[0].t);
        pts.insert(pts.end(), {w.x(), w.y(), w.z()});
        normals.insert(normals.end(), {0.0, 0.0, 1.0});
      }
    }
  std::nth_element(rel.begin(), rel.begin() + static_cast<long>(rel.size() / 2), rel.end());
  const double median = rel.empty() ? 1.0 : rel[rel.size() / 2];
  v::PoissonOptions po;
  po.depth = 7;
  po.trim_distance = 0.01;
  const v::ColoredMesh m = v::poisson_mesh(pts.data(), normals.data(), nullptr, pts.size() / 3, po);
  std::printf("depth kept at %d pixels, median error %.3f %% of the depth; Poisson mesh %zu triangles\n", kept,
              100 * median, m.faces.size() / 3);
  if (kept > W * H / 10 && median < 0.005 && m.faces.size() > 100) std::printf("stereo depth ok\n");
  return 0;
}
