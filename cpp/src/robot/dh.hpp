// The standard DH transform of one UR5 joint as an affine 3x4 (internal).
#pragma once

#include <cmath>

#include "rvc/robot/ur5.hpp"

namespace rvc::robot::detail {

/// cos and sin of each joint's alpha, computed once.
struct AlphaTrig {
  double c[6], s[6];
  AlphaTrig() {
    for (int i = 0; i < 6; ++i) c[i] = std::cos(UR5::kDH[i].alpha), s[i] = std::sin(UR5::kDH[i].alpha);
    for (int i = 0; i < 6; ++i) {  // exact zeros for alpha = +-pi/2 and 0
      if (std::abs(c[i]) < 1e-15) c[i] = 0.0;
      if (std::abs(s[i]) < 1e-15) s[i] = 0.0;
    }
  }
};

inline const AlphaTrig& alpha_trig() {
  static const AlphaTrig t;
  return t;
}

/// Rz(theta) Tz(d) Tx(a) Rx(alpha) of joint i, from cos and sin of theta.
inline Eigen::Isometry3d dh(int i, double ct, double st) {
  const double ca = alpha_trig().c[i], sa = alpha_trig().s[i];
  const DH& p = UR5::kDH[i];
  Eigen::Isometry3d A;
  A.linear() << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0, sa, ca;
  A.translation() << p.a * ct, p.a * st, p.d;
  A.makeAffine();
  return A;
}

inline Eigen::Isometry3d dh(int i, double theta) { return dh(i, std::cos(theta), std::sin(theta)); }

/// Inverse of a rigid transform.
inline Eigen::Isometry3d rigid_inverse(const Eigen::Isometry3d& A) {
  Eigen::Isometry3d B;
  B.linear() = A.linear().transpose();
  B.translation() = -(B.linear() * A.translation());
  B.makeAffine();
  return B;
}

}  // namespace rvc::robot::detail
