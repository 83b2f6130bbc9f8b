// UR5 kinematics with rvc::robot: FK of a configuration, all IK solutions, a numeric solve.
#include <cstdio>

#include "rvc/robot/universal_robot.hpp"

using namespace rvc::robot;

int main() {
  const UniversalRobot robot(UrModel::UR5);
  Vector6d q;
  q << 0.3, -1.2, 1.4, -0.5, 1.2, 0.4;
  const Eigen::Isometry3d T = robot.fk(q);
  std::printf("q = [%.3f %.3f %.3f %.3f %.3f %.3f]\n", q[0], q[1], q[2], q[3], q[4], q[5]);
  std::printf("flange position [%.5f %.5f %.5f], manipulability %.5f\n", T.translation().x(), T.translation().y(),
              T.translation().z(), robot.manipulability(q));
  const auto sols = robot.ik(T);
  std::printf("%zu analytic IK solutions:\n", sols.size());
  for (const auto& s : sols)
    std::printf("  [%8.4f %8.4f %8.4f %8.4f %8.4f %8.4f]  position error %.1e m\n", s[0], s[1], s[2], s[3], s[4], s[5],
                position_error(robot.fk(s), T));
  const auto r = robot.ik_numeric(T, Vector6d::Zero());
  std::printf("numeric IK from zero: %s after %d attempt(s), error %.1e m\n", r.success ? "solved" : "failed",
              r.attempts, r.position_error);
  return 0;
}
