// Camera pose: Fiore's linear solution, Levenberg-Marquardt refinement, RANSAC.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "rvc/camera/pose.hpp"
#include "rvc/error.hpp"

namespace v = rvc::camera;

namespace {

struct Scene {
  std::vector<double> X, x;
  v::Pose truth;
};

const v::Intrinsics kK{800.0, 790.0, 320.5, 239.5};

Scene make_scene(int n, bool planar, std::uint64_t seed, double noise_px = 0.0) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  Scene s;
  s.truth.R = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  s.truth.t = Eigen::Vector3d(0.2, -0.1, 4.0);
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.4, Eigen::Vector3d(2, 1, -1).normalized()).toRotationMatrix();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = tilt * Eigen::Vector3d(N(g), N(g), planar ? 0.0 : N(g));
    const Eigen::Vector3d c = s.truth.R * p + s.truth.t;
    s.X.insert(s.X.end(), {p.x(), p.y(), p.z()});
    s.x.push_back(kK.fx * c.x() / c.z() + kK.cx + noise_px * N(g));
    s.x.push_back(kK.fy * c.y() / c.z() + kK.cy + noise_px * N(g));
  }
  return s;
}

double rotation_error_deg(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A.transpose() * B).angle() * 180.0 / M_PI;
}

}  // namespace

TEST(Fiore, ExactOnNoiseFreeData) {
  for (bool planar : {false, true})
    for (int n : {planar ? 4 : 6, 7, 20, 500, 2000}) {
      const Scene s = make_scene(n, planar, 7 + n);
      const v::Pose p = v::pnp_fiore(s.X.data(), s.x.data(), n, kK);
      EXPECT_LT((p.R - s.truth.R).norm(), 1e-9) << "n=" << n << " planar=" << planar;
      EXPECT_LT((p.t - s.truth.t).norm(), 1e-9) << "n=" << n << " planar=" << planar;
      EXPECT_NEAR(p.R.determinant(), 1.0, 1e-12);
    }
}

TEST(Fiore, RejectsTooFewAndDegeneratePoints) {
  const Scene general = make_scene(5, false, 1);
  EXPECT_THROW(v::pnp_fiore(general.X.data(), general.x.data(), 5, kK), rvc::InvalidInput);
  const Scene planar = make_scene(3, true, 1);
  EXPECT_THROW(v::pnp_fiore(planar.X.data(), planar.x.data(), 3, kK), rvc::InvalidInput);
  std::vector<double> line, px;
  for (int i = 0; i < 8; ++i) {
    line.insert(line.end(), {0.1 * i, 0.2 * i, 1.0 + 0.3 * i});
    px.insert(px.end(), {10.0 * i, 5.0 * i});
  }
  EXPECT_THROW(v::pnp_fiore(line.data(), px.data(), 8, kK), rvc::InvalidInput);
  Scene bad = make_scene(8, false, 2);
  bad.x[5] = std::nan("");
  EXPECT_THROW(v::pnp_fiore(bad.X.data(), bad.x.data(), 8, kK), rvc::InvalidInput);
}

TEST(Umeyama, RecoversASimilarity) {
  std::mt19937_64 g(3);
  std::normal_distribution<double> N(0.0, 1.0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.3, 1, -0.2).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(1, -2, 3);
  std::vector<double> src, dst;
  for (int i = 0; i < 10; ++i) {
    const Eigen::Vector3d p(N(g), N(g), N(g));
    const Eigen::Vector3d q = 2.5 * (R * p) + t;
    src.insert(src.end(), {p.x(), p.y(), p.z()});
    dst.insert(dst.end(), {q.x(), q.y(), q.z()});
  }
  const v::Similarity s = v::umeyama(src.data(), dst.data(), 10);
  EXPECT_NEAR(s.scale, 2.5, 1e-12);
  EXPECT_LT((s.R - R).norm(), 1e-12);
  EXPECT_LT((s.t - t).norm(), 1e-12);
}

TEST(RefinePose, ConvergesToTheTruthFromAPerturbedStart) {
  const Scene s = make_scene(30, false, 11);
  v::Pose start = s.truth;
  start.R = Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix() * s.truth.R;
  start.t += Eigen::Vector3d(0.05, -0.03, 0.2);
  const v::Refinement r = v::refine_pose(s.X.data(), s.x.data(), 30, kK, start);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(rotation_error_deg(r.pose.R, s.truth.R), 1e-8);
  EXPECT_LT((r.pose.t - s.truth.t).norm(), 1e-8);
  EXPECT_LT(r.rms_px, 1e-7);
}

TEST(RefinePose, IsAStationaryPointOfTheReprojectionError) {
  // At the optimum a small rotation or translation in any direction cannot lower the error.
  const Scene s = make_scene(40, false, 12, 1.0);
  const v::Pose p0 = v::pnp_fiore(s.X.data(), s.x.data(), 40, kK);
  const v::Refinement r = v::refine_pose(s.X.data(), s.x.data(), 40, kK, p0);
  std::vector<double> e(40);
  auto cost = [&](const v::Pose& p) {
    v::reprojection_errors(s.X.data(), s.x.data(), 40, kK, p, e.data());
    double c = 0;
    for (double x : e) c += x * x;
    return c;
  };
  const double c0 = cost(r.pose);
  EXPECT_NEAR(std::sqrt(c0 / 40), r.rms_px, 1e-12);
  EXPECT_LT(c0, cost(p0));
  for (int k = 0; k < 6; ++k)
    for (double h : {-1e-5, 1e-5}) {
      v::Pose q = r.pose;
      Eigen::Vector3d d = Eigen::Vector3d::Unit(k % 3) * h;
      if (k < 3)
        q.R = Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(k)).toRotationMatrix() * q.R;
      else
        q.t += d;
      EXPECT_GE(cost(q), c0 - 1e-9) << "direction " << k << " step " << h;
    }
}

TEST(PnpRansac, IgnoresOutliers) {
  Scene s = make_scene(300, false, 21, 0.5);
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> U(0.0, 640.0);
  std::vector<bool> outlier(300, false);
  for (int i = 0; i < 300; i += 3) {  // a third of the points
    s.x[2 * i] = U(g);
    s.x[2 * i + 1] = U(g) * 0.75;
    outlier[i] = true;
  }
  v::PnpRansacOptions o;
  o.threshold_px = 3.0;
  o.seed = 1;
  const v::PnpRansacResult r = v::pnp_ransac(s.X.data(), s.x.data(), 300, kK, o);
  EXPECT_LT(rotation_error_deg(r.pose.R, s.truth.R), 0.2);
  std::size_t wrong = 0;
  for (auto i : r.inliers) wrong += outlier[static_cast<std::size_t>(i)];
  EXPECT_LE(wrong, 3u);  // a random point may land within 3 px of its true projection
  EXPECT_GE(r.inliers.size(), 195u);
}

TEST(Project, MatchesThePinholeModelAndFlagsPointsBehind) {
  const Scene s = make_scene(10, false, 4);
  std::vector<double> uv(20), e(10);
  v::project(s.X.data(), 10, kK, s.truth, uv.data());
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(uv[i], s.x[i], 1e-9);
  v::reprojection_errors(s.X.data(), s.x.data(), 10, kK, s.truth, e.data());
  for (double x : e) EXPECT_LT(x, 1e-9);
  v::Pose behind = s.truth;
  behind.t.z() = -10.0;
  v::project(s.X.data(), 1, kK, behind, uv.data());
  EXPECT_TRUE(std::isnan(uv[0]));
}
