// Rectification, semi-global matching and triangulation of calibrated pairs.
#include "rvc/camera/stereo.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "rvc/error.hpp"

namespace rvc::camera {
namespace {

Eigen::Matrix3d K_of(const Intrinsics& K) {
  Eigen::Matrix3d M;
  M << K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1;
  return M;
}

/// Maps from rectified pixels to the original image of a view (for cv::remap).
void rectify_maps(const StereoView& v, const Eigen::Matrix3d& R_rect, const Eigen::Matrix3d& K_rect, int width,
                  int height, cv::Mat& mx, cv::Mat& my) {
  // pixel_original ~ K R R_rect^T K_rect^-1 pixel_rect
  const Eigen::Matrix3d H = K_of(v.K) * v.pose.R * R_rect.transpose() * K_rect.inverse();
  mx.create(height, width, CV_32F);
  my.create(height, width, CV_32F);
  for (int y = 0; y < height; ++y) {
    float* px = mx.ptr<float>(y);
    float* py = my.ptr<float>(y);
    for (int x = 0; x < width; ++x) {
      const Eigen::Vector3d p = H * Eigen::Vector3d(x, y, 1.0);
      if (p.z() > 0) {
        px[x] = static_cast<float>(p.x() / p.z());
        py[x] = static_cast<float>(p.y() / p.z());
      } else {
        px[x] = py[x] = -1.0f;
      }
    }
  }
}

}  // namespace

void StereoOptions::validate() const {
  if (!(zmin > 0.0) || !(zmax > zmin) || !std::isfinite(zmax))
    throw InvalidInput(str("the depth range [", zmin, ", ", zmax, "] must satisfy 0 < zmin < zmax < inf"));
  if (block_size < 3 || block_size > 11 || block_size % 2 == 0)
    throw InvalidInput(str("block_size=", block_size, " must be odd, in [3, 11]"));
  if (uniqueness < 0 || uniqueness > 100) throw InvalidInput(str("uniqueness=", uniqueness, " must lie in [0, 100]"));
  if (max_disparities < 16) throw InvalidInput(str("max_disparities=", max_disparities, " must be at least 16"));
}

int pair_depth(const StereoView& a, const StereoView& b, const StereoOptions& o, float* depth) {
  o.validate();
  for (const StereoView* v : {&a, &b}) {
    v->K.validate();
    if (v->grey == nullptr || v->width < 16 || v->height < 16)
      throw InvalidInput(str("a stereo view must be at least 16 x 16 pixels, got ", v->width, " x ", v->height));
  }
  const Eigen::Vector3d ca = -a.pose.R.transpose() * a.pose.t, cb = -b.pose.R.transpose() * b.pose.t;
  const Eigen::Vector3d base = cb - ca;
  const double B = base.norm();
  const double scale = std::max(ca.norm(), cb.norm());
  if (!(B > 1e-9 * std::max(1.0, scale))) throw InvalidInput("the two views share their centre: no baseline");
  // Common rectified frame: x along the baseline, z near the mean viewing direction.
  const Eigen::Vector3d za = a.pose.R.row(2).transpose(), zb = b.pose.R.row(2).transpose();
  const Eigen::Vector3d e1 = base / B;
  Eigen::Vector3d e2 = (za + zb).normalized().cross(e1);
  if (e2.norm() < 1e-6) throw InvalidInput("the baseline is along the viewing direction: the pair cannot be rectified");
  e2.normalize();
  const Eigen::Vector3d e3 = e1.cross(e2);
  Eigen::Matrix3d R_rect;
  R_rect.row(0) = e1.transpose();
  R_rect.row(1) = e2.transpose();
  R_rect.row(2) = e3.transpose();
  const double f = std::min({a.K.fx, a.K.fy, b.K.fx, b.K.fy});
  const int W = a.width, H = a.height;
  // Each view keeps its image centre at the rectified centre (its own cx; one cy).
  auto centre_ray = [&](const StereoView& v) {
    return Eigen::Vector3d(R_rect * v.pose.R.transpose() * K_of(v.K).inverse() *
                           Eigen::Vector3d((v.width - 1) / 2.0, (v.height - 1) / 2.0, 1.0));
  };
  const Eigen::Vector3d ra = centre_ray(a), rb = centre_ray(b);
  if (!(ra.z() > 0 && rb.z() > 0)) throw InvalidInput("a view looks away from the rectified plane");
  const double cx_a = (W - 1) / 2.0 - f * ra.x() / ra.z();
  const double cx_b = (W - 1) / 2.0 - f * rb.x() / rb.z();
  const double cy = (H - 1) / 2.0 - f * 0.5 * (ra.y() / ra.z() + rb.y() / rb.z());
  Eigen::Matrix3d Ka, Kb;
  Ka << f, 0, cx_a, 0, f, cy, 0, 0, 1;
  Kb << f, 0, cx_b, 0, f, cy, 0, 0, 1;
  // Disparity x_a - x_b = f B / Z + (cx_a - cx_b) over the depth range.
  const double doffs = cx_a - cx_b;
  const double dmin = f * B / o.zmax + doffs, dmax = f * B / o.zmin + doffs;
  if (!(std::isfinite(dmin) && std::isfinite(dmax)) || dmax - dmin + 4 > o.max_disparities || std::abs(dmin) > 1e6)
    throw InvalidInput(str("the depth range [", o.zmin, ", ", o.zmax, "] needs disparities ", dmin, " to ", dmax,
                           " for this pair (max_disparities=", o.max_disparities, "): choose a closer neighbour"));
  const int min_disp = static_cast<int>(std::floor(dmin)) - 2;
  int num = static_cast<int>(std::ceil(dmax - min_disp)) + 2;
  num = (num + 15) / 16 * 16;
  if (num > o.max_disparities)
    throw InvalidInput(str("the depth range [", o.zmin, ", ", o.zmax, "] needs ", num, " disparities for this pair (",
                           "max_disparities=", o.max_disparities, "): choose a closer neighbour"));

  cv::Mat mxa, mya, mxb, myb, ra_img, rb_img;
  rectify_maps(a, R_rect, Ka, W, H, mxa, mya);
  rectify_maps(b, R_rect, Kb, W, H, mxb, myb);
  const cv::Mat ia(a.height, a.width, CV_8UC1, const_cast<std::uint8_t*>(a.grey));
  const cv::Mat ib(b.height, b.width, CV_8UC1, const_cast<std::uint8_t*>(b.grey));
  cv::remap(ia, ra_img, mxa, mya, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  cv::remap(ib, rb_img, mxb, myb, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  // Valid-pixel masks, so that matches against the black outside are dropped.
  cv::Mat va, vb;
  cv::remap(cv::Mat(ia.size(), CV_8UC1, cv::Scalar(255)), va, mxa, mya, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  cv::remap(cv::Mat(ib.size(), CV_8UC1, cv::Scalar(255)), vb, mxb, myb, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);

  const int bs = o.block_size;
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(min_disp, num, bs, 8 * bs * bs, 32 * bs * bs, 1, 0,
                                                        o.uniqueness, 100, 2, cv::StereoSGBM::MODE_SGBM_3WAY);
  cv::Mat disp;
  sgbm->compute(ra_img, rb_img, disp);

  const std::size_t N = static_cast<std::size_t>(a.width) * a.height;
  std::fill(depth, depth + N, std::numeric_limits<float>::quiet_NaN());
  const Eigen::Matrix3d to_a = a.pose.R * R_rect.transpose();  // rectified-a frame -> camera a
  const Eigen::Matrix3d Kao = K_of(a.K);
  int count = 0;
  for (int y = 0; y < H; ++y) {
    const short* d = disp.ptr<short>(y);
    const std::uint8_t* m = va.ptr<std::uint8_t>(y);
    for (int x = 0; x < W; ++x) {
      if (d[x] <= (min_disp - 1) * 16 || !m[x]) continue;
      const double ds = d[x] / 16.0;
      const int xb = static_cast<int>(std::lround(x - ds));
      if (xb < 0 || xb >= W || !vb.at<std::uint8_t>(y, xb)) continue;
      const double den = ds - doffs;
      if (!(den > 0)) continue;
      const double Z = f * B / den;
      if (Z < o.zmin * 0.9 || Z > o.zmax * 1.1) continue;
      const Eigen::Vector3d P = to_a * Eigen::Vector3d(Z * (x - cx_a) / f, Z * (y - cy) / f, Z);  // camera a
      if (!(P.z() > 0)) continue;
      const Eigen::Vector3d p = Kao * P;
      const int u = static_cast<int>(std::lround(p.x() / p.z())), v = static_cast<int>(std::lround(p.y() / p.z()));
      if (u < 0 || u >= a.width || v < 0 || v >= a.height) continue;
      float& out = depth[static_cast<std::size_t>(v) * a.width + u];
      const float z = static_cast<float>(P.z());
      if (std::isnan(out)) {
        out = z;
        ++count;
      } else if (z < out) {
        out = z;
      }
    }
  }
  return count;
}

int consistent_depth(const float* a, const float* b, int count, double tolerance, float* out) {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw InvalidInput(str("tolerance=", tolerance, " must be finite and non-negative"));
  int kept = 0;
  for (int i = 0; i < count; ++i) {
    const float x = a[i], y = b[i];
    if (std::isfinite(x) && std::isfinite(y) && std::abs(x - y) <= tolerance * std::min(x, y)) {
      out[i] = 0.5f * (x + y);
      ++kept;
    } else {
      out[i] = std::numeric_limits<float>::quiet_NaN();
    }
  }
  return kept;
}

}  // namespace rvc::camera
