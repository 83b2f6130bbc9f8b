#include <gtest/gtest.h>

#include <random>

#include "rvc/error.hpp"
#include "rvc/robot/ur5.hpp"

using namespace rvc::robot;

namespace {
Vector6d random_q(std::mt19937& rng, double range = M_PI) {
  std::uniform_real_distribution<double> u(-range, range);
  Vector6d q;
  for (int i = 0; i < 6; ++i) q[i] = u(rng);
  return q;
}
double angle_distance(const Vector6d& a, const Vector6d& b) {
  double d = 0;
  for (int i = 0; i < 6; ++i) d = std::max(d, std::abs(std::remainder(a[i] - b[i], 2 * M_PI)));
  return d;
}
}  // namespace

TEST(UR5, ClosedFormFkMatchesKdl) {
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translate(Eigen::Vector3d(0.01, -0.02, 0.15))
      .rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const UR5 robot(tool);
  std::mt19937 rng(1);
  for (int n = 0; n < 1000; ++n) {
    const Vector6d q = random_q(rng, 2 * M_PI);
    EXPECT_LT((robot.fk(q).matrix() - robot.fk_kdl(q).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(UR5, AnalyticIkRoundTrip) {
  const UR5 robot;
  std::mt19937 rng(2);
  int found = 0;
  for (int n = 0; n < 10000; ++n) {
    const Vector6d q = random_q(rng);
    const Eigen::Isometry3d T = robot.fk(q);
    const auto sols = robot.ik(T, q[5]);
    ASSERT_FALSE(sols.empty());
    ASSERT_LE(sols.size(), 8u);
    bool has = false;
    for (const auto& s : sols) {
      const Eigen::Isometry3d F = robot.fk(s);
      ASSERT_LT(position_error(F, T), 1e-9);
      ASSERT_LT(rotation_error(F, T), 1e-9);
      has |= angle_distance(s, q) < 1e-6;
    }
    found += has;
  }
  EXPECT_EQ(found, 10000);
}

TEST(UR5, SingularConfigurationsAreFinite) {
  const UR5 robot;
  Vector6d q;
  q << 0.3, -1.0, 0.0, 0.5, 0.0, 0.7;  // elbow straight and wrist singular
  const auto sols = robot.ik(robot.fk(q), 0.7);
  for (const auto& s : sols) {
    EXPECT_TRUE(s.allFinite());
    EXPECT_LT(position_error(robot.fk(s), robot.fk(q)), 1e-9);
  }
  EXPECT_TRUE(robot.jacobian(q).allFinite());
}

TEST(UR5, UnreachablePoseSaysHowFar) {
  const UR5 robot;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << 2.0, 0.0, 0.3;
  try {
    robot.ik(T);
    FAIL();
  } catch (const rvc::Unreachable& e) {
    EXPECT_NE(std::string(e.what()).find("outside the elbow's reach"), std::string::npos) << e.what();
  }
}

TEST(UR5, NumericIkSolvesFromRandomSeeds) {
  const UR5 robot;
  std::mt19937 rng(3);
  int ok = 0;
  const int N = 300;
  for (int n = 0; n < N; ++n) {
    const Eigen::Isometry3d T = robot.fk(random_q(rng));
    const auto r = robot.ik_numeric(T, random_q(rng), 50, n);
    if (r.success) {
      ++ok;
      EXPECT_LT(position_error(robot.fk(r.q), T), 1e-9);
      for (int i = 0; i < 6; ++i) EXPECT_LE(std::abs(r.q[i]), 2 * M_PI);
    }
  }
  EXPECT_GE(ok, 0.99 * N);
}

TEST(UR5, JacobianMatchesFiniteDifferences) {
  const UR5 robot;
  std::mt19937 rng(4);
  for (int n = 0; n < 50; ++n) {
    const Vector6d q = random_q(rng);
    const Matrix6d J = robot.jacobian(q);
    const double h = 1e-6;
    for (int i = 0; i < 6; ++i) {
      Vector6d qp = q, qm = q;
      qp[i] += h, qm[i] -= h;
      const Eigen::Isometry3d Fp = robot.fk(qp), Fm = robot.fk(qm), F = robot.fk(q);
      const Eigen::Vector3d v = (Fp.translation() - Fm.translation()) / (2 * h);
      const Eigen::Matrix3d dR = (Fp.linear() - Fm.linear()) / (2 * h) * F.linear().transpose();
      const Eigen::Vector3d w(dR(2, 1), dR(0, 2), dR(1, 0));
      EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-7);
      EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-7);
    }
  }
}
