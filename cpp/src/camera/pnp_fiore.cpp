// Fiore's linear exterior orientation in its O(n) form, and absolute orientation with scale.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <vector>

#include "../clones.hpp"
#include "pose_support.hpp"
#include "rvc/camera/pose.hpp"
#include "rvc/error.hpp"

namespace rvc::camera {
namespace {

using Eigen::Index;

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
  // One pass of sums shifted by the first point (no cancellation for far-off clouds).
  const Eigen::Vector3d p0 = X.col(0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
  for (Index i = 0; i < X.cols(); ++i) {
    const Eigen::Vector3d p = X.col(i) - p0;
    sum += p;
    sq.noalias() += p * p.transpose();
  }
  const double inv = 1.0 / static_cast<double>(n);
  s.mean = p0 + sum * inv;
  const Eigen::Matrix3d scatter = sq - sum * sum.transpose() * inv;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  s.axes = eig.eigenvectors();
  s.sigma = (s.axes.transpose() * scatter * s.axes).diagonal().cwiseMax(0.0).cwiseSqrt();
  // A flat direction is buried under the quadratic form's rounding (eps times the largest
  // spread squared): measure the smallest spreads from the projections then.
  if (s.sigma(1) < 1e-4 * s.sigma(2)) {
    s.sigma.setZero();
    for (Index i = 0; i < X.cols(); ++i) s.sigma += (s.axes.transpose() * (X.col(i) - s.mean)).cwiseAbs2();
    s.sigma = s.sigma.cwiseSqrt();
  } else if (s.sigma(0) < 1e-4 * s.sigma(2)) {
    double flat = 0.0;
    for (Index i = 0; i < X.cols(); ++i) flat += std::pow(s.axes.col(0).dot(X.col(i) - s.mean), 2);
    s.sigma(0) = std::sqrt(flat);
  }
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

/// 1 / |(K^-1 [u v 1]^T)| of every pixel: a loop of independent square roots and
/// divisions, which the compiler vectorises (the per-point loop then has neither).
RVC_CLONES void ray_scales(const double* __restrict x, std::size_t n, double ifx, double ify, double cx, double cy,
                           double* __restrict out) {
  for (std::size_t i = 0; i < n; ++i) {
    const double a = (x[2 * i] - cx) * ifx, b = (x[2 * i + 1] - cy) * ify;
    out[i] = 1.0 / std::sqrt(a * a + b * b + 1.0);
  }
}

/// The pose from Fiore's depths for a row space of dimension M (4 general, 3 coplanar).
template <int M>
inline __attribute__((always_inline)) Pose fiore_core(const double* points3d, const double* points2d, std::size_t n,
                                                      const Intrinsics& K, const Spread& s, double* work,
                                                      double& scale_out) {
  constexpr int D = 3 * M;
  constexpr int P = M - 1;                    // centred coordinates in the row-space basis
  constexpr int F = 1 + P + P * (P + 1) / 2;  // monomials 1, q_a, q_a q_b (a <= b)
  const Index nn = static_cast<Index>(n);
  // Row-space basis Q of [X; 1^T]: the constant column q0 = 1/sqrt(n) and the centred
  // coordinates q_a along the P largest principal axes, each of unit norm. Row i of
  // C = [D_1 Q, D_2 Q, D_3 Q] is kron(u_i, q_i), so block (r, s) of C^T C is
  // sum_i u_ri u_si q_i q_i^T: 6 ray products times F monomials, accumulated in O(n).
  double* const q_out = work;  // (P, n) column-major, then the unit rays (3, n), then the ray scales
  double* const u_out = work + P * n;
  Eigen::Matrix<double, P, 3> proj;
  for (int k = 0; k < P; ++k) proj.row(k) = s.axes.col(2 - k).transpose() / s.sigma(2 - k);
  const double ifx = 1.0 / K.fx, ify = 1.0 / K.fy;
  double* const scale_of = work + (P + 3) * n;
  ray_scales(points2d, n, ifx, ify, K.cx, K.cy, scale_of);
  // S = sum_i w_i f_i^T (w: the 6 ray products, f: the F monomials), with f held in 4-lane
  // vectors built from registers: the products are one multiply-add per 4 entries in the
  // vector builds (this function is one), and no value is stored and read back.
  typedef double Lanes __attribute__((vector_size(32)));
  constexpr int L = (F + 3) / 4;
  Lanes acc[6][L];
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < L; ++c) acc[r][c] = Lanes{0.0, 0.0, 0.0, 0.0};
  const double m0 = s.mean(0), m1 = s.mean(1), m2 = s.mean(2);
  for (Index i = 0; i < nn; ++i) {
    const double d0 = points3d[3 * i] - m0, d1 = points3d[3 * i + 1] - m1, d2 = points3d[3 * i + 2] - m2;
    double q[P];
    for (int a = 0; a < P; ++a) q[a] = proj(a, 0) * d0 + proj(a, 1) * d1 + proj(a, 2) * d2;
    const double k = scale_of[i];
    const double u0 = (points2d[2 * i] - K.cx) * ifx * k, u1 = (points2d[2 * i + 1] - K.cy) * ify * k, u2 = k;
    for (int a = 0; a < P; ++a) q_out[P * i + a] = q[a];
    u_out[3 * i] = u0, u_out[3 * i + 1] = u1, u_out[3 * i + 2] = u2;
    Lanes fv[L];
    if constexpr (P == 3) {
      fv[0] = Lanes{1.0, q[0], q[1], q[2]};
      fv[1] = Lanes{q[0] * q[0], q[0] * q[1], q[0] * q[2], q[1] * q[1]};
      fv[2] = Lanes{q[1] * q[2], q[2] * q[2], 0.0, 0.0};
    } else {
      fv[0] = Lanes{1.0, q[0], q[1], q[0] * q[0]};
      fv[1] = Lanes{q[0] * q[1], q[1] * q[1], 0.0, 0.0};
    }
    const double w[6] = {u0 * u0, u0 * u1, u0 * u2, u1 * u1, u1 * u2, u2 * u2};
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < L; ++c) acc[r][c] += w[r] * fv[c];
  }
  Eigen::Matrix<double, 6, F> S;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < F; ++c) S(r, c) = acc[r][c / 4][c % 4];
  const double q0 = 1.0 / std::sqrt(static_cast<double>(n));
  int pair_index[P][P];
  for (int a = 0, k = 1 + P; a < P; ++a)
    for (int b = a; b < P; ++b) pair_index[a][b] = pair_index[b][a] = k++;
  constexpr int ray_pair[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
  Eigen::Matrix<double, D, D> CtC;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const auto row = S.row(ray_pair[r][c]);
      for (int a = 0; a < M; ++a)
        for (int b = 0; b < M; ++b) {
          double value;
          if (a == 0 && b == 0)
            value = q0 * q0 * row(0);
          else if (a == 0)
            value = q0 * row(b);
          else if (b == 0)
            value = q0 * row(a);
          else
            value = row(pair_index[a - 1][b - 1]);
          CtC(r * M + a, c * M + b) = value;
        }
    }
  const Eigen::Matrix<double, D, 1> v = leading_eigenvector<D>(CtC);

