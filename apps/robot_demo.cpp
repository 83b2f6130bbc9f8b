// Robot kinematics with rvc::robot: a UR5's FK and all its IK solutions, the reach of every UR
// preset, and a 7-joint arm from a modified DH table solved by numeric IK.
#include <cstdio>

#include "rvc/robot/franka_panda.hpp"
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

  for (const UrModel m : ur_models()) {
    const UniversalRobot ur(m);
    const UrGeometry& g = ur.geometry();
    std::printf("%-6s reach |a2| + |a3| = %.4f m, base speed %.0f deg/s, %zu IK solutions at q\n", ur_name(m),
                std::abs(g.a2 + g.a3), ur.velocity_limits()[0] * 180 / M_PI, ur.ik(ur.fk(q)).size());
  }

  // The Franka Panda (Franka's modified DH table): 7 joints, numeric IK.
  const SerialRobot panda = franka_panda();
  Eigen::VectorXd qp(7), seed = Eigen::VectorXd::Zero(7);
  qp << 0.2, 0.3, -0.2, -2.0, 0.1, 2.2, 0.6;
  seed[3] = -1.5, seed[5] = 1.5;
  const auto rp = panda.ik_numeric(panda.fk(qp), seed);
  std::printf("7-joint arm: numeric IK %s after %d attempt(s), error %.1e m, %.1e rad\n",
              rp.success ? "solved" : "failed", rp.attempts, rp.position_error, rp.rotation_error);
  return sols.empty() || !rp.success ? 1 : 0;
}
