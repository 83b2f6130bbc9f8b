#include "rvc/traj/orientation_spline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rvc/error.hpp"

using namespace rvc::traj;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

// Waypoints of a seeded random walk on SO(3): steps of 0.1 to 2.5 rad, 0.2 to 2 s apart.
void walk(unsigned seed, int n, std::vector<double>& t, std::vector<Quaterniond>& q) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> angle(0.1, 2.5), dt(0.2, 2.0);
  t = {0.0};
  q = {Quaterniond(normal(gen), normal(gen), normal(gen), normal(gen)).normalized()};
  for (int i = 1; i < n; ++i) {
    const Vector3d axis = Vector3d(normal(gen), normal(gen), normal(gen)).normalized();
    t.push_back(t.back() + dt(gen));
    q.push_back(q.back() * Quaterniond(Eigen::AngleAxisd(angle(gen), axis)));
  }
}

Vector3d vee(const Matrix3d& W) { return Vector3d(W(2, 1), W(0, 2), W(1, 0)); }

}  // namespace

TEST(OrientationSpline, PassesThroughTheWaypointsWithContinuousRates) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::vector<double> t;
    std::vector<Quaterniond> q;
    walk(seed, 6, t, q);
    for (auto method : {OrientationMethod::Cubic, OrientationMethod::Squad}) {
      const OrientationSpline sp(t, q, method);
      Matrix3d R, Ra, Rb;
      Vector3d w, dw, wa, dwa, wb, dwb;
      for (std::size_t i = 0; i < t.size(); ++i) {
        sp.eval(t[i], R, w, dw);
        EXPECT_LT((R - q[i].toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-12);
        if (i == 0 || i + 1 == t.size()) continue;
        sp.eval(std::nextafter(t[i], -1e300), Ra, wa, dwa);
        sp.eval(std::nextafter(t[i], 1e300), Rb, wb, dwb);
        EXPECT_LT((wa - wb).norm(), 1e-9);
        if (method == OrientationMethod::Cubic) EXPECT_LT((dwa - dwb).norm(), 1e-9);
      }
    }
  }
}

TEST(OrientationSpline, RatesAreTheDerivativesOfTheRotation) {
  std::vector<double> t;
  std::vector<Quaterniond> q;
  walk(7, 5, t, q);
  for (auto method : {OrientationMethod::Cubic, OrientationMethod::Squad, OrientationMethod::Slerp}) {
    std::optional<Vector3d> w0;
    if (method != OrientationMethod::Slerp) w0 = Vector3d(0.1, 0, 0);
    const OrientationSpline sp(t, q, method, w0);
    const double h = 1e-6;
    for (double x = t.front() + 0.05; x < t.back() - 0.05; x += 0.173) {
      Matrix3d R, Rp, Rm;
      Vector3d w, dw, wp, wm, dwp, dwm;
      sp.eval(x, R, w, dw);
      sp.eval(x + h, Rp, wp, dwp);
      sp.eval(x - h, Rm, wm, dwm);
      const double scale = 1 + w.norm() * w.norm() + dw.norm();
      EXPECT_LT((vee((Rp - Rm) / (2 * h) * R.transpose()) - w).norm(), 1e-6 * scale);
      EXPECT_LT(((wp - wm) / (2 * h) - dw).norm(), 1e-6 * scale);
      EXPECT_LT((R.transpose() * R - Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(OrientationSpline, AboutOneAxisTheNaturalCubicIsTheScalarSpline) {
  // Angles 0, 1, 3 at t = 0, 1, 2 about z. The natural cubic spline through them has the
  // second derivatives 0, 1.5, 0 (4 M1 = 6 (3 - 2 + 0)), so the slopes 0.75, 1.5 and 2.25.
  const std::vector<double> t = {0, 1, 2};
  std::vector<Quaterniond> q;
  for (double a : {0.0, 1.0, 3.0}) q.emplace_back(Eigen::AngleAxisd(a, Vector3d::UnitZ()));
  const OrientationSpline sp(t, q, OrientationMethod::Cubic);
  const double slopes[3] = {0.75, 1.5, 2.25};
  for (int i = 0; i < 3; ++i) {
    Matrix3d R;
    Vector3d w, dw;
    sp.eval(t[i], R, w, dw);
    EXPECT_NEAR(w.z(), slopes[i], 1e-13);
    EXPECT_NEAR(w.head<2>().norm(), 0.0, 1e-13);
  }
}

TEST(OrientationSpline, BadInputNamesTheValue) {
  const std::vector<Quaterniond> q = {Quaterniond::Identity(), Quaterniond(Eigen::AngleAxisd(M_PI, Vector3d::UnitX()))};
  EXPECT_THROW(OrientationSpline({0.0, 1.0}, q, OrientationMethod::Squad), rvc::InvalidInput);
  EXPECT_THROW(OrientationSpline({0.0}, {Quaterniond::Identity()}, OrientationMethod::Cubic), rvc::InvalidInput);
  const std::vector<Quaterniond> ok = {Quaterniond::Identity(), Quaterniond::Identity()};
  EXPECT_THROW(OrientationSpline({1.0, 1.0}, ok, OrientationMethod::Cubic), rvc::InvalidInput);
  EXPECT_THROW(OrientationSpline({0.0, 1.0}, ok, OrientationMethod::Slerp, Vector3d::Zero()), rvc::InvalidInput);
  const OrientationSpline sp({0.0, 1.0}, ok, OrientationMethod::Cubic);
  const double bad[2] = {0.5, NAN};
  EXPECT_THROW(sp.sample(bad, 2, nullptr, nullptr, nullptr), rvc::InvalidInput);
}
