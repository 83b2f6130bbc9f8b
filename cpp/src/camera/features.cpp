// SIFT and ratio-test matching on OpenCV's features2d.
#include "rvc/camera/features.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "rvc/error.hpp"

namespace rvc::camera {

void SiftOptions::validate() const {
  if (max_features < 0) throw InvalidInput(str("max_features=", max_features, " must be >= 0 (0: all)"));
  if (!(contrast_threshold > 0.0) || !std::isfinite(contrast_threshold))
    throw InvalidInput(str("contrast_threshold=", contrast_threshold, " must be finite and positive"));
  if (!(edge_threshold > 0.0) || !std::isfinite(edge_threshold))
    throw InvalidInput(str("edge_threshold=", edge_threshold, " must be finite and positive"));
  if (!(sigma > 0.0) || !std::isfinite(sigma)) throw InvalidInput(str("sigma=", sigma, " must be finite and positive"));
}

Features detect_sift(const std::uint8_t* grey, int height, int width, const SiftOptions& o) {
  o.validate();
  if (height < 1 || width < 1) throw InvalidInput(str("the image is empty: ", height, " x ", width));
  const cv::Mat image(height, width, CV_8UC1, const_cast<std::uint8_t*>(grey));
  cv::Ptr<cv::SIFT> sift = cv::SIFT::create(o.max_features, 3, o.contrast_threshold, o.edge_threshold, o.sigma);
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  sift->detectAndCompute(image, cv::noArray(), kps, desc);
  Features f;
  f.keypoints.reserve(2 * kps.size());
  for (const cv::KeyPoint& k : kps) {
    f.keypoints.push_back(k.pt.x);
    f.keypoints.push_back(k.pt.y);
    f.sizes.push_back(k.size);
    f.angles.push_back(k.angle);
  }
  if (!kps.empty()) {
    desc.convertTo(desc, CV_32F);
    f.descriptors.assign(desc.ptr<float>(), desc.ptr<float>() + desc.total());
  }
  return f;
}

Matches match_descriptors(const float* query, std::size_t nq, const float* train, std::size_t nt, int dim, double ratio,
                          bool cross_check) {
  if (!(ratio > 0.0 && ratio <= 1.0)) throw InvalidInput(str("ratio=", ratio, " must lie in (0, 1]"));
  if (dim < 1) throw InvalidInput(str("descriptor dimension ", dim, " must be positive"));
  for (std::size_t i = 0; i < nq * static_cast<std::size_t>(dim); ++i)
    if (!std::isfinite(query[i])) throw InvalidInput(str("query descriptor ", i / dim, " is not finite"));
  for (std::size_t i = 0; i < nt * static_cast<std::size_t>(dim); ++i)
    if (!std::isfinite(train[i])) throw InvalidInput(str("train descriptor ", i / dim, " is not finite"));
  Matches m;
  if (nq == 0 || nt == 0) return m;
  const cv::Mat q(static_cast<int>(nq), dim, CV_32F, const_cast<float*>(query));
  const cv::Mat t(static_cast<int>(nt), dim, CV_32F, const_cast<float*>(train));
  cv::BFMatcher matcher(cv::NORM_L2);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(q, t, knn, std::min<int>(2, static_cast<int>(nt)));
  std::vector<int> back;
  if (cross_check) {
    std::vector<std::vector<cv::DMatch>> rev;
    matcher.knnMatch(t, q, rev, 1);
    back.assign(nt, -1);
    for (const auto& r : rev)
      if (!r.empty()) back[static_cast<std::size_t>(r[0].queryIdx)] = r[0].trainIdx;
  }
  for (const auto& k : knn) {
    if (k.empty()) continue;
    if (k.size() == 2 && !(k[0].distance < ratio * k[1].distance)) continue;
    if (cross_check && back[static_cast<std::size_t>(k[0].trainIdx)] != k[0].queryIdx) continue;
    m.query.push_back(k[0].queryIdx);
    m.train.push_back(k[0].trainIdx);
    m.distance.push_back(k[0].distance);
  }
  return m;
}

}  // namespace rvc::camera
