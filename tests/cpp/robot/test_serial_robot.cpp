#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "rvc/error.hpp"
#include "rvc/robot/serial_robot.hpp"

using namespace rvc::robot;

namespace {

std::vector<DhRow> random_table(std::mt19937& rng, const std::string& types) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<DhRow> t;
  for (char c : types)
    t.push_back({u(rng), 2 * u(rng), u(rng), u(rng), c == 'P' ? JointType::Prismatic : JointType::Revolute});
  return t;
}

Eigen::VectorXd random_q(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = u(rng);
  return q;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(SerialRobot, BothConventionsMatchKdlAndFiniteDifferences) {
  std::mt19937 rng(1);
  for (DhConvention conv : {DhConvention::Standard, DhConvention::Modified}) {
    const std::string types = "RRPRRRR";
    const std::vector<double> lo(types.size(), -2.0), hi(types.size(), 2.0);
    const SerialRobot r = SerialRobot::from_dh(random_table(rng, types), conv, lo, hi);
    ASSERT_EQ(r.dof(), 7);
    for (int n = 0; n < 50; ++n) {
      const Eigen::VectorXd q = random_q(rng, r.dof());
      const Eigen::Isometry3d F = r.fk(q);
      EXPECT_LT((F.matrix() - r.fk_kdl(q).matrix()).cwiseAbs().maxCoeff(), 1e-12);
      const Jacobian J = r.jacobian(q);
      for (int i = 0; i < r.dof(); ++i) {
        Eigen::VectorXd qp = q, qm = q;
        const double h = 1e-6;
        qp[i] += h, qm[i] -= h;
        const Eigen::Isometry3d Fp = r.fk(qp), Fm = r.fk(qm);
        const Eigen::Vector3d v = (Fp.translation() - Fm.translation()) / (2 * h);
        const Eigen::Matrix3d dR = (Fp.linear() - Fm.linear()) / (2 * h) * F.linear().transpose();
        EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-7);
        EXPECT_LT((J.col(i).tail<3>() - Eigen::Vector3d(dR(2, 1), dR(0, 2), dR(1, 0))).norm(), 1e-7);
      }
    }
  }
}

TEST(SerialRobot, NumericIkOfASevenJointArmStaysWithinLimits) {
  std::mt19937 rng(2);
  const std::vector<double> lo(7, -2.5), hi(7, 2.5);
  const SerialRobot r = SerialRobot::from_dh(random_table(rng, "RRRRRRR"), DhConvention::Modified, lo, hi);
  int ok = 0;
  for (int n = 0; n < 100; ++n) {
    const Eigen::Isometry3d T = r.fk(random_q(rng, 7));
    IkNumericOptions o;
    o.seed = n;
    const IkNumericResult res = r.ik_numeric(T, random_q(rng, 7), o);
    if (!res.success) continue;
    ++ok;
    EXPECT_LE(position_error(r.fk(res.q), T), 1e-9);
    EXPECT_LE(rotation_error(r.fk(res.q), T), 1e-9);
    for (int i = 0; i < 7; ++i) EXPECT_TRUE(res.q[i] >= lo[i] && res.q[i] <= hi[i]);
  }
  EXPECT_GE(ok, 97);
}

TEST(SerialRobot, BadModelsAreRefused) {
  std::vector<Joint> none;
  EXPECT_THROW(SerialRobot{none}, rvc::InvalidInput);
  Joint j;
  j.lower = 1, j.upper = -1;
  EXPECT_THROW(SerialRobot({j}), rvc::InvalidInput);
  j = Joint{};
  j.axis = Eigen::Vector3d::Zero();
  EXPECT_THROW(SerialRobot({j}), rvc::InvalidInput);
  const SerialRobot r({Joint{}});
  EXPECT_THROW(r.fk(Eigen::VectorXd::Zero(2)), rvc::InvalidInput);
}

TEST(SerialRobot, UrdfChainFoldsFixedJoints) {
  const std::string path = write_temp("rvc_arm.urdf", R"(<robot name="arm">
  <link name="world"/><link name="a"/><link name="b"/><link name="tcp"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="a"/><origin xyz="0 0 1"/></joint>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="1.5" effort="1"/></joint>
  <joint name="tip" type="fixed"><parent link="b"/><child link="tcp"/><origin xyz="0.25 0 0"/></joint>
</robot>)");
  const SerialRobot r = SerialRobot::from_urdf(path);
  ASSERT_EQ(r.dof(), 1);
  EXPECT_EQ(r.joints()[0].link, "tcp");
  EXPECT_EQ(r.root_link(), "world");
  EXPECT_EQ(r.joints()[0].velocity, 1.5);
  Eigen::VectorXd q(1);
  q << M_PI / 2;
  // TCP at (0.5, 0, 1) + Rz(pi/2) (0.25, 0, 0).
  EXPECT_LT((r.fk(q).translation() - Eigen::Vector3d(0.5, 0.25, 1.0)).norm(), 1e-15);
  EXPECT_THROW(SerialRobot::from_urdf(path, "b", "a"), rvc::InvalidInput);
  EXPECT_THROW(SerialRobot::from_urdf(::testing::TempDir() + "does_not_exist.urdf"), rvc::InvalidInput);
  EXPECT_THROW(SerialRobot::from_urdf(write_temp("rvc_bad.urdf", "<robot")), rvc::InvalidInput);
  std::remove(path.c_str());
}
