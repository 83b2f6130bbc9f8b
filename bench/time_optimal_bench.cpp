// Timings of time_optimal() on seeded random 6-joint quintic paths (not part of ctest):
// per call at grids 1000 and 4000, and with a jerk limit. `--dump FILE` writes the paths'
// coefficients (seed, joint, c0..c5 in powers of s on [0, 1]) for a run of another planner
// on the same paths.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "rvc/traj/time_optimal.hpp"

using namespace rvc::traj;
using Clock = std::chrono::steady_clock;

namespace {

// q_j(s) = sum_m c_jm s^m on [0, 1], c_jm uniform in [-1, 1].
std::vector<double> random_coefficients(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coef(-1.0, 1.0);
  std::vector<double> c(36);
  for (double& x : c) x = coef(rng);
  return c;
}

template <class F>
double per_call(F&& f, int n) {
  double best = 1e30;
  for (int r = 0; r < 5; ++r) {
    const auto a = Clock::now();
    for (int i = 0; i < n; ++i) f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - a).count() / n);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  Eigen::VectorXd vmax(6), amax(6);
  vmax << 1.0, 1.2, 0.8, 1.5, 2.0, 1.1;
  amax << 2.0, 3.0, 2.5, 4.0, 5.0, 3.0;
  FILE* dump = argc == 3 && std::strcmp(argv[1], "--dump") == 0 ? std::fopen(argv[2], "w") : nullptr;
  std::printf("%-6s %10s %10s %12s %10s %12s %10s\n", "seed", "T (1000)", "us/call", "T (4000)", "us/call", "T (jmax)",
              "us/call");
  volatile double sink = 0.0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const std::vector<double> c = random_coefficients(seed);
    if (dump)
      for (int j = 0; j < 6; ++j) {
        std::fprintf(dump, "%u %d", seed, j);
        for (int m = 0; m < 6; ++m) std::fprintf(dump, " %.17g", c[j * 6 + m]);
        std::fprintf(dump, "\n");
      }
    const PiecewisePolynomial path({0.0, 1.0}, 6, 5, c);
    TimeOptimalOptions g1, g4, gj;
    g4.grid = 4000;
    gj.jmax = 12.0 * amax;
    const double T1 = time_optimal(path, vmax, amax, g1).duration();
    const double T4 = time_optimal(path, vmax, amax, g4).duration();
    const double Tj = time_optimal(path, vmax, amax, gj).duration();
    const double t1 = per_call([&] { sink = sink + time_optimal(path, vmax, amax, g1).duration(); }, 50);
    const double t4 = per_call([&] { sink = sink + time_optimal(path, vmax, amax, g4).duration(); }, 10);
    const double tj = per_call([&] { sink = sink + time_optimal(path, vmax, amax, gj).duration(); }, 3);
    std::printf("%-6u %10.6f %10.1f %12.6f %10.1f %12.6f %10.1f\n", seed, T1, t1 * 1e6, T4, t4 * 1e6, Tj, tj * 1e6);
  }
  if (dump) std::fclose(dump);
  return 0;
}
