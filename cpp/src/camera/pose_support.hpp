// Input checks shared by the pose estimators.
#pragma once

#include <cmath>
#include <cstddef>

#include "rvc/error.hpp"

namespace rvc::camera::detail {

/// Throws InvalidInput naming the first non-finite coordinate of n x 3 model points and
/// n x 2 pixels.
inline void check_correspondences(const double* points3d, const double* points2d, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(points3d[3 * i + c]))
        throw InvalidInput(str("points3d[", i, ", ", c, "]=", points3d[3 * i + c], " is not finite"));
    for (int c = 0; c < 2; ++c)
      if (!std::isfinite(points2d[2 * i + c]))
        throw InvalidInput(str("points2d[", i, ", ", c, "]=", points2d[2 * i + c], " is not finite"));
  }
}

}  // namespace rvc::camera::detail
