// Lens distortion with OpenCV's five-coefficient model: undistortion of pixels and images.
#pragma once

#include <cstddef>
#include <cstdint>

#include "rvc/camera/intrinsics.hpp"

namespace rvc::camera {

/// OpenCV's (k1, k2, p1, p2, k3) on normalised coordinates (x, y) = ((u - cx) / fx, (v - cy) / fy):
/// x_d = x (1 + k1 r^2 + k2 r^4 + k3 r^6) + 2 p1 x y + p2 (r^2 + 2 x^2), and y_d likewise.
struct Distortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  bool none() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
  /// Throws InvalidInput for a non-finite coefficient.
  void validate() const;
  /// The distorted normalised point of the ideal (x, y).
  void apply(double x, double y, double& xd, double& yd) const;
};

/// Pixels (n x 2) of the distorted camera as its pinhole counterpart with the same K sees
/// them (into `out`, n x 2; may alias `uv`): the inverse of the model by 20 fixed-point steps.
void undistort_points(const double* uv, std::size_t n, const Intrinsics& K, const Distortion& D, double* out);

/// The image (height x width x channels bytes, row-major) as the pinhole camera with the
/// same K sees it: each output pixel samples the distorted image bilinearly at its
/// distorted position; positions outside the image give 0. `out` may not alias `in`.
void undistort_image(const std::uint8_t* in, int height, int width, int channels, const Intrinsics& K,
                     const Distortion& D, std::uint8_t* out);

}  // namespace rvc::camera
