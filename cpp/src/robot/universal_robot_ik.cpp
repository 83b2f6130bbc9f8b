// Closed-form inverse kinematics of the UR arms (after K. Hawkins, "Analytic inverse
// kinematics for the Universal Robots UR-5/UR-10 arms", 2013), with the standard DH frames
// of universal_robot.hpp: q1 from the wrist centre, q5 and q6 from the flange orientation,
// q2, q3 from the planar elbow (in the x-y plane of frame 1) and q4 from what remains.
#include <algorithm>
#include <cmath>

#include "rvc/error.hpp"
#include "rvc/robot/universal_robot.hpp"
#include "target.hpp"

namespace rvc::robot {
namespace {

// Unit-scale quantities only (lengths below a few metres, cosines, sines): no overflow,
// and sqrt is several times cheaper than std::hypot.
inline double norm2(double x, double y) { return std::sqrt(x * x + y * y); }

double wrap(double x) {  // (-pi, pi]; floor is an instruction, std::remainder a library call
  x -= 2 * M_PI * std::floor((x + M_PI) / (2 * M_PI));
  return x <= -M_PI ? x + 2 * M_PI : (x > M_PI ? x - 2 * M_PI : x);
}

/// The DH table of a UR arm with exact cosines and sines of alpha = pi/2, 0, 0, pi/2, -pi/2, 0.
struct Dh {
  double a[6], d[6];
  static constexpr double ca[6] = {0, 1, 1, 0, 0, 1}, sa[6] = {1, 0, 0, 1, -1, 0};
  explicit Dh(const UrGeometry& g) : a{0, g.a2, g.a3, 0, 0, 0}, d{g.d1, 0, 0, g.d4, g.d5, g.d6} {}

