// Pinhole camera intrinsics (OpenCV's convention).
#pragma once

#include <cmath>

#include "rvc/error.hpp"

namespace rvc::camera {

/// Pinhole intrinsics in pixels: u = fx x / z + cx, v = fy y / z + cy (u: column, v: row,
/// pixel centres at integer coordinates, OpenCV's convention).
struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  /// Throws InvalidInput unless fx, fy are finite and positive and cx, cy finite.
  void validate() const {
    if (!(std::isfinite(fx) && fx > 0)) throw InvalidInput(str("fx=", fx, " must be finite and > 0"));
    if (!(std::isfinite(fy) && fy > 0)) throw InvalidInput(str("fy=", fy, " must be finite and > 0"));
    if (!std::isfinite(cx)) throw InvalidInput(str("cx=", cx, " must be finite"));
    if (!std::isfinite(cy)) throw InvalidInput(str("cy=", cy, " must be finite"));
  }
};

}  // namespace rvc::camera
