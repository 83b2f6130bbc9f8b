// One-axis double-S profiles: minimum time, and stretched to a given duration.
//
// Planning frame of B&M section 3.4: h = |q1 - q0| >= 0, velocities times sigma. A velocity
// change from va to vb under amax = a, jmax = j, with m = |vb - va|, lasts
//   T(m) = m/a + a/j  when m j >= a^2 (the acceleration reaches a), else 2 sqrt(m/j),
// and covers (va + vb) T(m) / 2 (its acceleration is symmetric in time). A profile is a
// change v0 -> vp, a cruise at vp for Tv and a change vp -> v1, so its displacement is
//   D(vp) = (v0 + vp) T(|vp - v0|)/2 + (vp + v1) T(|vp - v1|)/2 + vp Tv.          (1)
// Minimum time: Tv = 0 and the vp >= max(v0, v1) with D(vp) = h, or vp = vmax and the Tv
// that fills the rest. D increases with vp there, and is C1 (the two forms of T(m) meet with
// equal slopes at m = a^2/j), so the root is unique.
// Given duration T: the cruise velocity vc with G(vc) = D(vc) at Tv = T - T(|vc - v0|) -
// T(|vc - v1|) equal to h, among the vc whose two changes fit in T (Tv >= 0). There
// dG/dvc = Tv + sum over both changes of (a/(2j) or sqrt(m/j)/2) > 0. Between v0 != v1 two
// changes can take longer than T (a band of vc); displacements between G at the band's two
// edges are met by holding v0, changing once to v1 and holding v1.
#include <algorithm>
#include <cmath>
#include <limits>

#include "phases.hpp"
#include "rvc/error.hpp"
#include "rvc/traj/double_s.hpp"

