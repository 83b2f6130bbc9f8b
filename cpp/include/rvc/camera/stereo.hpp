// Dense depth from calibrated image pairs: rectification of our own (for any relative
// placement of the two cameras), OpenCV's semi-global matching, back to the first view.
#pragma once

#include <cstdint>
#include <vector>

#include "rvc/camera/intrinsics.hpp"
#include "rvc/camera/pose.hpp"

namespace rvc::camera {

/// A pinhole view: a grey image (height x width bytes, row-major, not owned), its
/// intrinsics and world-to-camera pose.
struct StereoView {
  const std::uint8_t* grey = nullptr;
  int width = 0, height = 0;
  Intrinsics K;
  Pose pose;
};

struct StereoOptions {
  double zmin = 0.0, zmax = 0.0;  ///< depth range of the surface in the first view (> 0, zmin < zmax)
  int block_size = 5;             ///< SGBM matching window (odd, 3..11)
  int uniqueness = 10;            ///< SGBM uniqueness ratio (percent)
  int max_disparities = 512;      ///< refuse a pair whose depth range needs more
  void validate() const;
};

/// The depth map of `first` (height x width floats into `depth`: camera z, NaN where the
/// pair gives nothing) from the pair (first, second). Both views are rotated onto a
/// common image plane parallel to their baseline (x along it, y across it and the mean
/// viewing direction), each keeping its own principal point so that the surface stays in
/// view; disparities are searched over the range the depths [zmin, zmax] imply; every
/// matched pixel is triangulated and written back into the first view with a z-buffer.
/// Returns the number of pixels with a depth. Throws InvalidInput for views that
/// coincide, bad options, or a depth range that needs more than max_disparities.
int pair_depth(const StereoView& first, const StereoView& second, const StereoOptions& options, float* depth);

/// Keeps the depths two maps of one view agree on: |a - b| <= tolerance * min(a, b)
/// gives the mean, anything else NaN. Returns the number kept.
int consistent_depth(const float* a, const float* b, int count, double tolerance, float* out);

}  // namespace rvc::camera
