// rvc's organised mesh and plane fit against PCL's OrganizedFastMesh and SACSegmentation,
// measured in the same run. Prints best-of-repeat times and the ratio PCL / rvc.
#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/organized_fast_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include "rvc/vision/cloud.hpp"
#include "rvc/vision/fitting.hpp"
#include "rvc/vision/mesh.hpp"

namespace {

double best(const std::function<void()>& f, int repeat) {
  f();
  double b = 1e300;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    b = std::min(b, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return b;
}

void row(const char* name, double ours, const char* peer, double theirs) {
  std::printf("%-48s rvc %8.3f ms   %s: %8.3f ms = %5.2fx\n", name, ours * 1e3, peer, theirs * 1e3, theirs / ours);
}

}  // namespace

int main() {
  using namespace rvc::vision;
  const int H = 480, W = 640;
  const Intrinsics K{525, 525, 319.5, 239.5};
  std::mt19937_64 rng(0);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<float> depth(H * W);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u)
      depth[v * W + u] = u01(rng) < 0.02 ? 0.f : static_cast<float>(1.0 + 0.3 * u / W + 0.05 * std::sin(v / 30.0));
  std::vector<float> xyz(3 * H * W);
  std::vector<std::uint8_t> valid(H * W);
  back_project(depth.data(), H, W, W, K, {0.3, 2.0, 1.0}, xyz.data(), valid.data());

  std::vector<float> verts(3 * H * W);
  std::vector<std::int64_t> pix(H * W);
  std::vector<std::int32_t> faces(6 * (H - 1) * (W - 1));
  MeshCounts mc;
  const double ours = best(
      [&] { mc = mesh_from_organized(xyz.data(), valid.data(), H, W, {}, verts.data(), pix.data(), faces.data()); },
      30);

  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>(W, H));
  for (int i = 0; i < H * W; ++i) (*cloud)[i] = pcl::PointXYZ(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  cloud->is_dense = false;
  pcl::OrganizedFastMesh<pcl::PointXYZ> ofm;
  ofm.setTriangulationType(pcl::OrganizedFastMesh<pcl::PointXYZ>::TRIANGLE_ADAPTIVE_CUT);
  ofm.setInputCloud(cloud);
  std::vector<pcl::Vertices> polys;
  const double theirs = best(
      [&] {
        polys.clear();
        ofm.reconstruct(polys);
      },
      10);
  row("organised mesh 640 x 480", ours, "PCL OrganizedFastMesh", theirs);
  std::printf("    faces: rvc %zu, PCL %zu\n", mc.faces, polys.size());

  // Plane with 30 % outliers.
  const std::size_t n = 300000, ni = 210000;
  std::normal_distribution<double> g(0, 0.001);
  std::vector<double> p(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool in = i < ni;
    p[3 * i] = 2 * u01(rng) - 1, p[3 * i + 1] = 2 * u01(rng) - 1;
    p[3 * i + 2] = in ? 1.5 + g(rng) : 2 * u01(rng) - 1 + 1.5;
  }
  RansacOptions o;
  o.threshold = 0.003;
  Plane pl;
  const double ours_plane = best([&] { pl = fit_plane(p.data(), n, o); }, 10);
  pcl::PointCloud<pcl::PointXYZ>::Ptr pc(new pcl::PointCloud<pcl::PointXYZ>);
  for (std::size_t i = 0; i < n; ++i) pc->push_back(pcl::PointXYZ(p[3 * i], p[3 * i + 1], p[3 * i + 2]));
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(0.003);
  seg.setOptimizeCoefficients(true);
  seg.setInputCloud(pc);
  pcl::PointIndices idx;
  pcl::ModelCoefficients coef;
  const double theirs_plane = best([&] { seg.segment(idx, coef); }, 5);
  row("plane RANSAC 300,000 points, 30 % outliers", ours_plane, "PCL SACSegmentation+optimize", theirs_plane);
  const double e_ours = std::acos(std::min(1.0, std::fabs(pl.normal.z()))) * 180 / M_PI;
  const double nz =
      std::fabs(coef.values[2]) /
      std::sqrt(coef.values[0] * coef.values[0] + coef.values[1] * coef.values[1] + coef.values[2] * coef.values[2]);
  std::printf("    normal error: rvc %.5f deg, PCL %.5f deg\n", e_ours, std::acos(std::min(1.0, nz)) * 180 / M_PI);
  return 0;
}
