// Constant-jerk phases to a PiecewisePolynomial (see phases.hpp).
#include "phases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rvc/error.hpp"

namespace rvc::traj::detail {

PiecewisePolynomial phases_to_trajectory(const std::vector<Phase>& phases, double t0, double total, double vscale,
                                         int degree, double hold, const char* hint) {
  if (!(std::abs(t0) <= PiecewisePolynomial::kMaxTime))
    throw InvalidInput(str("t0=", t0, " is not a finite time within +-", PiecewisePolynomial::kMaxTime, " s"));
  // Only phases a few ulps long are absorbed (they would give equal breaks); anything
  // longer stays a piece, so continuity holds to rounding.
  const double min_len = 16 * std::numeric_limits<double>::epsilon() * (std::abs(t0) + std::max(1.0, total));
  std::vector<const Phase*> kept;
  kept.reserve(phases.size());
  for (const Phase& ph : phases) {
    const double len = ph.end - ph.start;
    if (len < -min_len)
      throw InvalidInput(str("a phase at t=", t0 + ph.start, " has the negative length ", len,
                             " s: the profile's phases do not fit in its duration"));
    if (len > min_len) {
      kept.push_back(&ph);
      continue;
    }
    const double dv = std::abs(ph.a) * len + 0.5 * std::abs(ph.j) * len * len;
    if (dv > std::max(1e-9 * vscale, 1e-9)) {
      // Absorbing it would lose a velocity step beyond rounding: an acceleration the time
      // grid cannot resolve. (Steps below 1e-9 per second are kept as rounding: they come
      // from displacements so small that the profile is a hold to any precision.)
      throw InvalidInput(str("a phase of ", len, " s at t=", t0 + ph.start, " changes the velocity by ", dv,
                             ", but times there resolve only to ", min_len, " s: accelerations up to about ",
                             dv / min_len, " can be represented (", hint, ")"));
    }
  }
  if (kept.empty()) {  // no motion at all
    std::vector<double> c(degree + 1, 0.0);
    c[0] = hold;
    return PiecewisePolynomial({t0, t0 + total}, 1, degree, std::move(c));
  }
  // Breaks: each kept phase ends at its own end, the last one at t0 + total; a dropped
  // sliver is absorbed by the phase after it.
  const int stride = degree + 1;
  std::vector<double> breaks{t0}, coeffs;
  breaks.reserve(kept.size() + 1);
  coeffs.reserve(stride * kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) breaks.push_back(k + 1 == kept.size() ? t0 + total : t0 + kept[k]->end);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const Phase& ph = *kept[k];
    // The state at the piece's start: from the phase's start state shifted by d (< 0 only
    // after an absorbed sliver), or from its end state back over the piece length L as the
    // evaluator will see it.
    const double d = ph.from_end ? -(breaks[k + 1] - breaks[k]) : (breaks[k] - t0) - ph.start;
    const double p = ph.p + d * (ph.v + d * (0.5 * ph.a + d * ph.j / 6.0));
    const double v = ph.v + d * (ph.a + 0.5 * d * ph.j);
    const double a = ph.a + d * ph.j;
    coeffs.insert(coeffs.end(), {p, v, 0.5 * a});
    if (degree == 3) coeffs.push_back(ph.j / 6.0);
  }
  return PiecewisePolynomial(std::move(breaks), 1, degree, std::move(coeffs));
}

}  // namespace rvc::traj::detail
