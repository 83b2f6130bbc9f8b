// C++ timings of the jerk-limited planners (make bench): one double-S profile planned and
// turned into its Trajectory, rest to rest and with end velocities, per call.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/traj/bspline.hpp"
#include "rvc/traj/double_s.hpp"

using namespace rvc::traj;
using Clock = std::chrono::steady_clock;

template <class F>
double per_call(F&& f, int n) {
  double best = 1e30;
  for (int r = 0; r < 7; ++r) {
    const auto a = Clock::now();
    for (int i = 0; i < n; ++i) f(i);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - a).count() / n);
  }
  return best;
}

int main() {
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int N = 20000;
  struct Case {
    double h;
    DoubleSSpec spec;
  };
  std::vector<Case> rest, moving;  // moving: only the cases inside B&M's class
  while (static_cast<int>(moving.size()) < N) {
    DoubleSSpec s;
    s.vmax = 0.1 + 10 * u(rng), s.amax = 0.3 + 30 * u(rng), s.jmax = 3 + 300 * u(rng);
    const double h = u(rng) < 0.5 ? 1e-3 + 0.1 * u(rng) : 0.1 + 10 * u(rng);
    if (static_cast<int>(rest.size()) < N) rest.push_back({h, s});
    s.v0 = s.vmax * u(rng), s.v1 = s.vmax * u(rng);
    try {
      plan_double_s(0.0, h, s);
      moving.push_back({h, s});
    } catch (const rvc::Infeasible&) {
    }
  }
  double sink = 0.0;
  for (const auto* set : {&rest, &moving}) {
    const auto& c = *set;
    const double plan = per_call([&](int i) { sink += plan_double_s(0.0, c[i].h, c[i].spec).T; }, N);
    const double both =
        per_call([&](int i) { sink += to_trajectory({plan_double_s(0.0, c[i].h, c[i].spec)}, 0.0).t1(); }, N);
    std::printf("double-S %-22s plan %7.3f us, plan + Trajectory %7.3f us\n",
                set == &rest ? "rest to rest," : "with end velocities,", plan * 1e6, both * 1e6);
  }
  // Interpolating B-splines through 100,000 points, one axis.
  const int n = 100000;
  Eigen::VectorXd t(n);
  Eigen::MatrixXd q(n, 1);
  double x = 0.0, y = 0.0;
  for (int i = 0; i < n; ++i) t[i] = x += 0.5 + u(rng), q(i, 0) = y += u(rng) - 0.5;
  for (int k : {3, 5}) {
    const Eigen::VectorXd U = not_a_knot_knots(t, k);
    const double build = per_call([&](int) { sink += bspline(t, q, k, U).t1(); }, 3);
    std::printf("B-spline of degree %d through 1e5 points: %7.3f ms\n", k, build * 1e3);
  }
  return sink > 0.0 ? 0 : 1;
}
