// Canonical frame of a point set: centroid and principal axes of its covariance (PCA).
#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace rvc::vision {

/// Centroid, principal axes (columns, by decreasing variance; right-handed) and the
/// eigenvalues of the covariance (1/N normalisation, decreasing). The canonical coordinates
/// of p are axes^T (p - centroid).
struct Frame {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  /// Third central moments along the first two axes (the sign rule's evidence).
  Eigen::Vector2d skewness = Eigen::Vector2d::Zero();
  /// Rigid transform world-from-canonical (4 x 4): [axes centroid; 0 1].
  Eigen::Matrix4d transform() const;
};

/// PCA of n points (row-major n x 3 doubles) in double precision: moments about a shift
/// near the centroid (the mean of a strided sample), so the covariance keeps its digits.
/// Sign rule: the first two axes point where the third central moment along them is
/// positive (the heavier tail); the third is their cross product. For a shape whose
/// skewness along an axis is zero to rounding, that axis points to the farthest point
/// along it instead. Invariant under rigid motions when the eigenvalues are distinct.
/// Throws InvalidInput for n < 3, non-finite points, or points that span less than a plane.
Frame canonical_frame(const double* points, std::size_t n);

}  // namespace rvc::vision
