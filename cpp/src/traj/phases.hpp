// Consecutive constant-jerk phases of one axis as a PiecewisePolynomial: the shared last step
// of the trapezoidal and double-S planners.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/traj/piecewise_polynomial.hpp"
#include "rvc/traj/trapezoidal.hpp"  // kMaxMagnitude

namespace rvc::traj::detail {

/// Throws rvc::InvalidInput unless x is finite and within kMaxMagnitude.
inline void require_bounded(double x, const char* name) {
  if (!std::isfinite(x)) throw InvalidInput(str(name, "=", x, " is not finite"));
  if (std::abs(x) > kMaxMagnitude)
    throw InvalidInput(str(name, "=", x, " is beyond the largest magnitude ", kMaxMagnitude, " a profile accepts"));
}

/// require_bounded, and x > 0.
inline void require_positive(double x, const char* name) {
  require_bounded(x, name);
  if (!(x > 0.0)) throw InvalidInput(str(name, "=", x, " must be positive"));
}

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
/// rvc::InvalidInput naming the phase, the time resolution and `hint` (what to change). With
/// every phase absorbed the result holds `hold` for `total`.
PiecewisePolynomial phases_to_trajectory(const std::vector<Phase>& phases, double t0, double total, double vscale,
                                         int degree, double hold, const char* hint);

/// Consecutive profiles of one axis (each with q1 and its duration T) as one trajectory from
/// t0: append(profile, start, phases) adds a profile's phases starting at `start` and
/// returns its largest speed; `hint` as phases_to_trajectory's.
template <class Profile, class Append>
PiecewisePolynomial profiles_to_trajectory(const std::vector<Profile>& segments, double t0, int degree, Append append,
                                           const char* hint) {
  if (segments.empty()) throw InvalidInput("to_trajectory needs at least one profile");
  std::vector<Phase> phases;
  phases.reserve(7 * segments.size());
  double ts = 0.0, vscale = 0.0;
  for (const Profile& seg : segments) {
    vscale = std::max(vscale, append(seg, ts, phases));
    ts += seg.T;
  }
  return phases_to_trajectory(phases, t0, ts, vscale, degree, segments.back().q1, hint);
}

}  // namespace rvc::traj::detail
