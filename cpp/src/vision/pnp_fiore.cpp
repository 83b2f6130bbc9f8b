// Fiore's linear exterior orientation in its O(n) form, and absolute orientation with scale.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/vision/pose.hpp"

namespace rvc::vision {
namespace {

using Eigen::Index;

void check_finite(const double* values, std::size_t n, int columns, const char* what) {
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < columns; ++c)
      if (!std::isfinite(values[i * columns + c]))
        throw InvalidInput(str(what, "[", i, ", ", c, "]=", values[i * columns + c], " is not finite"));
}

/// Principal axes of a point set: centroid, axes (columns, ascending spread) and the
/// spreads |(X - mean)^T axis|.
struct Spread {
  Eigen::Vector3d mean;
  Eigen::Matrix3d axes;
  Eigen::Vector3d sigma;
};

Spread principal_spread(const double* points, std::size_t n) {
  Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic>> X(points, 3, static_cast<Index>(n));
  Spread s;
  s.mean = X.rowwise().mean();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (Index i = 0; i < X.cols(); ++i) {
    const Eigen::Vector3d p = X.col(i) - s.mean;
    scatter.noalias() += p * p.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  s.axes = eig.eigenvectors();
  // Spreads from the projections rather than sqrt(eigenvalue), which would bury a flat
  // direction under the eigenvalues' absolute error (eps times the largest).
  s.sigma.setZero();
  for (Index i = 0; i < X.cols(); ++i) s.sigma += (s.axes.transpose() * (X.col(i) - s.mean)).cwiseAbs2();
  s.sigma = s.sigma.cwiseSqrt();
  return s;
}

/// Leading eigenvector of a symmetric matrix whose eigenvalues lie in [0, 1] (up to
/// rounding) by inverse iteration with the fixed shift 1 + 1e-10, which keeps the shifted
/// matrix positive definite; the full eigensolver when the iteration stalls (nearly equal
/// leading eigenvalues).
template <int D>
Eigen::Matrix<double, D, 1> leading_eigenvector(const Eigen::Matrix<double, D, D>& A) {
  using Vec = Eigen::Matrix<double, D, 1>;
  Eigen::Matrix<double, D, D> shifted = -A;
  shifted.diagonal().array() += 1.0 + 1e-10;
  const Eigen::LDLT<Eigen::Matrix<double, D, D>> ldlt(shifted);
  Vec v;
  for (int k = 0; k < D; ++k) v(k) = 1.0 + 0.1 * k;  // any start not orthogonal to the answer
  v.normalize();
  for (int it = 0; it < 30 && ldlt.info() == Eigen::Success; ++it) {
    Vec w = ldlt.solve(v);
    w.normalize();
    if (w.dot(v) < 0) w = -w;
    const double change = (w - v).squaredNorm();
    v = w;
    if (change < 1e-26) return v;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> eig(A);
  return eig.eigenvectors().col(D - 1);
}

/// The pose from Fiore's depths for a row space of dimension M (4 general, 3 coplanar).
template <int M>
Pose fiore_pose(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K,
                const Spread& s) {
  constexpr int D = 3 * M;
  const Index nn = static_cast<Index>(n);
  // Row-space basis Q: the constant column and the centred coordinates along the M - 1
  // largest principal axes, each scaled to unit norm. Column i of Ct is row i of
  // C = [D_1 Q, D_2 Q, D_3 Q] = kron(u_i, q_i).
  thread_local Eigen::Matrix<double, D, Eigen::Dynamic> Ct;
  thread_local Eigen::Matrix3Xd rays;
  Ct.resize(D, nn);
  rays.resize(3, nn);
  const double q0 = 1.0 / std::sqrt(static_cast<double>(n));
  Eigen::Matrix<double, M - 1, 3> proj;
  for (int k = 0; k < M - 1; ++k) proj.row(k) = s.axes.col(2 - k).transpose() / s.sigma(2 - k);
  const double ifx = 1.0 / K.fx, ify = 1.0 / K.fy;
  for (Index i = 0; i < nn; ++i) {
    Eigen::Matrix<double, M, 1> q;
    q(0) = q0;
    q.template tail<M - 1>() = proj * (Eigen::Vector3d::Map(points3d + 3 * i) - s.mean);
    Eigen::Vector3d u((points2d[2 * i] - K.cx) * ifx, (points2d[2 * i + 1] - K.cy) * ify, 1.0);
    u /= u.norm();
    rays.col(i) = u;
    for (int r = 0; r < 3; ++r) Ct.col(i).template segment<M>(r * M) = u(r) * q;
  }
  Eigen::Matrix<double, D, D> CtC;
  CtC.noalias() = Ct * Ct.transpose();
  const Eigen::Matrix<double, D, 1> v = leading_eigenvector<D>(CtC);

  // Depths lambda = C v, signed positive; then Umeyama from the model points to the
  // scaled rays, accumulated in the same pass (the model points are centred, so the
  // cross-covariance needs no mean of the rays).
  double sign_sum = 0.0;
  for (Index i = 0; i < nn; ++i) sign_sum += Ct.col(i).dot(v);
  const double sign = sign_sum < 0.0 ? -1.0 : 1.0;
  Eigen::Vector3d ysum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  double xvar = 0.0;
  for (Index i = 0; i < nn; ++i) {
    const Eigen::Vector3d y = (sign * Ct.col(i).dot(v)) * rays.col(i);
    const Eigen::Vector3d p = Eigen::Vector3d::Map(points3d + 3 * i) - s.mean;
    ysum += y;
    cov.noalias() += y * p.transpose();
    xvar += p.squaredNorm();
  }
  const Eigen::Vector3d ymean = ysum / static_cast<double>(n);
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d d = Eigen::Vector3d::Ones();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) d(2) = -1.0;
  Pose pose;
  pose.R = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
  const double scale = svd.singularValues().dot(d) / xvar;  // ymean + scale R (x - mean) = y
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw InvalidInput(str("the depth system of the n=", n, " points is degenerate (scale ", scale, ")"));
  pose.t = ymean / scale - pose.R * s.mean;
  return pose;
}

}  // namespace

bool coplanar(const double* points3d, std::size_t n, double tolerance) {
  if (n < 4) return true;
  const Spread s = principal_spread(points3d, n);
  return s.sigma(0) <= tolerance * s.sigma(2);
}

Similarity umeyama(const double* src, const double* dst, std::size_t n, bool with_scale) {
  if (n < 3) throw InvalidInput(str("absolute orientation needs at least 3 point pairs, got n=", n));
  Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic>> S(src, 3, static_cast<Index>(n));
  Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic>> T(dst, 3, static_cast<Index>(n));
  const Eigen::Matrix4d A = Eigen::umeyama(S, T, with_scale);
  Similarity out;
  out.scale = with_scale ? std::cbrt(A.topLeftCorner<3, 3>().determinant()) : 1.0;
  out.R = A.topLeftCorner<3, 3>() / out.scale;
  out.t = A.topRightCorner<3, 1>();
  return out;
}

Pose pnp_fiore(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K,
               double planar_tolerance) {
  K.validate();
  if (!(planar_tolerance >= 0.0 && planar_tolerance < 1.0))
    throw InvalidInput(str("planar_tolerance=", planar_tolerance, " must lie in [0, 1)"));
  if (n < 4) throw InvalidInput(str("Fiore's method needs at least 4 points (coplanar) or 6 (general), got n=", n));
  check_finite(points3d, n, 3, "points3d");
  check_finite(points2d, n, 2, "points2d");
  const Spread s = principal_spread(points3d, n);
  if (!(s.sigma(1) > planar_tolerance * s.sigma(2)) || s.sigma(2) == 0.0)
    throw InvalidInput(str("the n=", n, " model points are collinear (spread across the line ", s.sigma(1),
                           " vs along it ", s.sigma(2), "): the pose is not determined"));
  const bool planar = s.sigma(0) <= planar_tolerance * s.sigma(2);
  if (!planar && n < 6)
    throw InvalidInput(str("Fiore's method needs at least 6 points that are not coplanar, got n=", n,
                           " (4 suffice when they are coplanar)"));

  return planar ? fiore_pose<3>(points3d, points2d, n, K, s) : fiore_pose<4>(points3d, points2d, n, K, s);
}

void project(const double* points3d, std::size_t n, const Pose& pose, const Intrinsics& K, double* uv) {
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d c = pose.R * Eigen::Vector3d::Map(points3d + 3 * i) + pose.t;
    if (c.z() > 0.0) {
      uv[2 * i] = K.fx * c.x() / c.z() + K.cx;
      uv[2 * i + 1] = K.fy * c.y() / c.z() + K.cy;
    } else {
      uv[2 * i] = uv[2 * i + 1] = std::nan("");
    }
  }
}

void reprojection_errors(const double* points3d, const double* points2d, std::size_t n, const Pose& pose,
                         const Intrinsics& K, double* errors) {
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d c = pose.R * Eigen::Vector3d::Map(points3d + 3 * i) + pose.t;
    if (c.z() > 0.0) {
      const double du = K.fx * c.x() / c.z() + K.cx - points2d[2 * i];
      const double dv = K.fy * c.y() / c.z() + K.cy - points2d[2 * i + 1];
      errors[i] = std::hypot(du, dv);
    } else {
      errors[i] = HUGE_VAL;
    }
  }
}

}  // namespace rvc::vision
