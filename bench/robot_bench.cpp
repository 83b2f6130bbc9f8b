// C++ timings of the robot kinematics against KDL, measured in the same run (make bench): FK
// and analytic IK of every UR preset, numeric IK of a UR5, a UR10 and a 7-joint Panda.
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "rvc/robot/franka_panda.hpp"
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
  for (const UrModel m : ur_models()) {  // every preset on 10,000 random poses
    const UniversalRobot ur(m);
    std::vector<Eigen::Isometry3d> P(10000);
    for (auto& p : P) {
      Vector6d q;
      for (int j = 0; j < 6; ++j) q[j] = u(rng);
      p = ur.fk(q);
    }
    double worst = 0;
    for (const auto& p : P) {
      const int k = ur.ik(p, 0.0, sols);
      for (int s = 0; s < k; ++s) worst = std::max(worst, position_error(ur.fk(sols[s]), p));
    }
    const double fk_m = per_call([&](int i) { sink = sink + ur.fk(Q[i % N]).translation().x(); }, 10000);
    const double ik_m = per_call([&](int i) { sink = sink + ur.ik(P[i], 0.0, sols); }, 10000);
    std::printf("%-44s FK %6.3f us, IK %6.3f us per pose (all branches; worst FK error %.1e m)\n",
                (std::string(ur_name(m)) + " on 10,000 random poses").c_str(), fk_m * 1e6, ik_m * 1e6, worst);
  }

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

  // Numeric IK (median per pose and solve rate) of a UR10 and of a Franka Panda (modified DH
  // table from Franka's documentation, its joint limits), from random seeds within the limits.
  const SerialRobot panda = franka_panda();
  const UniversalRobot ur10(UrModel::UR10);
  for (const SerialRobot* arm : {static_cast<const SerialRobot*>(&ur10), &panda}) {
    const int n = arm->dof(), K = 500;
    std::vector<double> times;
    int solved = 0;
    for (int k = 0; k < K; ++k) {
      Eigen::VectorXd q(n), seed(n);
      for (int j = 0; j < n; ++j) {
        const double a = std::max(arm->joints()[j].lower, -M_PI), b = std::min(arm->joints()[j].upper, M_PI);
        q[j] = std::uniform_real_distribution<double>(a, b)(rng);
        seed[j] = std::uniform_real_distribution<double>(a, b)(rng);
      }
      const Eigen::Isometry3d target = arm->fk(q);
      IkNumericOptions o;
      o.seed = k;
      const auto t0 = Clock::now();
      solved += arm->ik_numeric(target, seed, o).success;
      times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::nth_element(times.begin(), times.begin() + K / 2, times.end());
    std::printf("%-44s median %6.3f ms per pose, %5.1f %% solved (%d dof)\n",
                (std::string(arm->name()) + " numeric IK from random seeds").c_str(), times[K / 2] * 1e3,
                100.0 * solved / K, n);
  }
  return sink == -1.0 ? 1 : 0;  // reads sink, so the timed calls are kept
}
