// Local image features: SIFT keypoints and descriptors, nearest-neighbour matching with
// Lowe's ratio test.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rvc::camera {

struct SiftOptions {
  int max_features = 0;              ///< keep the strongest this many (0: all)
  double contrast_threshold = 0.04;  ///< OpenCV's default; lower finds more in flat texture
  double edge_threshold = 10.0;
  double sigma = 1.6;
  void validate() const;
};

struct Features {
  std::vector<double> keypoints;   ///< n x 2 pixel coordinates (x right, y down, OpenCV convention)
  std::vector<float> sizes;        ///< n keypoint diameters in pixels
  std::vector<float> angles;       ///< n orientations in degrees
  std::vector<float> descriptors;  ///< n x 128
  std::size_t size() const { return sizes.size(); }
};

/// SIFT (Lowe 2004, OpenCV's implementation) on a grey image (height x width bytes,
/// row-major). Keypoints come in OpenCV's order.
Features detect_sift(const std::uint8_t* grey, int height, int width, const SiftOptions& options = {});

struct Matches {
  std::vector<std::int64_t> query, train;  ///< index pairs into the two descriptor sets
  std::vector<float> distance;             ///< L2 descriptor distance of each pair
};

/// Exact nearest neighbours from `query` (nq x dim) into `train` (nt x dim), kept when the
/// nearest is closer than `ratio` times the second nearest (Lowe's test); with
/// `cross_check` only pairs that are each other's nearest neighbour. ratio in (0, 1].
Matches match_descriptors(const float* query, std::size_t nq, const float* train, std::size_t nt, int dim,
                          double ratio = 0.8, bool cross_check = false);

}  // namespace rvc::camera
