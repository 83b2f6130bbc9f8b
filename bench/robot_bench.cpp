// C++ timings of the UR5 kinematics against KDL, measured in the same run (make bench).
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <chrono>
#include <cstdio>
#include <random>

#include "rvc/robot/universal_robot.hpp"

using namespace rvc::robot;
using Clock = std::chrono::steady_clock;

template <class F>
double per_call(F&& f, int n) {
  double best = 1e30;
  for (int r = 0; r < 5; ++r) {
    const auto a = Clock::now();
    for (int i = 0; i < n; ++i) f(i);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - a).count() / n);
  }
  return best;
}

int main() {
  const UniversalRobot robot(UrModel::UR5);
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  const int N = 2000;
  std::vector<Vector6d> Q(N);
  std::vector<Eigen::Isometry3d> T(N);
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < 6; ++j) Q[i][j] = u(rng);
    T[i] = robot.fk(Q[i]);
  }
  volatile double sink = 0;
  const double fk = per_call([&](int i) { sink = sink + robot.fk(Q[i]).translation().x(); }, N);
  KDL::Chain chain;
  for (const DhRow& p : robot.dh())
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(p.a, p.alpha, p.d, 0)));
  KDL::ChainFkSolverPos_recursive kfk(chain);
  KDL::JntArray jq(6), jout(6), jmin(6), jmax(6);
  KDL::Frame F;
  const double kdl = per_call(
      [&](int i) {
        for (int j = 0; j < 6; ++j) jq(j) = Q[i][j];
        kfk.JntToCart(jq, F);
        sink = sink + F.p.x();
      },
      N);
  std::printf("%-44s rvc %8.3f us   KDL ChainFkSolverPos_recursive: %8.3f us = %5.2fx\n",
              "UR5 forward kinematics, per call", fk * 1e6, kdl * 1e6, kdl / fk);
  Vector6d sols[8];
  const double ik = per_call([&](int i) { sink = sink + robot.ik(T[i], 0.0, sols); }, N);
  std::printf("%-44s rvc %8.3f us   (all solutions, each checked by FK)\n", "UR5 analytic IK, per call", ik * 1e6);

  // Numeric IK from random seeds: rvc (LMA + restarts + polish) against plain KDL NR_JL.
  const int M = 300;
  int ok = 0, ok_kdl = 0;
  std::vector<Vector6d> seeds(M);
  for (auto& s : seeds)
    for (int j = 0; j < 6; ++j) s[j] = u(rng);
  const auto a = Clock::now();
  for (int i = 0; i < M; ++i) ok += robot.ik_numeric(T[i], seeds[i], {50, static_cast<unsigned>(i)}).success;
  const double num = std::chrono::duration<double>(Clock::now() - a).count() / M;
  for (int j = 0; j < 6; ++j) jmin(j) = -2 * M_PI, jmax(j) = 2 * M_PI;
  KDL::ChainIkSolverVel_pinv vel(chain);
  KDL::ChainIkSolverPos_NR_JL nr(chain, jmin, jmax, kfk, vel, 100, 1e-9);
  const auto b = Clock::now();
  for (int i = 0; i < M; ++i) {
    KDL::Frame target;
    for (int r = 0; r < 3; ++r) {
      target.p(r) = T[i].translation()[r];
      for (int c = 0; c < 3; ++c) target.M(r, c) = T[i].linear()(r, c);
    }
    for (int j = 0; j < 6; ++j) jq(j) = seeds[i][j];
    ok_kdl += nr.CartToJnt(jq, target, jout) >= 0;
  }
  const double nrt = std::chrono::duration<double>(Clock::now() - b).count() / M;
  std::printf("%-44s rvc %8.3f ms, %5.1f %% solved   KDL NR_JL: %8.3f ms, %5.1f %% solved\n",
              "UR5 numeric IK from random seeds, per call", num * 1e3, 100.0 * ok / M, nrt * 1e3, 100.0 * ok_kdl / M);
  return sink == -1.0 ? 1 : 0;  // reads sink, so the timed calls are kept
}
