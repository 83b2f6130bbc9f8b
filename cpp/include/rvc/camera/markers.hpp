// Square fiducial markers (ArUco, OpenCV's contrib aruco module): generation and detection.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rvc::camera {

/// The marker image of `id` in a predefined dictionary ("4X4_50", "5X5_100", "6X6_250",
/// "ARUCO_ORIGINAL", ...): side x side bytes (black 0, white 255), with `border_bits` of
/// black border inside the side. Throws InvalidInput for an unknown dictionary or an id
/// outside it.
std::vector<std::uint8_t> marker_image(const std::string& dictionary, int id, int side, int border_bits = 1);

struct MarkerDetections {
  std::vector<int> ids;
  /// 4 corners per marker, 8 doubles (x, y) each, in the marker's own order: top-left,
  /// top-right, bottom-right, bottom-left of the marker image (clockwise seen from the
  /// front), refined to subpixel accuracy.
  std::vector<double> corners;
};

/// Markers of `dictionary` in a grey image (height x width bytes, row-major).
MarkerDetections detect_markers(const std::uint8_t* grey, int height, int width, const std::string& dictionary);

}  // namespace rvc::camera
