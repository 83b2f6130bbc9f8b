// Consecutive constant-jerk phases of one axis as a PiecewisePolynomial: the shared last step
// of the trapezoidal and double-S planners.
#pragma once

#include <vector>

#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::traj::detail {

/// A phase on [start, end] (times relative to t0) with constant jerk j. (p, v, a) is the state
/// at `start`, or at `end` when from_end: a phase written from its end state holds that state
/// exactly at the trajectory's own break.
struct Phase {
  double start, end;
  double p, v, a, j;
  bool from_end;
};

/// The trajectory of `phases` (contiguous, the last ending at `total`), of degree 2 (all
/// jerks zero) or 3. Phases only a few ulps long are absorbed by the phase after them; one
/// that would change the velocity by more than rounding (relative to vscale) throws
/// rvc::InvalidInput naming the phase and the time resolution. With every phase absorbed
/// the result holds `hold` for `total`.
PiecewisePolynomial phases_to_trajectory(const std::vector<Phase>& phases, double t0, double total, double vscale,
                                         int degree, double hold);

}  // namespace rvc::traj::detail
