// Smooth orientation through waypoint rotations: SQUAD (C1) and a cubic spline in the
// tangent space (C2 on SO(3)), with exact angular velocity and acceleration.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace rvc::traj {

/// How an orientation spline joins its waypoints.
///  - Slerp: the geodesic from each waypoint to the next at constant angular velocity (C0: the
///    angular velocity steps at the waypoints).
///  - Squad: Shoemake's spherical quadrangle interpolation, its inner control points chosen
///    for unequal intervals so that the angular velocity is continuous (C1); at the knot i the
///    body angular velocity is 2 (L[i-1] + L[i]) / (h[i-1] + h[i]), L[i] = log(q[i]^-1 q[i+1])
///    (the half-angle vector of the step) and h[i] the interval.
///  - Cubic: on [t[i], t[i+1]] R(t) = R[i] Exp(theta(t)) with theta a cubic in R^3,
///    theta(t[i]) = 0, theta(t[i+1]) = Log(R[i]^T R[i+1]); the angular velocities at the
///    knots make the angular acceleration continuous (C2); they solve a block-tridiagonal
///    system that is nonlinear through d/dt Jr, by Newton's method.
enum class OrientationMethod { Slerp, Squad, Cubic };

/// A rotation R(t) through waypoint rotations at strictly increasing times.
///
/// Angular velocity w and acceleration dw are in the base frame: dR/dt = [w]x R (the frame of
/// a Jacobian's angular rows). Outside [t0, t1] the spline holds its end rotation with zero
/// w and dw. End conditions: w0 / w1 the angular velocities at t0 / t1 (base frame); when
/// absent, Cubic takes zero angular acceleration there (natural) and Squad its first (last)
/// control point at the waypoint (Shoemake's choice).
class OrientationSpline {
 public:
  /// Throws rvc::InvalidInput naming the value for: fewer than two waypoints, times not
  /// finite or not strictly increasing, non-finite end velocities, and two consecutive
  /// rotations (at least pi - 1e-9) apart, whose geodesic is not unique.
  OrientationSpline(std::vector<double> times, std::vector<Eigen::Quaterniond> rotations, OrientationMethod method,
                    std::optional<Eigen::Vector3d> w0 = std::nullopt, std::optional<Eigen::Vector3d> w1 = std::nullopt);

  const std::vector<double>& times() const { return t_; }
  const std::vector<Eigen::Quaterniond>& rotations() const { return q_; }
  OrientationMethod method() const { return method_; }
  double t0() const { return t_.front(); }
  double t1() const { return t_.back(); }

  /// At n times: R (n, 3, 3) row-major, w and dw (n, 3); any output may be null. Large
  /// calls run on several threads (RVC_NUM_THREADS caps them). Throws rvc::InvalidInput
  /// naming the first non-finite time.
  void sample(const double* t, std::size_t n, double* R, double* w, double* dw) const;

  /// R, w and dw at one time (no checks).
  void eval(double t, Eigen::Matrix3d& R, Eigen::Vector3d& w, Eigen::Vector3d& dw) const;

 private:
  void solve_cubic(std::optional<Eigen::Vector3d> w0, std::optional<Eigen::Vector3d> w1);
  void squad_points(std::optional<Eigen::Vector3d> w0, std::optional<Eigen::Vector3d> w1);
  std::size_t find(double t) const;

  std::vector<double> t_;
  std::vector<Eigen::Quaterniond> q_;  // unit, each on the side of the previous one (dot >= 0)
  std::vector<Eigen::Matrix3d> R_;
  OrientationMethod method_;
  // Cubic: per piece the coefficients of theta(tau) = b1 tau + b2 tau^2 + b3 tau^3.
  std::vector<Eigen::Matrix3d> coef_;
  // Per piece the step Log(R[i]^T R[i+1]). Squad: per knot the inner control point
  // s[i] = q[i] exp(alpha[i]) as a quaternion, and per piece the rotation vector of
  // s[i]^-1 s[i+1] on its own branch (up to 2 pi: quaternion slerps never flip a sign,
  // so that the curve is continuous where two rotations pass pi apart).
  std::vector<Eigen::Vector3d> step_, alpha_, inner_step_;
  std::vector<Eigen::Quaterniond> s_;
};

}  // namespace rvc::traj
