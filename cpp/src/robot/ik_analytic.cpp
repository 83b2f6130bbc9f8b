// Closed-form inverse kinematics of the UR5 (after K. Hawkins, "Analytic inverse
// kinematics for the Universal Robots UR-5/UR-10 arms", 2013), with the standard DH frames
// of ur5.hpp: q1 from the wrist centre, q5 and q6 from the flange orientation, q2, q3 from
// the planar elbow (in the x-y plane of frame 1) and q4 from what remains.
#include <algorithm>
#include <cmath>

#include "dh.hpp"
#include "rvc/error.hpp"
#include "rvc/robot/ur5.hpp"

namespace rvc::robot {
namespace {

using detail::dh;
using detail::rigid_inverse;

double wrap(double x) {  // (-pi, pi]; floor is an instruction, std::remainder a library call
  x -= 2 * M_PI * std::floor((x + M_PI) / (2 * M_PI));
  return x <= -M_PI ? x + 2 * M_PI : (x > M_PI ? x - 2 * M_PI : x);
}

}  // namespace

std::vector<Vector6d> UR5::ik(const Eigen::Isometry3d& T, double q6_free) const {
  Vector6d buf[8];
  const int n = ik(T, q6_free, buf);
  return std::vector<Vector6d>(buf, buf + n);
}

int UR5::ik(const Eigen::Isometry3d& T, double q6_free, Vector6d out[8]) const {
  if (!T.matrix().allFinite()) throw InvalidInput("target pose is not finite");
  const double rerr = (T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity()).norm();
  if (rerr > 1e-6 || T.linear().determinant() < 0)
    throw InvalidInput(str("target rotation is not a rotation matrix (|R^T R - I| = ", rerr, ")"));
  if (!std::isfinite(q6_free)) throw InvalidInput(str("q6_free=", q6_free, " is not finite"));
  const Eigen::Isometry3d T06i = T * tool_inv_;
  const Eigen::Matrix4d& T06 = T06i.matrix();
  const double d4 = kDH[3].d, d6 = kDH[5].d, a2 = kDH[1].a, a3 = kDH[2].a;

  // q1: the wrist centre P05 must lie outside the cylinder of radius d4 about the base axis.
  const Eigen::Vector3d P05 = T06i * Eigen::Vector3d(0, 0, -d6);
  const double R = std::hypot(P05.x(), P05.y());
  if (R < d4 - 1e-10)  // R = d4 is the shoulder singularity: the two q1 roots meet
    throw Unreachable(str("the wrist centre is ", d4 - R, " m inside the cylinder of radius d4=", d4,
                          " m about the base axis"));
  const double phi = std::atan2(P05.y(), P05.x()), psi = std::acos(std::min(1.0, d4 / R));
  int count = 0;
  double worst_reach = INFINITY;  // smallest violation of the elbow's reach, for the message
  for (double q1 : {phi + psi + M_PI / 2, phi - psi + M_PI / 2}) {
    const double s1 = std::sin(q1), c1 = std::cos(q1);
    const double arg5 = (T06(0, 3) * s1 - T06(1, 3) * c1 - d4) / d6;  // cos q5 from the position
    if (std::abs(arg5) > 1.0 + 1e-9) continue;
    // q5 from the flange's z axis in frame 1, (-s5 c234, -s5 s234, c5): |sin q5| is a hypot,
    // accurate near the wrist singularity where acos(cos q5) loses half the digits.
    const Eigen::Isometry3d A1inv = rigid_inverse(dh(0, q1));
    const Eigen::Vector3d z1 = A1inv.linear() * T06.block<3, 1>(0, 2);
    const double s5abs = std::hypot(z1.x(), z1.y());
    for (double q5 : {std::atan2(s5abs, z1.z()), std::atan2(-s5abs, z1.z())}) {
      const double s5 = std::sin(q5);
      // At the wrist singularity q6 is free: the documented choice q6_free.
      const double q6 = std::abs(s5) < 1e-12
                            ? q6_free
                            : std::atan2((-T06(0, 1) * s1 + T06(1, 1) * c1) / s5, (T06(0, 0) * s1 - T06(1, 0) * c1) / s5);
      const Eigen::Isometry3d T14 = A1inv * T06i * rigid_inverse(dh(5, q6)) * rigid_inverse(dh(4, q5));
      const double x = T14.translation().x(), y = T14.translation().y(), r2 = x * x + y * y;
      const double c3 = (r2 - a2 * a2 - a3 * a3) / (2 * a2 * a3);
      if (std::abs(c3) > 1.0 + 1e-12) {
        const double r = std::sqrt(r2);
        worst_reach = std::min(worst_reach, c3 > 0 ? r - std::abs(a2 + a3) : std::abs(std::abs(a2) - std::abs(a3)) - r);
        continue;
      }
      const double a3c = std::acos(std::clamp(c3, -1.0, 1.0));
      for (double q3 : {a3c, -a3c}) {
        const double q2 = std::atan2(y, x) - std::atan2(a3 * std::sin(q3), a2 + a3 * std::cos(q3));
        const Eigen::Matrix3d R34 = (dh(1, q2).linear() * dh(2, q3).linear()).transpose() * T14.linear();
        const double q4 = std::atan2(R34(1, 0), R34(0, 0));
        Vector6d q;
        q << q1, q2, q3, q4, q5, q6;
        bool inside = true;
        for (int i = 0; i < 6 && inside; ++i) {
          double v = wrap(q[i]);
          if (v > upper_[i]) v -= 2 * M_PI;
          if (v < lower_[i]) v += 2 * M_PI;
          inside = v >= lower_[i] && v <= upper_[i];
          q[i] = v;
        }
        if (!inside) continue;
        // The FK check: |dp| and |dR|_F (which is sqrt(8) sin(angle/2), the angle to rounding).
        const Eigen::Isometry3d F = fk(q);
        if ((F.translation() - T.translation()).squaredNorm() > 1e-16 ||
            (F.linear() - T.linear()).squaredNorm() > 1e-16)
          continue;
        bool duplicate = false;
        for (int o = 0; o < count; ++o) duplicate |= (out[o] - q).cwiseAbs().maxCoeff() < 1e-9;
        if (!duplicate && count < 8) out[count++] = q;
      }
    }
  }
  if (count == 0) {
    if (std::isfinite(worst_reach))
      throw Unreachable(str("the pose is ", worst_reach, " m outside the elbow's reach (|a2| + |a3| = ",
                            std::abs(a2 + a3), " m)"));
    throw Unreachable("no joint configuration within the limits reaches this pose (orientation out of reach at this position)");
  }
  return count;
}

Vector6d UR5::ik_nearest(const Eigen::Isometry3d& T, const Vector6d& q_ref) const {
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(q_ref[i])) throw InvalidInput(str("q_ref[", i, "]=", q_ref[i], " is not finite"));
  const std::vector<Vector6d> sols = ik(T, q_ref[5]);
  Vector6d best = sols[0];
  double best_d = INFINITY;
  for (Vector6d q : sols) {
    for (int i = 0; i < 6; ++i) {  // the representative nearest q_ref within the limits
      const double k = std::round((q_ref[i] - q[i]) / (2 * M_PI));
      const double c = q[i] + 2 * M_PI * k;
      if (c >= lower_[i] && c <= upper_[i]) q[i] = c;
    }
    const double d = (q - q_ref).norm();
    if (d < best_d) best_d = d, best = q;
  }
  return best;
}

}  // namespace rvc::robot
