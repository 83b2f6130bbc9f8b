// Plans a trapezoid and a septic polynomial with rvc::traj and prints a few samples.
#include <cmath>
#include <cstdio>

#include "rvc/traj/bspline.hpp"
#include "rvc/traj/cubic_spline.hpp"
#include "rvc/traj/double_s.hpp"
#include "rvc/traj/orientation_spline.hpp"
#include "rvc/traj/path.hpp"
#include "rvc/traj/polynomial.hpp"
#include "rvc/traj/time_optimal.hpp"
#include "rvc/traj/trapezoidal.hpp"

using namespace rvc::traj;

static void print(const char* name, const PiecewisePolynomial& tr) {
  std::printf("%s: %d piece(s), degree %d, duration %.4f s\n", name, tr.pieces(), tr.degree(), tr.duration());
  std::printf("%8s %12s %12s %12s %12s\n", "t", "q", "qd", "qdd", "qddd");
  for (int i = 0; i <= 8; ++i) {
    const double t = tr.t0() + tr.duration() * i / 8.0;
    std::printf("%8.4f %12.6f %12.6f %12.6f %12.6f\n", t, tr(t, 0)[0], tr(t, 1)[0], tr(t, 2)[0], tr(t, 3)[0]);
  }
}

int main() {
  TrapezoidalRequest r;
  r.amax = Eigen::VectorXd::Constant(1, 3.0);
  r.vmax = Eigen::VectorXd::Constant(1, 4.0);
  r.v0 = Eigen::VectorXd::Constant(1, -3.0);
  r.v1 = Eigen::VectorXd::Constant(1, 2.0);
  print("trapezoid 5 -> -5 (amax=3, vmax=4, v0=-3, v1=2)",
        trapezoidal(Eigen::VectorXd::Constant(1, 5.0), Eigen::VectorXd::Constant(1, -5.0), r));

  DoubleSRequest ds;
  ds.vmax = Eigen::VectorXd::Constant(1, 5.0);
  ds.amax = Eigen::VectorXd::Constant(1, 10.0);
  ds.jmax = Eigen::VectorXd::Constant(1, 30.0);
  ds.v0 = Eigen::VectorXd::Constant(1, 1.0);
  print("double S 0 -> 10 (vmax=5, amax=10, jmax=30, v0=1)",
        double_s(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 10.0), ds));

  // A two-joint path q(s) (a natural cubic spline through three waypoints), timed for minimum
  // time under joint velocity and acceleration limits.
  Eigen::VectorXd sk(3);
  sk << 0, 0.5, 1;
  Eigen::MatrixXd wp(3, 2);
  wp << 0, 0, 1, 0.5, 0.5, 2;
  const PiecewisePolynomial joint_path =
      cubic_spline_end_accelerations(sk, wp, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  const PiecewisePolynomial fastest = time_optimal(joint_path, Eigen::Vector2d(1, 2), Eigen::Vector2d(2, 3));
  std::printf("time-optimal: %d pieces, duration %.4f s, ends at (%.4f, %.4f)\n", fastest.pieces(), fastest.duration(),
              fastest(fastest.t1())[0], fastest(fastest.t1())[1]);

  PolynomialEnd start{Eigen::VectorXd::Constant(1, 2.0), Eigen::VectorXd::Constant(1, 1.0),
                      Eigen::VectorXd::Constant(1, 2.0), Eigen::VectorXd::Constant(1, 2.0)};
  PolynomialEnd end{Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd(), Eigen::VectorXd::Constant(1, 2.0),
                    Eigen::VectorXd()};
  print("septic 2 -> 1 on [1, 2]", polynomial(start, end, 1.0, 2.0, 7));

  Eigen::VectorXd t(5), q(5);
  t << 0, 2, 4, 8, 10;
  q << 10, 20, 0, 30, 40;
  const Eigen::VectorXd v0 = Eigen::VectorXd::Constant(1, 5.0), vn = Eigen::VectorXd::Constant(1, 2.0);
  print("cubic spline (Thomas), v0=5, vn=2", cubic_spline_velocities(t, q, v0, vn));
  Eigen::VectorXd w(5);
  w << INFINITY, 1, 1, 1, INFINITY;
  print("smoothing spline, mu=0.5", smoothing_spline(t, q, 0.5, w, v0, vn));
  print("B-spline of degree 4 (not-a-knot knots)", bspline(t, q, 4, not_a_knot_knots(t, 4)));

  // A square corner rounded by an arc, followed with a trapezoidal timing law.
  const Path path = Path({line({0, 0, 0}, {1, 0, 0}), line({1, 0, 0}, {1, 1, 0})}).blended(0.2);
  TrapezoidalRequest timing;
  timing.amax = Eigen::VectorXd::Constant(1, 1.0);
  timing.vmax = Eigen::VectorXd::Constant(1, 0.5);
  const CartesianTrajectory ct(
      path, trapezoidal(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, path.length()), timing),
      Orientation::Frenet);
  std::printf("cartesian: %zu segments, length %.4f m, duration %.4f s\n", path.segments().size(), path.length(),
              ct.timing().duration());
  std::printf("%8s %30s %30s\n", "t", "p", "v");
  for (int i = 0; i <= 6; ++i) {
    const double ti = ct.timing().t1() * i / 6.0;
    double p[3], v[3];
    ct.sample(&ti, 1, nullptr, p, v, nullptr, nullptr, nullptr, nullptr);
    std::printf("%8.4f %9.4f %9.4f %9.4f   %9.4f %9.4f %9.4f\n", ti, p[0], p[1], p[2], v[0], v[1], v[2]);
  }

  // The tool turned through three orientations along the same path: a C2 orientation spline
  // in arc length (0, half way, the end), its angular velocity in the base frame.
  const double L = path.length();
  const std::vector<Eigen::Quaterniond> turns = {
      Eigen::Quaterniond::Identity(), Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ())),
      Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d(0, 1, 1).normalized()))};
  const CartesianTrajectory turning(path,
                                    trapezoidal(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, L), timing),
                                    OrientationSpline({0.0, 0.5 * L, L}, turns, OrientationMethod::Cubic));
  std::printf("orientation spline (cubic, 3 waypoints along the path)\n%8s %30s %30s\n", "t", "x axis", "w [rad/s]");
  for (int i = 0; i <= 6; ++i) {
    const double ti = turning.timing().t1() * i / 6.0;
    double R[9], w[3];
    turning.sample(&ti, 1, nullptr, nullptr, nullptr, nullptr, nullptr, R, nullptr, w);
    std::printf("%8.4f %9.4f %9.4f %9.4f   %9.4f %9.4f %9.4f\n", ti, R[0], R[3], R[6], w[0], w[1], w[2]);
  }
  return 0;
}
