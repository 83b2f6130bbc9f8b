// Rotation-vector calculus on SO(3): the exponential and logarithm, the right Jacobian and
// its inverse and derivative. For R(t) = Exp(theta(t)) the body angular velocity is
// Jr(theta) theta', and its derivative Jr(theta) theta'' + d/dt[Jr(theta)] theta'.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace rvc::traj::detail {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

/// The coefficients of Jr(theta) = I - c1 [theta]x + c2 [theta]x^2 at the angle a:
/// c1 = (1 - cos a) / a^2, c2 = (a - sin a) / a^3, and d1 = c1'(a) / a, d2 = c2'(a) / a
/// (so that d/dt c = d (theta . theta')). Taylor series below a = 0.25, where the closed
/// forms lose digits to cancellation (their truncation error there is below 2e-16).
struct JrCoefficients {
  double c1, c2, d1, d2;
  explicit JrCoefficients(double a) {
    const double a2 = a * a;
    if (a < 0.25) {
      c1 = 0.5 - a2 / 24 * (1 - a2 / 30 * (1 - a2 / 56 * (1 - a2 / 90 * (1 - a2 / 132))));
      c2 = 1.0 / 6 - a2 / 120 * (1 - a2 / 42 * (1 - a2 / 72 * (1 - a2 / 110 * (1 - a2 / 156))));
      d1 = -1.0 / 12 + a2 / 180 * (1 - a2 * 3 / 112 * (1 - a2 * 4 / 270 * (1 - a2 * 5 / 528)));
      d2 = -1.0 / 60 + a2 / 1260 * (1 - a2 * 3 / 144 * (1 - a2 * 4 / 330 * (1 - a2 * 5 / 624)));
    } else {
      const double s = std::sin(a), c = std::cos(a);
      c1 = (1 - c) / a2;
      c2 = (a - s) / (a2 * a);
      d1 = (a * s - 2 * (1 - c)) / (a2 * a2);
      d2 = (a * (1 - c) - 3 * (a - s)) / (a2 * a2 * a);
    }
  }
};

inline Eigen::Matrix3d exp_so3(const Eigen::Vector3d& theta) {
  const double a = theta.norm();
  if (a == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, theta / a).toRotationMatrix();
}

/// The unit quaternion of the rotation vector theta (any angle: past pi its w is negative).
inline Eigen::Quaterniond exp_quat(const Eigen::Vector3d& theta) {
  const double a = theta.norm();
  if (a == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, theta / a));
}

/// The rotation vector of a unit quaternion on its own branch: angle 2 atan2(|v|, w) in
/// [0, 2 pi), so that exp_quat gives back q itself (not -q); continuous along a path of
/// quaternions that avoids -1.
inline Eigen::Vector3d log_quat(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s == 0.0) return Eigen::Vector3d::Zero();
  return 2.0 * std::atan2(s, q.w()) / s * v;
}

/// The rotation vector of a unit quaternion (angle in [0, pi]: the shorter way).
inline Eigen::Vector3d log_so3(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s == 0.0) return Eigen::Vector3d::Zero();
  const double w = q.w();
  // angle = 2 atan2(s, |w|), with the axis flipped for w < 0 (the shorter way round).
  const double angle = 2.0 * std::atan2(s, std::abs(w));
  return (w < 0 ? -angle : angle) / s * v;
}

inline Eigen::Matrix3d jr(const Eigen::Vector3d& theta, const JrCoefficients& k) {
  const Eigen::Matrix3d S = skew(theta);
  return Eigen::Matrix3d::Identity() - k.c1 * S + k.c2 * S * S;
}

/// Jr(theta)^-1 = I + [theta]x / 2 + (1/a^2 - cot(a/2) / (2a)) [theta]x^2 (a < 2 pi).
inline Eigen::Matrix3d jr_inverse(const Eigen::Vector3d& theta) {
  const double a = theta.norm(), a2 = a * a;
  const double e = a < 0.25 ? 1.0 / 12 + a2 / 720 * (1 + a2 / 42 * (1 + a2 / 40 * (1 + a2 / 39.6)))
                            : 1.0 / a2 - 1.0 / (2.0 * a * std::tan(a / 2));
  const Eigen::Matrix3d S = skew(theta);
  return Eigen::Matrix3d::Identity() + 0.5 * S + e * S * S;
}

/// d/dt[Jr(theta)] v for theta' = u: the part of the angular acceleration that the
/// velocity makes (with v = u, the term of the body angular acceleration above).
inline Eigen::Vector3d jr_dot(const Eigen::Vector3d& theta, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                              const JrCoefficients& k) {
  const double rate = theta.dot(u);
  const Eigen::Vector3d tv = theta.cross(v);
  return -k.d1 * rate * tv - k.c1 * u.cross(v) + k.d2 * rate * theta.cross(tv) +
         k.c2 * (u.cross(tv) + theta.cross(u.cross(v)));
}

}  // namespace rvc::traj::detail
