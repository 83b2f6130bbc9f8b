// Levenberg-Marquardt refinement of a camera pose on the reprojection error.
#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>

#include "pose_support.hpp"
#include "rvc/camera/pose.hpp"
#include "rvc/error.hpp"

namespace rvc::camera {
namespace {

/// Sum of squared reprojection errors; +inf when a point is at or behind the camera.
double squared_error(const double* X, const double* x, std::size_t n, const Intrinsics& K, const Pose& p) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d c = p.R * Eigen::Vector3d::Map(X + 3 * i) + p.t;
    if (!(c.z() > 0.0)) return HUGE_VAL;
    const double du = K.fx * c.x() / c.z() + K.cx - x[2 * i];
    const double dv = K.fy * c.y() / c.z() + K.cy - x[2 * i + 1];
    sum += du * du + dv * dv;
  }
  return sum;
}

/// Normal equations J^T J and J^T r of the 2n residuals with respect to (w, dt), the
/// update being R <- exp([w]x) R, t <- t + dt.
void normal_equations(const double* X, const double* x, std::size_t n, const Intrinsics& K, const Pose& p,
                      Eigen::Matrix<double, 6, 6>& JtJ, Eigen::Matrix<double, 6, 1>& Jtr) {
  JtJ.setZero();
  Jtr.setZero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a = p.R * Eigen::Vector3d::Map(X + 3 * i);
    const Eigen::Vector3d c = a + p.t;
    const double iz = 1.0 / c.z();
    const double xn = c.x() * iz, yn = c.y() * iz;
    Eigen::Matrix<double, 2, 3> Jp;
    Jp << K.fx * iz, 0.0, -K.fx * xn * iz, 0.0, K.fy * iz, -K.fy * yn * iz;
    Eigen::Matrix3d ax;  // d(exp([w]x) a)/dw at w = 0 is -[a]x
    ax << 0.0, a.z(), -a.y(), -a.z(), 0.0, a.x(), a.y(), -a.x(), 0.0;
    Eigen::Matrix<double, 2, 6> J;
    J.leftCols<3>() = Jp * ax;
    J.rightCols<3>() = Jp;
    const Eigen::Vector2d r(K.fx * xn + K.cx - x[2 * i], K.fy * yn + K.cy - x[2 * i + 1]);
    JtJ.noalias() += J.transpose() * J;
    Jtr.noalias() += J.transpose() * r;
  }
}

}  // namespace

void RefineOptions::validate() const {
  if (max_iterations < 1) throw InvalidInput(str("max_iterations=", max_iterations, " must be at least 1"));
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw InvalidInput(str("tolerance=", tolerance, " must be finite and non-negative"));
}

Refinement refine_pose(const double* points3d, const double* points2d, std::size_t n, const Intrinsics& K,
                       const Pose& initial, const RefineOptions& options) {
  K.validate();
  options.validate();
  if (n < 3) throw InvalidInput(str("pose refinement needs at least 3 correspondences, got n=", n));
  if (!initial.R.allFinite() || !initial.t.allFinite()) throw InvalidInput("the initial pose is not finite");
  if ((initial.R.transpose() * initial.R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || initial.R.determinant() < 0)
    throw InvalidInput(str("the initial R is not a rotation (|R^T R - I|=",
                           (initial.R.transpose() * initial.R - Eigen::Matrix3d::Identity()).norm(), ", det ",
                           initial.R.determinant(), ")"));
  detail::check_correspondences(points3d, points2d, n);
  for (std::size_t i = 0; i < n; ++i) {
    const double z = initial.R.row(2).dot(Eigen::Vector3d::Map(points3d + 3 * i)) + initial.t.z();
    if (!(z > 0.0)) throw InvalidInput(str("point ", i, " is at or behind the initial camera (z=", z, ")"));
  }

  Refinement out;
  out.pose = initial;
  // Re-orthonormalise the start so that the updates stay rotations.
  {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(initial.R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    out.pose.R = svd.matrixU() * svd.matrixV().transpose();
  }
  double cost = squared_error(points3d, points2d, n, K, out.pose);
  double mu = -1.0;
  Eigen::Matrix<double, 6, 6> JtJ;
  Eigen::Matrix<double, 6, 1> Jtr;
  bool fresh = true;
  while (out.iterations < options.max_iterations && cost > 0.0) {
    if (fresh) normal_equations(points3d, points2d, n, K, out.pose, JtJ, Jtr);
    if (mu < 0.0) mu = 1e-3 * JtJ.diagonal().maxCoeff();
    ++out.iterations;
    Eigen::Matrix<double, 6, 6> A = JtJ;
    A.diagonal() += mu * JtJ.diagonal().cwiseMax(1e-12 * JtJ.diagonal().maxCoeff());
    const Eigen::Matrix<double, 6, 1> step = -A.ldlt().solve(Jtr);
    Pose trial = out.pose;
    const Eigen::Vector3d w = step.head<3>();
    const double angle = w.norm();
    if (angle > 0.0) trial.R = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() * out.pose.R;
    trial.t += step.tail<3>();
    const double trial_cost = squared_error(points3d, points2d, n, K, trial);
    if (trial_cost < cost) {
      const double decrease = (cost - trial_cost) / cost;
      out.pose = trial;
      cost = trial_cost;
      mu = std::max(mu / 10.0, 1e-15);
      fresh = true;
      if (decrease < options.tolerance) {
        out.converged = true;
        break;
      }
    } else {
      mu *= 10.0;
      fresh = false;
      if (mu > 1e16 * std::max(1.0, JtJ.diagonal().maxCoeff())) {
        out.converged = true;  // no step decreases the error: a minimum to working precision
        break;
      }
    }
  }
  if (cost == 0.0) out.converged = true;
  out.rms_px = std::sqrt(cost / static_cast<double>(n));
  return out;
}

}  // namespace rvc::camera
