// Camera intrinsics from views of a chessboard (Zhang's method, OpenCV calibrateCamera).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rvc/camera/intrinsics.hpp"
#include "rvc/camera/pose.hpp"

namespace rvc::camera {

/// A grey image (height x width bytes, row-major), not owned.
struct GreyImage {
  const std::uint8_t* data = nullptr;
  int height = 0, width = 0;
};

/// Inner corners of a chessboard with `cols` x `rows` inner corners, refined to subpixel
/// accuracy, row by row (cols * rows x 2 into `corners`). False when the board is not found.
bool find_chessboard(const GreyImage& image, int cols, int rows, std::vector<double>& corners);

struct ChessboardCalibration {
  Intrinsics K;
  std::vector<double> distortion;  ///< OpenCV's (k1, k2, p1, p2, k3)
  double rms_px = 0.0;             ///< RMS reprojection error over every corner
  std::vector<std::int64_t> used;  ///< indices of the images in which the board was found
  std::vector<Pose> poses;         ///< board-to-camera pose of each used image
  std::vector<double> corners;     ///< the detected corners, used.size() * cols * rows x 2
};

/// Board corners at (i * square, j * square, 0), i along cols. `fix_distortion` estimates
/// no distortion (a pinhole camera); otherwise k1, k2, p1, p2 (k3 fixed at 0). Throws
/// InvalidInput when fewer than 3 images show the board or the sizes are bad.
ChessboardCalibration calibrate_chessboard(const std::vector<GreyImage>& images, int cols, int rows, double square,
                                           bool fix_distortion = false);

}  // namespace rvc::camera
