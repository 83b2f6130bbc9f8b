// rvc from C++: a trapezoid and a spline, UR5 kinematics, a plane fitted to a cloud, and a
// request that no trajectory satisfies. Prints "name value ..." lines (17 significant digits)
// that tools/check_cpp_example.py compares with the Python module on the same inputs.
#include <cmath>
#include <cstdio>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/robot/universal_robot.hpp"
#include "rvc/traj/cubic_spline.hpp"
#include "rvc/traj/trapezoidal.hpp"
#include "rvc/vision/fitting.hpp"

namespace {

void print(const char* name, const std::vector<double>& values) {
  std::printf("%s", name);
  for (double v : values) std::printf(" %.17g", v);
  std::printf("\n");
}

}  // namespace

int main() {
  using Eigen::VectorXd;
  // A trapezoid from 0 to 1.5 rad under amax = 2 rad/s^2, vmax = 1 rad/s.
  rvc::traj::TrapezoidalRequest request;
  request.amax = VectorXd::Constant(1, 2.0);
  request.vmax = VectorXd::Constant(1, 1.0);
  const auto trapezoid = rvc::traj::trapezoidal(VectorXd::Constant(1, 0.0), VectorXd::Constant(1, 1.5), request);
  print("trapezoid_duration", {trapezoid.duration()});
  for (double t : {0.25, 0.8, 1.9}) print("trapezoid_q_qd", {t, trapezoid(t, 0)[0], trapezoid(t, 1)[0]});

  // A cubic spline through four waypoints with zero end velocities.
  Eigen::VectorXd t(4), v0 = VectorXd::Zero(1), vn = VectorXd::Zero(1);
  t << 0.0, 1.0, 2.5, 4.0;
  rvc::traj::RowMatrix q(4, 1);
  q << 0.0, 1.0, 0.5, 2.0;
  const auto spline = rvc::traj::cubic_spline_velocities(t, q, v0, vn);
  for (double s : {0.5, 1.7, 3.2}) print("spline_q_qd_qdd", {s, spline(s, 0)[0], spline(s, 1)[0], spline(s, 2)[0]});

  // UR5 forward and inverse kinematics.
  const rvc::robot::UniversalRobot ur5(rvc::robot::UrModel::UR5);
  rvc::robot::Vector6d joints;
  joints << 0.3, -1.2, 1.4, -0.5, 1.2, 0.4;
  const Eigen::Isometry3d T = ur5.fk(joints);
  const Eigen::Matrix3d R = T.linear();
  print("fk_position", {T.translation().x(), T.translation().y(), T.translation().z()});
  print("fk_rotation", {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)});
  print("ik_solutions", {static_cast<double>(ur5.ik(T).size())});
  const rvc::robot::Vector6d nearest = ur5.ik_nearest(T, joints);
  print("ik_nearest", {nearest[0], nearest[1], nearest[2], nearest[3], nearest[4], nearest[5]});

  // A plane z = 0.1 x - 0.2 y + 1 sampled on a 20 x 20 grid, every seventh point lifted by 0.5.
  std::vector<double> points;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const double x = 0.05 * i, y = 0.05 * j, k = 20.0 * i + j;
      const double z = 0.1 * x - 0.2 * y + 1.0 + 0.002 * std::sin(k) + (static_cast<int>(k) % 7 == 0 ? 0.5 : 0.0);
      points.insert(points.end(), {x, y, z});
    }
  rvc::vision::RansacOptions options;
  options.threshold = 0.01;
  options.seed = 3;
  const auto plane = rvc::vision::fit_plane(points.data(), points.size() / 3, options);
  print("plane",
        {plane.normal.x(), plane.normal.y(), plane.normal.z(), plane.d, static_cast<double>(plane.inliers.size())});

  // Bad requests throw rvc::Error subclasses whose message names the value and the limit.
  rvc::traj::TrapezoidalRequest infeasible;
  infeasible.duration = 2.0;
  infeasible.amax = VectorXd::Constant(1, 1.0);
  try {
    rvc::traj::trapezoidal(VectorXd::Constant(1, 0.0), VectorXd::Constant(1, 10.0), infeasible);
  } catch (const rvc::Infeasible& e) {
    std::printf("infeasible %s\n", e.what());
  }
  return 0;
}