  // Depths lambda_i = sum_r u_ri (q_i . v_r), then Umeyama from the model points to the
  // scaled rays, in one pass: the sums are linear in lambda, so the sign that makes the
  // depths positive is applied at the end; the model points are centred, so the
  // cross-covariance needs no mean of the rays.
  Eigen::Matrix<double, 3, P> V;
  Eigen::Vector3d v0;
  for (int r = 0; r < 3; ++r) {
    v0(r) = q0 * v(r * M);
    V.row(r) = v.template segment<P>(r * M + 1).transpose();
  }
  double lambda_sum = 0.0, xvar = 0.0;
  Eigen::Vector3d ysum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (Index i = 0; i < nn; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d::Map(u_out + 3 * i);
    const double lambda = u.dot(v0 + V * Eigen::Matrix<double, P, 1>::Map(q_out + P * i));
    const Eigen::Vector3d y = lambda * u;
    const Eigen::Vector3d p = Eigen::Vector3d::Map(points3d + 3 * i) - s.mean;
    lambda_sum += lambda;
    ysum += y;
    cov.noalias() += y * p.transpose();
    xvar += p.squaredNorm();
  }
  if (lambda_sum < 0.0) {
    ysum = -ysum;
    cov = -cov;
  }
  const Eigen::Vector3d ymean = ysum / static_cast<double>(n);
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d d = Eigen::Vector3d::Ones();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) d(2) = -1.0;
  Pose pose;
  pose.R = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
  const double scale = svd.singularValues().dot(d) / xvar;  // ymean + scale R (x - mean) = y
  scale_out = scale;
  pose.t = ymean / scale - pose.R * s.mean;
  return pose;
}

// Built for AVX2 + FMA too (the per-point sums are most of the time); no exception may leave
// a clone, so the degenerate case is reported through `scale` and thrown by the caller.
RVC_CLONES Pose fiore_core4(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K,
                            const Spread& s, double* work, double& scale) {
  return fiore_core<4>(points3d, points2d, n, K, s, work, scale);
}

RVC_CLONES Pose fiore_core3(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K,
                            const Spread& s, double* work, double& scale) {
  return fiore_core<3>(points3d, points2d, n, K, s, work, scale);
}

Pose fiore_pose(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K, const Spread& s,
                bool planar) {
  // The scratch is allocated here, outside the clones: nothing inside them can throw.
  thread_local std::vector<double> work;
  work.resize(7 * n);
  double scale = 0.0;
  const Pose pose = planar ? fiore_core3(points3d, points2d, n, K, s, work.data(), scale)
                           : fiore_core4(points3d, points2d, n, K, s, work.data(), scale);
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw InvalidInput(str("the depth system of the n=", n, " points is degenerate (scale ", scale, ")"));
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
  detail::check_correspondences(points3d, points2d, n);
  const Spread s = principal_spread(points3d, n);
  if (!(s.sigma(1) > planar_tolerance * s.sigma(2)) || s.sigma(2) == 0.0)
    throw InvalidInput(str("the n=", n, " model points are collinear (spread across the line ", s.sigma(1),
                           " vs along it ", s.sigma(2), "): the pose is not determined"));
  const bool planar = s.sigma(0) <= planar_tolerance * s.sigma(2);
  if (!planar && n < 6)
    throw InvalidInput(str("Fiore's method needs at least 6 points that are not coplanar, got n=", n,
                           " (4 suffice when they are coplanar)"));

  return fiore_pose(points3d, points2d, n, K, s, planar);
}

void project(const double* points3d, std::size_t n, const Intrinsics& K, const Pose& pose, double* uv) {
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

void reprojection_errors(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K,
                         const Pose& pose, double* errors) {
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d c = pose.R * Eigen::Vector3d::Map(points3d + 3 * i) + pose.t;
    if (c.z() > 0.0) {
      const double du = K.fx * c.x() / c.z() + K.cx - points2d[2 * i];
      const double dv = K.fy * c.y() / c.z() + K.cy - points2d[2 * i + 1];
      errors[i] = std::sqrt(du * du + dv * dv);
    } else {
      errors[i] = HUGE_VAL;
    }
  }
}

}  // namespace rvc::camera
