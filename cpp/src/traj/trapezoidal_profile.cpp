// One-axis trapezoidal velocity profiles, one solver per constraint case.
//
// Everything is solved in the planning frame of B&M section 3.4: h = |q1 - q0| >= 0 and
// velocities multiplied by sigma = sign(q1 - q0). A profile accelerates for ta, cruises at
// vc and decelerates for td; with end velocities v0, v1 and phase acceleration a its
// displacement is
//   H(vc) = vc T - [(vc - v0)|vc - v0| + (vc - v1)|vc - v1|] / (2 a),          (1)
// which reduces to B&M eq. (3.14) when vc >= max(v0, v1).
#include <algorithm>
#include <cmath>

#include "phases.hpp"
#include "rvc/error.hpp"
#include "rvc/traj/trapezoidal.hpp"

namespace rvc::traj {
namespace {

using detail::require_bounded;
using detail::require_positive;

double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

// Relative tolerance for feasibility comparisons: accepts requests that sit on a limit
// (for example vmax exactly equal to 2h/T) up to rounding.
constexpr double kRel = 1e-12;
double tol(double a, double b) { return kRel * std::max({1.0, std::abs(a), std::abs(b)}); }

double displacement(double vc, double T, double a, double v0, double v1) {  // eq. (1)
  return vc * T - ((vc - v0) * std::abs(vc - v0) + (vc - v1) * std::abs(vc - v1)) / (2.0 * a);
}

TrapezoidProfile make(double h, double v0, double vc, double v1, double ta, double td, double T, double a_acc,
                      double a_dec) {
  TrapezoidProfile p;
  p.h = h, p.v0 = v0, p.vc = vc, p.v1 = v1;
  p.ta = ta, p.td = td, p.T = T;
  p.a_acc = a_acc, p.a_dec = a_dec;
  return p;
}

// Smaller root of x^2 - B x + C = 0 (real roots assumed; D clamped at 0), without
// cancellation.
double smaller_root(double B, double C) {
  const double sq = std::sqrt(std::max(0.0, B * B - 4.0 * C));
  if (B > 0.0) return (B + sq) > 0.0 ? 2.0 * C / (B + sq) : 0.0;
  return 0.5 * (B - sq);
}

}  // namespace

namespace profile {

TrapezoidProfile duration_tc(double h, double T, double tc, double v0, double v1) {
  if (tc > 0.5 * T + tol(T, tc))
    throw Infeasible(
        str("tc=", tc, " exceeds duration/2=", 0.5 * T, ": the acceleration and deceleration phases would overlap"));
  tc = std::min(tc, 0.5 * T);
  // h = (v0 + vc) tc / 2 + vc (T - 2 tc) + (vc + v1) tc / 2
  const double vc = (h - 0.5 * (v0 + v1) * tc) / (T - tc);
  return make(h, v0, vc, v1, tc, tc, T, (vc - v0) / tc, (v1 - vc) / tc);
}

TrapezoidProfile duration_amax(double h, double T, double a, double v0, double v1) {
  const double m = std::min(v0, v1), M = std::max(v0, v1);
  if (a * T < (M - m) - tol(a * T, M - m))
    throw Infeasible(str("amax=", a, " is below |v1 - v0|/T=", (M - m) / T,
                         ", the least acceleration that changes the velocity from v0=", v0, " to v1=", v1,
                         " in T=", T));
  const double vlo = 0.5 * (v0 + v1 - a * T), vhi = 0.5 * (v0 + v1 + a * T);
  const double h_hi = displacement(vhi, T, a, v0, v1), h_lo = displacement(vlo, T, a, v0, v1);
  if (h > h_hi + tol(h, h_hi)) {
    // B&M eq. (3.15): the acceleration at which the cruise phase vanishes.
    const double s = v0 + v1;
    const double alim =
        (2.0 * h - T * s + std::sqrt(4.0 * h * h - 4.0 * h * s * T + 2.0 * (v0 * v0 + v1 * v1) * T * T)) / (T * T);
    throw Infeasible(
        str("amax=", a, " is below the minimum ", alim, " for h=", h, ", T=", T, ", v0=", v0, ", v1=", v1));
  }
  if (h < h_lo - tol(h, h_lo))
    throw Infeasible(str("h=", h, " is below the minimum displacement ", h_lo, " reachable in T=", T, " from v0=", v0,
                         " to v1=", v1, " with amax=", a,
                         ": the end velocities carry the motion further (shorten T or raise amax)"));
  h = std::clamp(h, h_lo, h_hi);
  double vc;
  if (h >= displacement(M, T, a, v0, v1)) {
    // vc >= max(v0, v1): 2 vc^2 - 2 vc (v0 + v1 + a T) + v0^2 + v1^2 + 2 a h = 0, B&M (3.16)
    vc = smaller_root(v0 + v1 + a * T, 0.5 * (v0 * v0 + v1 * v1) + a * h);
  } else if (h <= displacement(m, T, a, v0, v1)) {
    // vc <= min(v0, v1): vc^2 + vc (a T - v0 - v1) + (v0^2 + v1^2)/2 - a h = 0, larger root
    vc = -smaller_root(a * T - v0 - v1, 0.5 * (v0 * v0 + v1 * v1) - a * h);
  } else {
    // min < vc < max: (1) is linear, H = vc (T - (M - m)/a) + (M^2 - m^2)/(2a)
    const double slope = T - (M - m) / a;
    vc = slope > 0.0 ? (h - (M * M - m * m) / (2.0 * a)) / slope : 0.5 * (m + M);
  }
  vc = std::clamp(vc, vlo, vhi);
  double ta = std::abs(vc - v0) / a, td = std::abs(vc - v1) / a;
  if (ta + td > T) td = std::max(0.0, T - ta);  // rounding only: |vc - v0| + |vc - v1| <= a T
  return make(h, v0, vc, v1, ta, td, T, sgn(vc - v0) * a, sgn(v1 - vc) * a);
}

TrapezoidProfile duration_vmax(double h, double T, double vc, double v0, double v1) {
  // From (1): a = [(vc - v0)|vc - v0| + (vc - v1)|vc - v1|] / (2 (vc T - h)).
  const double num = (vc - v0) * std::abs(vc - v0) + (vc - v1) * std::abs(vc - v1);
  const double den = 2.0 * (vc * T - h);
  if (std::abs(num) <= tol(vc * vc, 0.0) && std::abs(den) <= tol(h, vc * T))
    return make(h, v0, vc, v1, 0.0, 0.0, T, 0.0, 0.0);  // pure cruise
  if (!(den > 0.0))
    throw Infeasible(
        str("vmax=", vc, " is too low: covering h=", h, " in T=", T, " needs a cruise velocity above h/T=", h / T));
  if (!(num > 0.0))
    throw Infeasible(str("vmax=", vc, " with v0=", v0, ", v1=", v1,
                         " gives no trapezoidal profile: the cruise velocity must exceed the end "
                         "velocities on average"));
  const double a = num / den;
  double ta = std::abs(vc - v0) / a, td = std::abs(vc - v1) / a;
  if (ta + td > T + tol(T, 0.0)) {
    if (v0 == 0.0 && v1 == 0.0)
      throw Infeasible(str("vmax=", vc, " exceeds the maximum 2h/T=", 2.0 * h / T, " for h=", h, ", T=", T));
    throw Infeasible(str("vmax=", vc, " is too high for h=", h, ", T=", T, ", v0=", v0, ", v1=", v1,
                         ": its acceleration phases last ", ta + td, " > T"));
  }
  if (ta + td > T) td = T - ta;
  return make(h, v0, vc, v1, ta, td, T, sgn(vc - v0) * a, sgn(v1 - vc) * a);
}

TrapezoidProfile amax_vmax(double h, double a, double vmax, double v0, double v1) {
  if (std::abs(v0) > vmax * (1.0 + kRel)) throw Infeasible(str("|v0|=", std::abs(v0), " exceeds vmax=", vmax));
  if (std::abs(v1) > vmax * (1.0 + kRel)) throw Infeasible(str("|v1|=", std::abs(v1), " exceeds vmax=", vmax));
  const double dv2 = std::abs(v0 * v0 - v1 * v1);
  if (h * a < 0.5 * dv2 - tol(h * a, dv2)) {
    if (h == 0.0)
      throw Infeasible(str("h=0 with |v0|=", std::abs(v0), " != |v1|=", std::abs(v1),
                           ": no acceleration changes the speed without moving"));
    throw Infeasible(str("amax=", a, " is below the minimum ", dv2 / (2.0 * h),
                         " (|v0^2 - v1^2|/(2h)) that changes the velocity from v0=", v0, " to v1=", v1,
                         " within h=", h));
  }
  // B&M section 3.2.7: is vmax reached?
  if (h * a > vmax * vmax - 0.5 * (v0 * v0 + v1 * v1)) {
    const double ta = (vmax - v0) / a, td = (vmax - v1) / a;
    const double T =
        h / vmax + (vmax - v0) * (vmax - v0) / (2.0 * a * vmax) + (vmax - v1) * (vmax - v1) / (2.0 * a * vmax);
    return make(h, v0, vmax, v1, ta, td, T, a, -a);
  }
  const double vlim = std::sqrt(std::max(0.0, h * a + 0.5 * (v0 * v0 + v1 * v1)));
  const double ta = std::max(0.0, (vlim - v0) / a), td = std::max(0.0, (vlim - v1) / a);
  return make(h, v0, vlim, v1, ta, td, ta + td, a, -a);
}

}  // namespace profile

TrapezoidProfile plan_trapezoid(double q0, double q1, const TrapezoidSpec& spec) {
  require_bounded(q0, "q0");
  require_bounded(q1, "q1");
  require_bounded(spec.v0, "v0");
  require_bounded(spec.v1, "v1");
  const bool D = spec.duration.has_value(), C = spec.tc.has_value(), A = spec.amax.has_value(),
             V = spec.vmax.has_value();
  const int given = D + C + A + V;
  if (given != 2 || (C && !D) || (D && !(C || A || V))) {
    std::string got;
    for (auto [flag, name] : {std::pair{D, "duration"}, {C, "tc"}, {A, "amax"}, {V, "vmax"}})
      if (flag) got += got.empty() ? name : std::string(", ") + name;
    throw InvalidInput(str("trapezoidal: got (", got.empty() ? "nothing" : got,
                           "); give exactly one of (duration, tc), (duration, amax), "
                           "(duration, vmax), (amax, vmax)"));
  }
  if (D) require_positive(*spec.duration, "duration");
  if (C) require_positive(*spec.tc, "tc");
  if (A) require_positive(*spec.amax, "amax");
  if (V) require_positive(*spec.vmax, "vmax");

  const double sigma = q1 >= q0 ? 1.0 : -1.0;
  const double h = std::abs(q1 - q0), v0 = sigma * spec.v0, v1 = sigma * spec.v1;
  TrapezoidProfile p;
  if (h == 0.0 && v0 == 0.0 && v1 == 0.0) {
    p.T = D ? *spec.duration : 0.0;  // nothing to move: hold q0
  } else if (D && C) {
    p = profile::duration_tc(h, *spec.duration, *spec.tc, v0, v1);
  } else if (D && A) {
    p = profile::duration_amax(h, *spec.duration, *spec.amax, v0, v1);
  } else if (D && V) {
    p = profile::duration_vmax(h, *spec.duration, *spec.vmax, v0, v1);
  } else {
    p = profile::amax_vmax(h, *spec.amax, *spec.vmax, v0, v1);
  }
  for (double x : {p.vc, p.ta, p.td, p.T, p.a_acc, p.a_dec})
    if (!std::isfinite(x))
      throw InvalidInput(str("the profile from q0=", q0, " to q1=", q1, " overflows double precision (cruise velocity ",
                             p.vc, ", acceleration ", p.a_acc, ", duration ", p.T, ")"));
  p.q0 = q0;
  p.q1 = q1;
  p.sigma = sigma;
  return p;
}

}  // namespace rvc::traj