namespace rvc::traj {
namespace {

using detail::require_bounded;
using detail::require_positive;

constexpr double kRel = 1e-12;
double tol(double a, double b) { return kRel * std::max({1.0, std::abs(a), std::abs(b)}); }

struct Limits {
  double a, j;
};

// One velocity change of magnitude m: its jerk time, duration and (unsigned) peak acceleration.
struct Change {
  double Tj, T, alim;
};
Change change(double m, const Limits& L) {
  if (m * L.j >= L.a * L.a) return {L.a / L.j, m / L.a + L.a / L.j, L.a};
  const double tj = std::sqrt(m / L.j);
  return {tj, 2.0 * tj, L.j * tj};
}
// d T(m) / dm times m: m/a, or sqrt(m/j).
double m_dT(double m, const Limits& L) { return m * L.j >= L.a * L.a ? m / L.a : std::sqrt(m / L.j); }

// The root in [lo, hi] of an increasing C1 function f (f(lo) <= 0 <= f(hi)), given f and
// df: Newton steps inside the bracket, bisection when a step leaves it, to rounding (with
// `scale` the magnitude below which differences are absolute).
template <class F>
double increasing_root(F f, double lo, double hi, double scale) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  double x = hi;
  for (int it = 0; it < 200; ++it) {
    const auto [fx, dfx] = f(x);
    if (fx == 0.0) return x;
    (fx < 0.0 ? lo : hi) = x;
    const bool newton = dfx > 0.0 && std::isfinite(dfx);
    double next = newton ? x - fx / dfx : 0.5 * (lo + hi);
    const bool inside = next > lo && next < hi;
    if (newton && inside && std::abs(next - x) <= 2.0 * eps * std::max(std::abs(x), scale)) return next;
    if (!inside) next = 0.5 * (lo + hi);
    if (hi - lo <= 4.0 * eps * std::max({std::abs(lo), std::abs(hi), scale})) return next;
    x = next;
  }
  return x;
}

DoubleSProfile assemble(double h, double v0, double vp, double v1, double Tv, const Limits& L) {
  const Change c1 = change(std::abs(vp - v0), L), c2 = change(std::abs(vp - v1), L);
  DoubleSProfile p;
  p.h = h, p.v0 = v0, p.vp = vp, p.v1 = v1;
  p.Tj1 = c1.Tj, p.Ta = c1.T, p.Tv = std::max(0.0, Tv), p.Tj2 = c2.Tj, p.Td = c2.T;
  p.alim1 = vp >= v0 ? c1.alim : -c1.alim;
  p.alim2 = v1 >= vp ? c2.alim : -c2.alim;
  p.jmax = L.j;
  p.T = p.Ta + p.Tv + p.Td;
  return p;
}

// Displacement of the two changes v0 -> vp -> v1 without cruise.
double changes(double v0, double vp, double v1, const Limits& L) {
  return 0.5 * (v0 + vp) * change(std::abs(vp - v0), L).T + 0.5 * (vp + v1) * change(std::abs(vp - v1), L).T;
}

DoubleSProfile min_time(double h, double v0, double v1, double vmax, const Limits& L) {
  const double vlo = std::max(v0, v1);
  const double Dmax = changes(v0, vmax, v1, L);
  if (h >= Dmax) return assemble(h, v0, vmax, v1, (h - Dmax) / vmax, L);  // cruise at vmax
  const double Dlo = changes(v0, vlo, v1, L);
  if (h < Dlo - tol(h, Dlo))
    throw Infeasible(str("h=", h, " is below the least displacement ", Dlo, " that changes the velocity from v0=", v0,
                         " to v1=", v1, " under amax=", L.a, ", jmax=", L.j,
                         " (B&M's feasibility condition): lower the end velocities or raise the limits"));
  if (h <= Dlo) return assemble(h, v0, vlo, v1, 0.0, L);
  // Both changes reach amax for vp >= vb: (1) is then the quadratic
  //   vp^2 + vp a^2/j + a C = 0,  C = (v0 + v1) a/(2j) - (v0^2 + v1^2)/(2a) - h   (B&M's Case 2)
  const double vb = vlo + L.a * L.a / L.j;
  if (vb < vmax && h >= changes(v0, vb, v1, L)) {
    const double B = L.a * L.a / L.j;
    const double aC = 0.5 * (v0 + v1) * B - 0.5 * (v0 * v0 + v1 * v1) - L.a * h;
    const double vp = -2.0 * aC / (B + std::sqrt(B * B - 4.0 * aC));
    return assemble(h, v0, std::clamp(vp, vb, vmax), v1, 0.0, L);
  }
  // Otherwise vp = vlo + w^2 with w the root of the smooth D(vlo + w^2) - h.
  const double other = std::abs(v0 - v1);  // the velocity change of the phase from min(v0, v1)
  const double vmin_end = std::min(v0, v1);
  auto f = [&](double w) {
    const double vp = vlo + w * w, mo = other + w * w;
    const Change cl = change(w * w, L), co = change(mo, L);
    const double D = 0.5 * (vlo + vp) * cl.T + 0.5 * (vp + vmin_end) * co.T;
    // dD/dw = 2w [T_l/2 + T_o/2] + (vlo + vp) w T_l'(w^2) + (vp + vmin) w T_o'(mo).
    const double wdl = w * w * L.j >= L.a * L.a ? w / L.a : 1.0 / std::sqrt(L.j);
    const double wdo = mo * L.j >= L.a * L.a ? w / L.a : (mo > 0.0 ? w / std::sqrt(mo * L.j) : 1.0 / std::sqrt(L.j));
    return std::pair{D - h, w * (cl.T + co.T) + (vlo + vp) * wdl + (vp + vmin_end) * wdo};
  };
  const double wmax = std::sqrt(std::min(vb, vmax) - vlo);
  const double w = increasing_root(f, 0.0, wmax, 1e-3 * wmax);
  return assemble(h, v0, std::min(vlo + w * w, vmax), v1, 0.0, L);
}

// The profile of duration T > the minimum time `fast.T`: a lower cruise velocity.
DoubleSProfile stretched(double h, double v0, double v1, double vmax, double T, const DoubleSProfile& fast,
                         const Limits& L) {
  auto span = [&](double vc) { return change(std::abs(vc - v0), L).T + change(std::abs(vc - v1), L).T; };
  // The lowest cruise velocity whose changes fit in T: on the branch below both end
  // velocities, where span() decreases with vc.
  const double vlow_end = std::min(v0, v1);
  double vc_min = -vmax;
  if (span(-vmax) > T) {
    auto g = [&](double vc) {
      const double m0 = v0 - vc, m1 = v1 - vc;
      constexpr double inf = std::numeric_limits<double>::infinity();
      const double d0 = m0 > 0.0 ? m_dT(m0, L) / m0 : inf, d1 = m1 > 0.0 ? m_dT(m1, L) / m1 : inf;
      return std::pair{T - span(vc), d0 + d1};
    };
    vc_min = increasing_root(g, -vmax, vlow_end, 1e-3 * vmax);
  }
  auto G = [&](double vc) {
    const double m0 = std::abs(vc - v0), m1 = std::abs(vc - v1);
    const Change c0 = change(m0, L), c1 = change(m1, L);
    const double Tv = std::max(0.0, T - c0.T - c1.T);
    const double D = 0.5 * (v0 + vc) * c0.T + 0.5 * (vc + v1) * c1.T + vc * Tv;
    return std::pair{D - h, Tv + 0.5 * (c0.T - m_dT(m0, L)) + 0.5 * (c1.T - m_dT(m1, L))};
  };
  const double Gmin = G(vc_min).first + h;
  if (h < Gmin - tol(h, Gmin))
    throw Infeasible(str("duration=", T, " is too long for h=", h, " with v0=", v0, ", v1=", v1,
                         ": the least displacement in that time under amax=", L.a, ", jmax=", L.j, " is ", Gmin,
                         " (shorten the duration or lower the end velocities)"));
  // Between the end velocities two changes take longer than one (span is concave there and
  // symmetric about the midpoint): where it exceeds T no cruise velocity fits, and that band
  // (a, b) splits the admissible ones in two, on each of which G increases.
  const double vhigh_end = std::max(v0, v1), mid = 0.5 * (vlow_end + vhigh_end);
  const bool band = vhigh_end > vlow_end && span(mid) > T;
  double a = fast.vp, b = fast.vp;
  if (band) {
    auto f = [&](double vc) {
      const double m0 = vc - vlow_end, m1 = vhigh_end - vc;
      const double d0 = m0 > 0.0 ? m_dT(m0, L) / m0 : std::numeric_limits<double>::infinity();
      return std::pair{span(vc) - T, d0 - m_dT(m1, L) / m1};
    };
    a = increasing_root(f, vlow_end, mid, 1e-3 * vmax);
    b = vlow_end + vhigh_end - a;
  }
  const double Ga = G(a).first + h, Gb = G(b).first + h;
  double vc;
  if (h <= Gmin) {
    vc = vc_min;
  } else if (!band) {
    vc = increasing_root(G, vc_min, fast.vp, 1e-3 * vmax);
  } else if (h <= Ga) {
    vc = increasing_root(G, vc_min, a, 1e-3 * vmax);
  } else if (h >= Gb) {
    vc = increasing_root(G, b, fast.vp, 1e-3 * vmax);
  } else {
    // Inside the band's displacements: hold v0, change once to v1, hold v1. The two holds
    // share R = T - T(|v1 - v0|) and cover h - (v0 + v1) T(|v1 - v0|) / 2; between
    // G(v0) <= Ga and G(v1) >= Gb every displacement is met.
    const double Tc = change(vhigh_end - vlow_end, L).T, R = std::max(0.0, T - Tc);
    const double Tv = std::clamp((h - 0.5 * (v0 + v1) * Tc - v0 * R) / (v1 - v0), 0.0, R);
    DoubleSProfile p = assemble(h, v0, v1, v1, Tv, L);
    p.Tv0 = R - Tv;
    p.T = T;
    return p;
  }
  const Change c0 = change(std::abs(vc - v0), L), c1 = change(std::abs(vc - v1), L);
  DoubleSProfile p = assemble(h, v0, vc, v1, T - c0.T - c1.T, L);
  p.T = T;
  return p;
}

}  // namespace

