#include "rvc/traj/multipoint_blend.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rvc/error.hpp"

using namespace rvc::traj;

TEST(MultipointBlend, ThreeWaypointsInClosedForm) {
  // One axis 0 -> 2 -> 3 with vmax 1, amax 2: segment times 2 and 1 at velocity 1, blends of
  // 0.5 s (from rest), 0 (no velocity change) and 0.5 s (to rest): 3.5 s, the trapezoid 0 -> 3.
  Eigen::MatrixXd q(3, 1);
  q << 0, 2, 3;
  BlendRequest r;
  r.vmax = Eigen::VectorXd::Constant(1, 1.0), r.amax = Eigen::VectorXd::Constant(1, 2.0);
  const BlendResult b = multipoint_blend(q, r);
  EXPECT_NEAR(b.trajectory.duration(), 3.5, 1e-14);
  EXPECT_NEAR(b.deviation[0], 0.0, 1e-15);
  EXPECT_NEAR(b.times[1], 2.25, 1e-14);
  EXPECT_NEAR(b.trajectory(b.times[1])[0], 2.0, 1e-14);
  EXPECT_NEAR(b.trajectory(b.trajectory.t1())[0], 3.0, 1e-14);
}

TEST(MultipointBlend, ACornerIsCutByOneEighthOfTheVelocityStepTimesTheBlend) {
  Eigen::MatrixXd q(3, 2);
  q << 0, 0, 1, 0, 1, 1;
  BlendRequest r;
  r.vmax = Eigen::Vector2d(1, 1), r.amax = Eigen::Vector2d(4, 4);
  r.blend_time = 0.5;
  const BlendResult b = multipoint_blend(q, r);
  // The velocity turns from (1, 0) to (0, 1) over 0.5 s: the middle passes sqrt(2) 0.5 / 8 away.
  EXPECT_NEAR(b.deviation[0], std::sqrt(2.0) * 0.5 / 8.0, 1e-14);
  const Eigen::VectorXd mid = b.trajectory(b.times[1]);
  EXPECT_NEAR((mid - Eigen::Vector2d(1, 0)).norm(), b.deviation[0], 1e-14);
  r.blend_time.reset();
  r.blend_radius = 0.01;
  EXPECT_LE(multipoint_blend(q, r).deviation[0], 0.01 * (1 + 1e-9));
  r.blend_time = 1.0;
  EXPECT_THROW(multipoint_blend(q, r), rvc::InvalidInput);
}