  /// Rz(theta) Tz(d) Tx(a) Rx(alpha) of joint i, from cos and sin of theta.
  Eigen::Isometry3d operator()(int i, double ct, double st) const {
    Eigen::Isometry3d A;
    A.linear() << ct, -st * ca[i], st * sa[i], st, ct * ca[i], -ct * sa[i], 0, sa[i], ca[i];
    A.translation() << a[i] * ct, a[i] * st, d[i];
    A.makeAffine();
    return A;
  }
};

/// Inverse of a rigid transform.
inline Eigen::Isometry3d rigid_inverse(const Eigen::Isometry3d& A) {
  Eigen::Isometry3d B;
  B.linear() = A.linear().transpose();
  B.translation() = -(B.linear() * A.translation());
  B.makeAffine();
  return B;
}

}  // namespace

std::vector<Vector6d> UniversalRobot::ik(const Eigen::Isometry3d& T, double q6_free) const {
  Vector6d buf[8];
  const int n = ik(T, q6_free, buf);
  return std::vector<Vector6d>(buf, buf + n);
}

int UniversalRobot::ik(const Eigen::Isometry3d& T, double q6_free, Vector6d out[8]) const {
  detail::require_target(T);
  if (!std::isfinite(q6_free)) throw InvalidInput(str("q6_free=", q6_free, " is not finite"));
  // The free angle is used reduced to (-pi, pi]: the returned q6 and the FK check then use
  // the same angle, whatever its magnitude.
  const double q6_wrapped = wrap(std::remainder(q6_free, 2 * M_PI));
  const Eigen::Isometry3d T06i = base_inv_ * T * tool_inv_;
  const Dh dh(geometry());
  const Eigen::Matrix4d& T06 = T06i.matrix();
  const double d4 = dh.d[3], d6 = dh.d[5], a2 = dh.a[1], a3 = dh.a[2];

  // q1: the wrist centre P05 must lie outside the cylinder of radius d4 about the base axis.
  const Eigen::Vector3d P05 = T06i * Eigen::Vector3d(0, 0, -d6);
  const double R = norm2(P05.x(), P05.y());
  if (R < d4 - 1e-10)  // R = d4 is the shoulder singularity: the two q1 roots meet
    throw Unreachable(
        str("the wrist centre is ", d4 - R, " m inside the cylinder of radius d4=", d4, " m about the base axis"));
  const double phi = std::atan2(P05.y(), P05.x()), psi = std::acos(std::min(1.0, d4 / R));
  const Eigen::Isometry3d& target_flange = T06i;
  int count = 0;
  double worst_reach = INFINITY;  // smallest violation of the elbow's reach, for the message
  // Each angle is carried with its cosine and sine (c[i], s[i]): they come out of the
  // construction (atan2 arguments, acos), so the transforms and the FK check need no trig.
  double c[6], s[6];
  for (double q1 : {phi + psi + M_PI / 2, phi - psi + M_PI / 2}) {
    c[0] = std::cos(q1), s[0] = std::sin(q1);
    const double arg5 = (T06(0, 3) * s[0] - T06(1, 3) * c[0] - d4) / d6;  // cos q5 from the position
    if (std::abs(arg5) > 1.0 + 1e-9) continue;
    // q5 from the flange's z axis in frame 1, (-s5 c234, -s5 s234, c5): |sin q5| is a hypot,
    // accurate near the wrist singularity where acos(cos q5) loses half the digits.
    const Eigen::Isometry3d A1 = dh(0, c[0], s[0]), A1inv = rigid_inverse(A1);
    const Eigen::Vector3d z1 = A1inv.linear() * T06.block<3, 1>(0, 2);
    const double s5abs = norm2(z1.x(), z1.y()), r5 = norm2(s5abs, z1.z());
    for (double sign5 : {1.0, -1.0}) {
      c[4] = z1.z() / r5, s[4] = sign5 * s5abs / r5;
      const double q5 = std::atan2(s[4], c[4]);
      // At the wrist singularity q6 is free: the documented choice q6_free.
      double q6;
      if (std::abs(s[4]) < 1e-12) {
        q6 = q6_wrapped, c[5] = std::cos(q6), s[5] = std::sin(q6);
      } else {
        const double y6 = (-T06(0, 1) * s[0] + T06(1, 1) * c[0]) / s[4],
                     x6 = (T06(0, 0) * s[0] - T06(1, 0) * c[0]) / s[4];
        const double r6 = norm2(x6, y6);
        q6 = std::atan2(y6, x6), c[5] = x6 / r6, s[5] = y6 / r6;
      }
      const Eigen::Isometry3d A5 = dh(4, c[4], s[4]), A6 = dh(5, c[5], s[5]), A56 = A5 * A6;
      const Eigen::Isometry3d T14 = A1inv * T06i * rigid_inverse(A56);
      const double x = T14.translation().x(), y = T14.translation().y(), r2 = x * x + y * y;
      const double c3 = (r2 - a2 * a2 - a3 * a3) / (2 * a2 * a3);
      if (std::abs(c3) > 1.0 + 1e-12) {
        const double r = std::sqrt(r2);
        worst_reach = std::min(worst_reach, c3 > 0 ? r - std::abs(a2 + a3) : std::abs(std::abs(a2) - std::abs(a3)) - r);
        continue;
      }
      for (double sign3 : {1.0, -1.0}) {
        c[2] = std::clamp(c3, -1.0, 1.0), s[2] = sign3 * std::sqrt(std::max(0.0, 1.0 - c[2] * c[2]));
        const double q3 = std::atan2(s[2], c[2]);
        // q2 = atan2(y, x) - atan2(a3 s3, a2 + a3 c3): one atan2 of the angle between the two.
        const double ux = a2 + a3 * c[2], uy = a3 * s[2];
        const double dot = x * ux + y * uy, cross = ux * y - uy * x, r2u = norm2(dot, cross);
        const double q2 = std::atan2(cross, dot);
        c[1] = dot / r2u, s[1] = cross / r2u;
        const Eigen::Isometry3d A23 = dh(1, c[1], s[1]) * dh(2, c[2], s[2]);
        const Eigen::Matrix3d R34 = A23.linear().transpose() * T14.linear();
        const double q4 = std::atan2(R34(1, 0), R34(0, 0)), r4 = norm2(R34(0, 0), R34(1, 0));
        c[3] = R34(0, 0) / r4, s[3] = R34(1, 0) / r4;
        Vector6d q;
        q << q1, q2, q3, q4, q5, q6;
        bool inside = true;
        for (int i = 0; i < 6 && inside; ++i) {
          const Joint& j = joints()[i];
          double v = wrap(q[i]);
          if (v > j.upper) v -= 2 * M_PI;
          if (v < j.lower) v += 2 * M_PI;
          inside = v >= j.lower && v <= j.upper;
          q[i] = v;
        }
        if (!inside) continue;
        // The FK check: |dp| and |dR|_F (which is sqrt(8) sin(angle/2), the angle to rounding).
        const Eigen::Isometry3d F = A1 * (A23 * dh(3, c[3], s[3])) * A56;  // the same product as fk()
        if ((F.translation() - target_flange.translation()).squaredNorm() > 1e-16 ||
            (F.linear() - target_flange.linear()).squaredNorm() > 1e-16)
          continue;
        bool duplicate = false;
        for (int o = 0; o < count; ++o) duplicate |= (out[o] - q).cwiseAbs().maxCoeff() < 1e-9;
        if (!duplicate && count < 8) out[count++] = q;
      }
    }
  }
  if (count == 0) {
    if (std::isfinite(worst_reach))
      throw Unreachable(
          str("the pose is ", worst_reach, " m outside the elbow's reach (|a2| + |a3| = ", std::abs(a2 + a3), " m)"));
    throw Unreachable(
        "no joint configuration within the limits reaches this pose (orientation out of reach at this position)");
  }
  return count;
}

Vector6d UniversalRobot::ik_nearest(const Eigen::Isometry3d& T, const Vector6d& q_ref) const {
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(q_ref[i])) throw InvalidInput(str("q_ref[", i, "]=", q_ref[i], " is not finite"));
  const std::vector<Vector6d> sols = ik(T, q_ref[5]);
  Vector6d best = sols[0];
  double best_d = INFINITY;
  for (Vector6d q : sols) {
    for (int i = 0; i < 6; ++i) {  // the representative nearest q_ref within the limits
      const double k = std::round((q_ref[i] - q[i]) / (2 * M_PI));
      const double c = q[i] + 2 * M_PI * k;
      if (c >= joints()[i].lower && c <= joints()[i].upper) q[i] = c;
    }
    const double d = (q - q_ref).norm();
    if (d < best_d) best_d = d, best = q;
  }
  return best;
}

}  // namespace rvc::robot