DoubleSProfile plan_double_s(double q0, double q1, const DoubleSSpec& spec) {
  require_bounded(q0, "q0");
  require_bounded(q1, "q1");
  require_positive(spec.vmax, "vmax");
  require_positive(spec.amax, "amax");
  require_positive(spec.jmax, "jmax");
  require_bounded(spec.v0, "v0");
  require_bounded(spec.v1, "v1");
  if (spec.duration) require_positive(*spec.duration, "duration");
  for (auto [v, name] : {std::pair{spec.v0, "v0"}, {spec.v1, "v1"}})
    if (std::abs(v) > spec.vmax * (1.0 + kRel))
      throw Infeasible(str("|", name, "|=", std::abs(v), " exceeds vmax=", spec.vmax));

  const double sigma = q1 >= q0 ? 1.0 : -1.0;
  const double h = std::abs(q1 - q0);
  const double v0 = std::clamp(sigma * spec.v0, -spec.vmax, spec.vmax),
               v1 = std::clamp(sigma * spec.v1, -spec.vmax, spec.vmax);
  const Limits L{spec.amax, spec.jmax};
  DoubleSProfile p;
  if (h == 0.0 && v0 == 0.0 && v1 == 0.0) {
    p.T = p.Tv = spec.duration.value_or(0.0);  // nothing to move: hold q0
    p.jmax = L.j;
  } else {
    p = min_time(h, v0, v1, spec.vmax, L);
    if (spec.duration) {
      const double T = *spec.duration;
      if (T < p.T - tol(T, p.T))
        throw Infeasible(str("duration=", T, " is below the minimum time ", p.T, " from q0=", q0, " to q1=", q1,
                             " under vmax=", spec.vmax, ", amax=", L.a, ", jmax=", L.j));
      if (T > p.T) p = stretched(h, v0, v1, spec.vmax, T, p, L);
    }
  }
  for (double x : {p.vp, p.Ta, p.Tv, p.Td, p.T, p.alim1, p.alim2})
    if (!std::isfinite(x))
      throw InvalidInput(str("the profile from q0=", q0, " to q1=", q1, " overflows double precision (peak velocity ",
                             p.vp, ", duration ", p.T, ")"));
  p.q0 = q0, p.q1 = q1, p.sigma = sigma;
  return p;
}

}  // namespace rvc::traj
