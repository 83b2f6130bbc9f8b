// Boundary of an object in an organised cloud: the outer contour of its 2D mask, lifted to
// 3D, split into straight sides fitted with 3D lines, and corners where sides meet.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "rvc/vision/fitting.hpp"

namespace rvc::vision {

struct BoundaryOptions {
  double line_threshold = 0.003;  ///< RANSAC inlier distance of the side lines (metres)
  double epsilon = 0.03;          ///< polygon simplification tolerance, fraction of the contour length
  double trim = 0.15;             ///< fraction of each side dropped at both ends (rounded corners)
  int min_points = 6;             ///< sides with fewer valid 3D points are skipped
  int close_radius = 1;           ///< closing of the mask before tracing (fills dropouts); 0: none
  double max_parallel_deg = 20;   ///< consecutive sides closer to parallel meet in no corner
  std::uint64_t seed = 0;
  void validate() const;
};

struct Boundary {
  std::vector<int> contour;              ///< (M, 2) pixels (u, v) of the outer contour, in order
  std::vector<double> points;            ///< (K, 3) 3D points of its valid pixels (on the plane if given)
  std::vector<int> polygon;              ///< contour indices of the simplified polygon's vertices
  std::vector<Line> lines;               ///< one per kept side, in contour order
  std::vector<Eigen::Vector3d> corners;  ///< corner i: where lines i and i + 1 (cyclically) meet
};

/// Traces the largest outer contour of `mask` (H x W bytes, nonzero = object) and fits it.
/// With `plane`, the 3D points are projected on it first, so sides and corners lie in it.
/// An empty mask gives an empty boundary.
Boundary fit_boundary(const float* xyz, const std::uint8_t* valid, const std::uint8_t* mask, int height, int width,
                      const std::optional<Plane>& plane, const BoundaryOptions& options);

/// The point nearest to both lines (midpoint of their common perpendicular); nullopt when
/// they are parallel to within max_parallel_deg.
std::optional<Eigen::Vector3d> intersect(const Line& a, const Line& b, double max_parallel_deg);

}  // namespace rvc::vision
