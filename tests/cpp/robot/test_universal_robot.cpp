#include <gtest/gtest.h>

#include <random>

#include "rvc/error.hpp"
#include "rvc/robot/universal_robot.hpp"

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
/// The textbook DH product from UR's table, written out independently of the library.
Eigen::Isometry3d dh_product(const UrGeometry& g, const Vector6d& q) {
  const double a[6] = {0, g.a2, g.a3, 0, 0, 0}, d[6] = {g.d1, 0, 0, g.d4, g.d5, g.d6};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) {
    const double ct = std::cos(q[i]), st = std::sin(q[i]), ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
    Eigen::Matrix4d A;
    A << ct, -st * ca, st * sa, a[i] * ct, st, ct * ca, -ct * sa, a[i] * st, 0, sa, ca, d[i], 0, 0, 0, 1;
    T = T * A;
  }
  return Eigen::Isometry3d(T);
}
}  // namespace

class UrModels : public ::testing::TestWithParam<UrModel> {};

TEST_P(UrModels, FkMatchesTheDhProductAndKdl) {
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translate(Eigen::Vector3d(0.01, -0.02, 0.15))
      .rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const UniversalRobot robot(GetParam(), tool);
  std::mt19937 rng(1);
  for (int n = 0; n < 1000; ++n) {
    const Vector6d q = random_q(rng, 2 * M_PI);
    const Eigen::Isometry3d F = robot.fk(q);
    EXPECT_LT((F.matrix() - (dh_product(robot.geometry(), q) * tool).matrix()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((F.matrix() - robot.fk_kdl(q).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST_P(UrModels, AnalyticIkRoundTrip) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translate(Eigen::Vector3d(0.2, -0.1, 0.7)).rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  const UniversalRobot robot(GetParam(), Eigen::Isometry3d::Identity(), Vector6d::Constant(-2 * M_PI),
                             Vector6d::Constant(2 * M_PI), base);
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
      ASSERT_LT(position_error(F, T), 1e-10);
      ASSERT_LT(rotation_error(F, T), 1e-10);
      has |= angle_distance(s, q) < 1e-6;
    }
    found += has;
  }
  EXPECT_EQ(found, 10000);
}

TEST_P(UrModels, NumericIkSolvesFromRandomSeeds) {
  const UniversalRobot robot(GetParam());
  std::mt19937 rng(3);
  int ok = 0;
  const int N = 200;
  for (int n = 0; n < N; ++n) {
    const Eigen::Isometry3d T = robot.fk(random_q(rng));
    IkNumericOptions o;
    o.seed = n;
    const auto r = robot.ik_numeric(T, random_q(rng), o);
    if (r.success) {
      ++ok;
      EXPECT_LT(position_error(robot.fk(r.q), T), 1e-9);
      for (int i = 0; i < 6; ++i) EXPECT_LE(std::abs(r.q[i]), 2 * M_PI);
    }
  }
  EXPECT_GE(ok, 0.99 * N);
}

TEST_P(UrModels, JacobianMatchesFiniteDifferences) {
  const UniversalRobot robot(GetParam());
  std::mt19937 rng(4);
  for (int n = 0; n < 50; ++n) {
    const Vector6d q = random_q(rng);
    const Jacobian J = robot.jacobian(q);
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

INSTANTIATE_TEST_SUITE_P(All, UrModels, ::testing::ValuesIn(ur_models()),
                         [](const auto& info) { return std::string(ur_name(info.param)); });

TEST(UniversalRobot, SingularConfigurationsAreFinite) {
  const UniversalRobot robot(UrModel::UR5);
  Vector6d q;
  q << 0.3, -1.0, 0.0, 0.5, 0.0, 0.7;  // elbow straight and wrist singular
  const auto sols = robot.ik(robot.fk(q), 0.7);
  for (const auto& s : sols) {
    EXPECT_TRUE(s.allFinite());
    EXPECT_LT(position_error(robot.fk(s), robot.fk(q)), 1e-9);
  }
  EXPECT_TRUE(robot.jacobian(q).allFinite());
}

TEST(UniversalRobot, UnreachablePoseSaysHowFar) {
  const UniversalRobot robot(UrModel::UR5);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << 2.0, 0.0, 0.3;
  try {
    robot.ik(T);
    FAIL();
  } catch (const rvc::Unreachable& e) {
    EXPECT_NE(std::string(e.what()).find("outside the elbow's reach"), std::string::npos) << e.what();
  }
}

TEST(UniversalRobot, ModelNamesAndSpeeds) {
  EXPECT_EQ(ur_model("ur10e"), UrModel::UR10e);
  EXPECT_EQ(ur_model("UR3"), UrModel::UR3);
  EXPECT_THROW(ur_model("UR7"), rvc::InvalidInput);
  // The UR10's base and shoulder turn at 120 deg/s, the UR3's wrists at 360 deg/s.
  EXPECT_NEAR(ur_velocity_limits(UrModel::UR10)[0], 120 * M_PI / 180, 1e-15);
  EXPECT_NEAR(ur_velocity_limits(UrModel::UR3)[5], 2 * M_PI, 1e-15);
  // Reach |a2| + |a3| grows from the UR3 to the UR10e.
  EXPECT_LT(std::abs(ur_geometry(UrModel::UR3).a2 + ur_geometry(UrModel::UR3).a3),
            std::abs(ur_geometry(UrModel::UR10e).a2 + ur_geometry(UrModel::UR10e).a3));
}
