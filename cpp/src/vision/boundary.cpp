// OpenCV is used here for contour tracing, polygon simplification, closing and labelling.
#include "rvc/vision/boundary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "rvc/error.hpp"

namespace rvc::vision {

void BoundaryOptions::validate() const {
  if (!(std::isfinite(line_threshold) && line_threshold > 0))
    throw InvalidInput(str("line_threshold=", line_threshold, " must be finite and > 0"));
  if (!(epsilon > 0 && epsilon < 0.5)) throw InvalidInput(str("epsilon=", epsilon, " must be in (0, 0.5)"));
  if (!(trim >= 0 && trim < 0.5)) throw InvalidInput(str("trim=", trim, " must be in [0, 0.5)"));
  if (min_points < 2) throw InvalidInput(str("min_points=", min_points, " must be >= 2"));
  if (close_radius < 0) throw InvalidInput(str("close_radius=", close_radius, " must be >= 0"));
  if (!(max_parallel_deg >= 0 && max_parallel_deg < 90))
    throw InvalidInput(str("max_parallel_deg=", max_parallel_deg, " must be in [0, 90)"));
}

std::optional<Eigen::Vector3d> intersect(const Line& a, const Line& b, double max_parallel_deg) {
  const Eigen::Vector3d& u = a.direction;
  const Eigen::Vector3d& v = b.direction;
  const double c = u.dot(v);
  if (std::fabs(c) >= std::cos(max_parallel_deg * M_PI / 180.0)) return std::nullopt;
  // Minimise |a.point + s u - b.point - t v|^2: [1 -c; c -1] [s t]^T = [-w.u; -w.v], w = a.point - b.point.
  const Eigen::Vector3d w = a.point - b.point;
  const double du = w.dot(u), dv = w.dot(v), den = 1.0 - c * c;
  const double s = (c * dv - du) / den;
  const double t = (dv - c * du) / den;
  return 0.5 * ((a.point + s * u) + (b.point + t * v));
}

Boundary fit_boundary(const float* xyz, const std::uint8_t* valid, const std::uint8_t* mask, int height, int width,
                      const std::optional<Plane>& plane, const BoundaryOptions& o) {
  o.validate();
  if (height <= 0 || width <= 0) throw InvalidInput(str("mask is empty (", height, " x ", width, ")"));
  Boundary b;
  cv::Mat m = cv::Mat(height, width, CV_8U, const_cast<std::uint8_t*>(mask)) != 0;
  if (o.close_radius > 0) {
    const int k = 2 * o.close_radius + 1;
    cv::morphologyEx(m, m, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(m, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return b;
  const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& x, const auto& y) {
    return std::fabs(cv::contourArea(x)) < std::fabs(cv::contourArea(y));
  });
  const std::vector<cv::Point>& c = *largest;
  const int M = static_cast<int>(c.size());
  b.contour.reserve(2 * M);
  for (const cv::Point& q : c) b.contour.push_back(q.x), b.contour.push_back(q.y);

  // 3D point of each contour pixel (projected on the plane when given); NaN when invalid.
  std::vector<Eigen::Vector3d> p3(M, Eigen::Vector3d::Constant(NAN));
  for (int i = 0; i < M; ++i) {
    const std::size_t pix = static_cast<std::size_t>(c[i].y) * width + c[i].x;
    if (!valid[pix]) continue;
    Eigen::Vector3d p(xyz[3 * pix], xyz[3 * pix + 1], xyz[3 * pix + 2]);
    if (!p.allFinite()) continue;
    if (plane) p -= plane->distance(p) * plane->normal;
    p3[i] = p;
    b.points.insert(b.points.end(), {p[0], p[1], p[2]});
  }
  if (M < 3) return b;

  // Polygon vertices as contour indices.
  std::vector<cv::Point> approx;
  cv::approxPolyDP(c, approx, o.epsilon * cv::arcLength(c, true), true);
  std::vector<int> at;
  for (const cv::Point& v : approx) {
    const auto it = std::find(c.begin(), c.end(), v);
    if (it != c.end()) at.push_back(static_cast<int>(it - c.begin()));
  }
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());
  b.polygon = at;
  const int sides = static_cast<int>(at.size());
  if (sides < 2) return b;

  RansacOptions ro;
  ro.threshold = o.line_threshold;
  ro.seed = o.seed;
  std::vector<double> pts;
  for (int s = 0; s < sides; ++s) {
    const int i0 = at[s];
    const int len = (s + 1 < sides ? at[s + 1] : at[0] + M) - i0;
    const int skip = static_cast<int>(std::floor(o.trim * len));
    pts.clear();
    for (int k = skip; k <= len - skip; ++k) {
      const Eigen::Vector3d& p = p3[(i0 + k) % M];
      if (p.allFinite()) pts.insert(pts.end(), {p[0], p[1], p[2]});
    }
    if (static_cast<int>(pts.size() / 3) < o.min_points) continue;
    b.lines.push_back(fit_line(pts.data(), pts.size() / 3, ro));
  }
  const int L = static_cast<int>(b.lines.size());
  if (L >= 3) {
    for (int i = 0; i < L; ++i)
      if (auto q = intersect(b.lines[i], b.lines[(i + 1) % L], o.max_parallel_deg)) b.corners.push_back(*q);
  }
  return b;
}

}  // namespace rvc::vision
