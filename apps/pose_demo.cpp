// A textured plane and a cube of points seen by a camera: render the plane, detect SIFT,
// match it against the texture, and recover the camera by Fiore + RANSAC + Levenberg-
// Marquardt; then the same on noisy 3D-2D correspondences with 30 % outliers; then an
// ArUco marker on a quad, rendered, detected and located from its four corners.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "rvc/camera/features.hpp"
#include "rvc/camera/markers.hpp"
#include "rvc/camera/pose.hpp"
#include "rvc/camera/render.hpp"

namespace v = rvc::camera;

double angle_deg(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A.transpose() * B).angle() * 180.0 / M_PI;
}

int main() {
  // A 256 x 256 texture of smooth random blobs on a 0.3 m square in the plane z = 0.
  const int T = 256;
  std::mt19937_64 g(1);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<double> blobs;
  for (int k = 0; k < 120; ++k) blobs.insert(blobs.end(), {U(g) * T, U(g) * T, 3 + 10 * U(g), U(g), U(g), U(g)});
  std::vector<std::uint8_t> tex(T * T * 3);
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      double c[3] = {40, 40, 40};
      for (std::size_t k = 0; k < blobs.size(); k += 6) {
        const double w =
            std::exp(-(std::pow(x - blobs[k], 2) + std::pow(y - blobs[k + 1], 2)) / (2 * blobs[k + 2] * blobs[k + 2]));
        for (int ch = 0; ch < 3; ++ch) c[ch] += 215 * w * blobs[k + 3 + ch];
      }
      for (int ch = 0; ch < 3; ++ch) tex[3 * (y * T + x) + ch] = static_cast<std::uint8_t>(std::fmin(255.0, c[ch]));
    }
  const double s = 0.15;
  const double V[] = {-s, -s, 0, s, -s, 0, s, s, 0, -s, s, 0};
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

  const v::Intrinsics K{600, 600, 319.5, 239.5};
  v::Pose truth;
  truth.R = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 0.3, 0.2).normalized()).toRotationMatrix();
  truth.t = Eigen::Vector3d(0.02, -0.01, 0.5);
  v::RenderOptions ro;
  std::vector<std::uint8_t> rgb(640 * 480 * 3), grey(640 * 480);
  v::render_mesh(mesh, K, truth, ro, rgb.data(), nullptr);
  for (int i = 0; i < 640 * 480; ++i)
    grey[i] =
        static_cast<std::uint8_t>(std::lround(0.299 * rgb[3 * i] + 0.587 * rgb[3 * i + 1] + 0.114 * rgb[3 * i + 2]));
  std::vector<std::uint8_t> tex_grey(T * T);
  for (int i = 0; i < T * T; ++i)
    tex_grey[i] =
        static_cast<std::uint8_t>(std::lround(0.299 * tex[3 * i] + 0.587 * tex[3 * i + 1] + 0.114 * tex[3 * i + 2]));
  const v::Features fi = v::detect_sift(grey.data(), 480, 640);
  const v::Features ft = v::detect_sift(tex_grey.data(), T, T);
  const v::Matches m = v::match_descriptors(fi.descriptors.data(), fi.size(), ft.descriptors.data(), ft.size(), 128);
  std::vector<double> X, x;
  for (std::size_t k = 0; k < m.query.size(); ++k) {
    const auto i = static_cast<std::size_t>(m.query[k]), j = static_cast<std::size_t>(m.train[k]);
    // Texel centre (u + 0.5) / T across the square: the 3D point of the texture keypoint.
    X.insert(X.end(),
             {-s + 2 * s * (ft.keypoints[2 * j] + 0.5) / T, -s + 2 * s * (ft.keypoints[2 * j + 1] + 0.5) / T, 0});
    x.insert(x.end(), {fi.keypoints[2 * i], fi.keypoints[2 * i + 1]});
  }
  v::PnpRansacOptions o;
  o.threshold_px = 2.0;
  const v::PnpRansacResult r = v::pnp_ransac(X.data(), x.data(), m.query.size(), K, o);
  std::printf(
      "rendered plane: %zu SIFT matches, %zu inliers, RMS %.2f px, rotation error %.3f deg, "
      "position error %.2f mm\n",
      m.query.size(), r.inliers.size(), r.rms_px, angle_deg(r.pose.R, truth.R), 1000 * (r.pose.t - truth.t).norm());

  // A cube of 300 points, 1 px noise, every third correspondence replaced by a random pixel.
  std::normal_distribution<double> N(0.0, 1.0);
  X.clear();
  x.clear();
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p(U(g) - 0.5, U(g) - 0.5, U(g) - 0.5);
    const Eigen::Vector3d c = truth.R * (0.3 * p) + truth.t + Eigen::Vector3d(0, 0, 0.3);
    X.insert(X.end(), {0.3 * p.x(), 0.3 * p.y(), 0.3 * p.z()});
    if (i % 3 == 0) {
      x.insert(x.end(), {640 * U(g), 480 * U(g)});
    } else {
      x.insert(x.end(), {K.fx * c.x() / c.z() + K.cx + N(g), K.fy * c.y() / c.z() + K.cy + N(g)});
    }
  }
  v::Pose truth2 = truth;
  truth2.t += Eigen::Vector3d(0, 0, 0.3);
  const v::Pose linear = v::pnp_fiore(X.data(), x.data(), 300, K);
  o.threshold_px = 3.0;
  const v::PnpRansacResult robust = v::pnp_ransac(X.data(), x.data(), 300, K, o);
  const double err = angle_deg(robust.pose.R, truth2.R);
  std::printf("cube, 30 %% outliers: Fiore on all points %.2f deg off; RANSAC %zu inliers, %.3f deg off\n",
              angle_deg(linear.R, truth2.R), robust.inliers.size(), err);

  // A 5 cm ArUco marker (id 7) in a white frame, seen at a slant from 40 cm.
  const int M = 120, pad = 30, S = M + 2 * pad;
  const std::vector<std::uint8_t> marker = v::marker_image("4X4_50", 7, M);
  std::vector<std::uint8_t> mtex(S * S * 3, 255);
  for (int y = 0; y < M; ++y)
    for (int x = 0; x < M; ++x)
      for (int ch = 0; ch < 3; ++ch) mtex[3 * ((y + pad) * S + x + pad) + ch] = marker[y * M + x];
  const double h = 0.025 * S / M;  // half side of the quad: the marker itself is 5 cm
  const double MV[] = {-h, h, 0, h, h, 0, h, -h, 0, -h, -h, 0};
  v::MeshView quad = mesh;
  quad.vertices = MV;
  quad.texture = mtex.data();
  quad.tex_width = quad.tex_height = S;
  v::Pose cam;
  cam.R = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix() *
          Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  cam.t = Eigen::Vector3d(0.01, -0.02, 0.4);
  v::render_mesh(quad, K, cam, ro, rgb.data(), nullptr);
  for (int i = 0; i < 640 * 480; ++i)
    grey[i] =
        static_cast<std::uint8_t>(std::lround(0.299 * rgb[3 * i] + 0.587 * rgb[3 * i + 1] + 0.114 * rgb[3 * i + 2]));
  const v::MarkerDetections md = v::detect_markers(grey.data(), 480, 640, "4X4_50");
  double marker_err = 1e9;
  if (md.ids.size() == 1 && md.ids[0] == 7) {
    const double c[] = {-0.025, 0.025, 0, 0.025, 0.025, 0, 0.025, -0.025, 0, -0.025, -0.025, 0};
    const v::Pose p0 = v::pnp_fiore(c, md.corners.data(), 4, K);
    const v::Refinement rp = v::refine_pose(c, md.corners.data(), 4, K, p0);
    marker_err = angle_deg(rp.pose.R, cam.R);
    std::printf("ArUco marker 7: rotation error %.2f deg, position error %.2f mm\n", marker_err,
                1000 * (rp.pose.t - cam.t).norm());
  }
  if (err < 0.5 && angle_deg(r.pose.R, truth.R) < 0.5 && marker_err < 2.0) std::printf("poses recovered\n");
  return 0;
}
