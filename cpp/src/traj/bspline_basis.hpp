// Knot spans, reciprocal knot widths and per-thread scratch for the B-spline solvers, and the
// Cox-de Boor recursion of a compile-time degree (Piegl and Tiller, The NURBS Book, A2.1-A2.2)
// for a block of consecutive spans with the span index innermost, where the loops vectorise.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include "rvc/traj/cubic_spline.hpp"

// Loops over the degree, unrolled in full so that their small tables stay in registers.
#if defined(__GNUC__) && !defined(__clang__)
#define RVC_UNROLL _Pragma("GCC unroll 16")
#else
#define RVC_UNROLL
#endif

namespace rvc::traj::bspline_detail {

constexpr int kMaxDegree = PiecewisePolynomial::kMaxDegree;
constexpr std::size_t kParallelRows = 16384;  // rows or spans per thread below which one thread is faster
constexpr int kBlock = 32;                    // consecutive spans per vectorised block
using Rows = RowMatrix;
// A pivot at or below this, in rows of largest entry about 1, marks a singular interpolation system.
constexpr double kSingularPivot = 64 * std::numeric_limits<double>::epsilon();

// The span s (k <= s < n_ctrl) with U[s] <= x < U[s + 1], the last non-empty one at the end.
inline int find_span(const double* U, int n_ctrl, int k, double x) {
  if (x >= U[n_ctrl]) {
    int s = n_ctrl - 1;
    while (s > k && !(U[s] < U[s + 1])) --s;
    return s;
  }
  return static_cast<int>(std::upper_bound(U + k + 1, U + n_ctrl, x) - U) - 1;
}

// find_span for non-decreasing x, from the span `s` of the previous x.
inline int next_span(const double* U, int n_ctrl, int k, double x, int s) {
  if (x >= U[n_ctrl]) return find_span(U, n_ctrl, k, x);
  while (s + 1 < n_ctrl && U[s + 1] <= x) ++s;
  return s;
}

// Per-thread scratch space that keeps its pages between calls: a fresh allocation of a few
// megabytes costs more in page faults than the work done in it. Buffer `which` (0..3) with
// `size` values, zero or, with zero = false, as the last use left them.
std::vector<double>& scratch(int which, std::size_t size, bool zero = true);

// Declared first in a solver: when it ends, releases this thread's buffers above 32 MiB, so
// no thread keeps a large peak.
struct ScratchRelease {
  ScratchRelease() = default;
  ScratchRelease(const ScratchRelease&) = delete;
  ScratchRelease& operator=(const ScratchRelease&) = delete;
  ~ScratchRelease();
};

// The reciprocal knot widths 1 / (U[j + m] - U[j]) for m = 1..k (0 where a width is 0):
// computed once per call (in scratch buffer 0), they replace the divisions of every
// Cox-de Boor recursion.
class InverseWidths {
 public:
  InverseWidths(const double* U, std::size_t n_knots, int k);
  const double* row(int m) const { return w_ + (m - 1) * n_; }
  double operator()(int m, int j) const { return w_[(m - 1) * n_ + j]; }

 private:
  std::size_t n_;
  const double* w_;
};

// Calls f(std::integral_constant<int, K>{}) for K = k (1..kMaxDegree), so that the kernels of
// every degree run with their loops unrolled and their tables in registers.
template <class F>
decltype(auto) with_degree(int k, F&& f) {
  using std::integral_constant;
  static_assert(kMaxDegree == 7, "with_degree covers degrees 1..7");
  switch (k) {
    case 1:
      return f(integral_constant<int, 1>{});
    case 2:
      return f(integral_constant<int, 2>{});
    case 3:
      return f(integral_constant<int, 3>{});
    case 4:
      return f(integral_constant<int, 4>{});
    case 5:
      return f(integral_constant<int, 5>{});
    case 6:
      return f(integral_constant<int, 6>{});
    default:
      return f(integral_constant<int, 7>{});
  }
}

// The Cox-de Boor triangle (A2.2, keeping every degree) for `count` <= kBlock points x[j] in
// the consecutive spans s0 + j: N[p][r][j] = N_{s0+j-p+r, p}(x[j]), the basis functions of
// degree p = 0..K that are non-zero on span s0 + j. Every load is contiguous in j. kAtKnot: every x[j] is
// the left knot U[s0 + j] of its span, where N_{s,p} = 0 for p >= 1, and so is the last step
// of every degree from 2 on.
template <int K, bool kAtKnot = false>
inline void basis_block(const double* U, const InverseWidths& W, int s0, const double* x, int count,
                        double (&N)[K + 1][K + 1][kBlock]) {
  for (int j = 0; j < count; ++j) N[0][0][j] = 1.0;
  RVC_UNROLL for (int p = 1; p <= K; ++p) {
    double saved[kBlock] = {};
    const int steps = kAtKnot && p >= 2 ? p - 1 : p;
    RVC_UNROLL for (int r = 0; r < steps; ++r) {
      const double* right_knot = U + s0 + r + 1;
      const double* left_knot = U + s0 + r + 1 - p;
      const double* inv = W.row(p) + s0 + r + 1 - p;
      for (int j = 0; j < count; ++j) {
        const double temp = N[p - 1][r][j] * inv[j];
        N[p][r][j] = saved[j] + (right_knot[j] - x[j]) * temp;
        saved[j] = (x[j] - left_knot[j]) * temp;
      }
    }
    if (kAtKnot && p >= 2) {
      for (int j = 0; j < count; ++j) N[p][p - 1][j] = saved[j], N[p][p][j] = 0.0;
    } else {
      for (int j = 0; j < count; ++j) N[p][p][j] = saved[j];
    }
  }
}

// The control points (n x dof, row-major, into P) of the spline of degree k on the knots U
// (n + k + 1 of them) through the points (t, q), with no derivative conditions: the
// collocation system solved without pivoting (its matrix is totally positive). False for a
// singular system. (bspline_collocation.cpp)
bool collocation_solve(const double* U, const InverseWidths& W, int k, Times t, Points q, double* P);

// The pieces of the spline of degree k with control points P (n_ctrl x dof, row-major) on
// every non-empty span of the knots U. Throws rvc::InvalidInput if a piece overflows double
// precision. (bspline_collocation.cpp)
PiecewisePolynomial to_pieces(const double* U, const InverseWidths& W, int k, int n_ctrl, int dof, const double* P);

}  // namespace rvc::traj::bspline_detail
