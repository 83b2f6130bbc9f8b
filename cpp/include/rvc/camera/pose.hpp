// Camera pose from 2D-3D correspondences (exterior orientation): Fiore's linear solution,
// Levenberg-Marquardt refinement of the reprojection error and RANSAC around both.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rvc/camera/intrinsics.hpp"

namespace rvc::camera {

/// World (model) to camera: x_cam = R x_world + t; the camera looks along +z, image x to
/// the right and y down (OpenCV's axes). The camera centre in the world is -R^T t.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

/// P. D. Fiore, "Efficient linear solution of exterior orientation", IEEE TPAMI 23(2), 2001.
/// `points3d` is n x 3, `points2d` n x 2 (pixels, row-major). The rays K^-1 [u v 1]^T are
/// normalised to unit length; every row r of diag(lambda) U^T lies in the row space of
/// A = [X; 1^T] (4 x n, rank 4, or 3 when the points are coplanar), so with an orthonormal
/// basis Q of that row space the depths maximise |C^T lambda| with C = [D_1 Q, D_2 Q, D_3 Q]
/// (D_r the diagonal of the r-th ray coordinate): lambda = C v for the leading eigenvector v
/// of the 12 x 12 (9 x 9 when coplanar) matrix C^T C, in O(n). The sign makes the depths
/// positive; absolute orientation with scale (Umeyama) between the model points and the
/// scaled rays gives R and t.
/// Throws InvalidInput for non-finite input, n < 4, n < 6 points that are not coplanar,
/// collinear points (relative spread across the line below `planar_tolerance`).
Pose pnp_fiore(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K,
               double planar_tolerance = 1e-9);

/// Whether the points are coplanar: the smallest principal spread over the largest is at
/// most `tolerance` (collinear points count as coplanar).
bool coplanar(const double* points3d, std::size_t n, double tolerance = 1e-9);

/// Least squares absolute orientation with scale (Umeyama 1991): c, R, t minimising
/// sum |dst_i - (c R src_i + t)|^2 over n >= 3 points (n x 3 row-major each), R a rotation.
struct Similarity {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  double scale = 1.0;
};
Similarity umeyama(const double* src, const double* dst, std::size_t n, bool with_scale = true);

/// Pixel coordinates (n x 2 into `uv`) of n world points; points at or behind the camera
/// (z <= 0) give NaN.
void project(const double* points3d, std::size_t n, const Intrinsics& K, const Pose& pose, double* uv);

/// Euclidean reprojection error in pixels of each correspondence (n values into `errors`);
/// +inf for a point at or behind the camera.
void reprojection_errors(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K,
                         const Pose& pose, double* errors);

struct RefineOptions {
  int max_iterations = 100;
  double tolerance = 1e-12;  ///< stop when the relative decrease of the squared error is below it
  void validate() const;
};

struct Refinement {
  Pose pose;
  double rms_px = 0.0;  ///< RMS reprojection error after refinement
  int iterations = 0;
  bool converged = false;
};

/// Levenberg-Marquardt on the sum of squared reprojection errors, over R (left
/// multiplicative update exp([w]x) R) and t, with analytic Jacobians accumulated in O(n).
/// n >= 3. Steps that would put a point behind the camera are rejected.
Refinement refine_pose(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K,
                       const Pose& initial, const RefineOptions& options = {});

struct PnpRansacOptions {
  double threshold_px = 2.0;   ///< inlier reprojection error, > 0
  int max_iterations = 2000;   ///< hard cap on hypotheses
  std::uint64_t seed = 0;      ///< same seed, same data: same result on every platform
  double probability = 0.999;  ///< stop once an all-inlier sample is this likely to have been drawn
  int sample_size = 0;         ///< points per hypothesis: 0 = the minimum (6, or 4 for a coplanar model)
  bool refine = true;          ///< Levenberg-Marquardt on the final inliers
  void validate() const;
};

struct PnpRansacResult {
  Pose pose;
  std::vector<std::int64_t> inliers;  ///< indices into the input, increasing
  double rms_px = 0.0;                ///< RMS reprojection error of the inliers
  int iterations = 0;                 ///< hypotheses drawn
};

/// RANSAC with Fiore hypotheses on random minimal samples, scored by MSAC (truncated
/// squared reprojection error); each new best is re-estimated by Fiore from its inliers
/// while that improves the score (LO-RANSAC), and the adaptive number of iterations follows
/// its inlier ratio. The final inliers are refined by Levenberg-Marquardt and re-selected. Throws InvalidInput for bad
/// options, non-finite input or too few points; when fewer points than a sample agree with any hypothesis the best one
/// is still returned with its few inliers.
PnpRansacResult pnp_ransac(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K,
                           const PnpRansacOptions& options = {});

}  // namespace rvc::camera
