// Time-optimal timing of a geometric joint-space path under per-joint velocity and
// acceleration limits (TOPP-RA), with an approximate jerk limit by a moving-average filter.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::traj {

struct TimeOptimalOptions {
  /// Number of grid intervals in the path parameter, in [2, 1e6].
  int grid = 1000;
  /// Per-joint jerk limit (> 0). Applied by the approximation described at time_optimal().
  std::optional<Eigen::VectorXd> jmax;
};

/// The timing law s(t) found, for plots and tests. Without jmax: s_i (path parameter) and
/// sd_i = ds/dt at the N + 1 grid points, u_i = s'' (constant) on grid interval i, t_i the
/// time at grid point i. With jmax: the same at the breaks of the result, where s'' is
/// linear in t on each piece and u_i is its value at the start of piece i.
struct TimeOptimalProfile {
  std::vector<double> s, sd, u, t;
};

/// Minimum-time timing of the geometric path `path`, a PiecewisePolynomial q(s) read as a
/// path in its parameter s in [path.t0(), path.t1()], under |qd_j| <= vmax_j and
/// |qdd_j| <= amax_j, at rest at both ends. Returns q(t) for t in [0, T]: degree-5 pieces
/// that pass through path(s_i) at their breaks t_i (to rounding) and follow the path in
/// between (quintic Hermite interpolation of q(s(t)), exact to the path's own smoothness).
///
/// Method: TOPP-RA, H. Pham and Q.-C. Pham, "A new approach to time-optimal path
/// parameterization based on reachability analysis", IEEE T-RO 34(3), 2018. On a uniform
/// grid s_0 < ... < s_N, with x = sd^2 and u = s'' constant on each interval
/// (x_{i+1} = x_i + 2 (s_{i+1} - s_i) u_i), qd = q' sd and qdd = q'' x + q' u; u_i must meet
/// the acceleration limits both at s_i with x_i and at s_{i+1} with x_{i+1} (collocation).
/// A backward pass computes the controllable sets K_i (each the projection of a polygon in
/// (x, u), found exactly), a forward pass takes the largest admissible u_i; the time of an
/// interval is 2 (s_{i+1} - s_i) / (sd_i + sd_{i+1}). Each grid interval is one piece.
///
/// Contract: every point of the result (not only samples: the extrema of each piece are
/// found exactly) is within vmax and amax to 1e-9 relative. The grid constrains only its
/// points; where the result overshoots between them, the limits are lowered per joint by a
/// little more than the overshoot (the margin doubling on every further round, 8 rounds at
/// most) and the timing is recomputed. The duration converges to the optimum as the grid
/// is refined: as 1/N^2 on a straight line, as 1/N on a curved path (a constant u_i meets
/// the limits at both ends of its interval).
///
/// With jmax (an approximation, after Biagiotti & Melchiorri's view of the double-S profile
/// as a trapezoid passed through a moving-average filter of width Tj = amax / jmax): the
/// time-optimal s(t) under (vmax, amax) is averaged over a window of width tau, which makes
/// s'' continuous and piecewise linear in t and the duration T + tau. tau is the smallest
/// (searched from max_j amax_j / jmax_j by doubling, then a few bisection steps; at least 5%
/// of the mean grid interval) for which every point of the result has |qddd_j| <= jmax_j;
/// where the averaged timing leaves vmax or amax, those limits are lowered and the search is
/// repeated. Where tau comes out longer than a fifth of the duration (jmax small against
/// amax), the timing that is averaged is also recomputed with amax and vmax scaled down by
/// factors searched for the shortest total (a few dozen timings). The result is not the
/// jerk-limited time optimum, only a jerk-bounded timing near it: on a straight line it is
/// B&M's double-S where vmax and amax are reached, and up to about 2% slower than the
/// optimum where only jmax binds. Its pieces (quintic Hermite again, now with continuous
/// acceleration, zero at both ends) lie on the breaks of the averaged s(t).
///
/// A path whose derivative vanishes (|q'(s)| below 1e-9 of its largest value on the grid) at
/// an interior grid point, has a corner (q' jumps at a break) or a gap is refused: split it
/// there. It may start and end at rest in s. A path with q' = 0 everywhere on the grid and
/// no displacement gives a trajectory of zero duration at its position.
///
/// Throws rvc::InvalidInput for limits of the wrong size, not finite or <= 0 (naming the
/// index and the value), a grid outside [2, 1e6], a path of zero duration or one refused
/// above; rvc::Infeasible (naming s, or the excess over the limit) when no timing is found.
PiecewisePolynomial time_optimal(const PiecewisePolynomial& path, const Eigen::VectorXd& vmax,
                                 const Eigen::VectorXd& amax, const TimeOptimalOptions& options = {},
                                 TimeOptimalProfile* profile = nullptr);

}  // namespace rvc::traj
