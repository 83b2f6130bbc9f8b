// The jerk approximation of time_optimal(): the grid timing s(t) averaged over a window of
// width tau, s_f(t) = (1/tau) int_{t-tau}^{t} s (B&M section 3.4's FIR view of the double-S
// profile: a moving average turns a trapezoidal velocity into a double-S one).
//
// With s held at its ends outside [0, T], s_f' = (s(t) - s(t-tau)) / tau,
// s_f'' = (s'(t) - s'(t-tau)) / tau and s_f''' = (u(t) - u(t-tau)) / tau, constant between
// consecutive events t_i and t_i + tau: s_f is a cubic there, s_f'' is continuous.
#include <algorithm>
#include <cmath>
#include <limits>

#include "time_optimal_support.hpp"

namespace rvc::traj::detail {
namespace {

struct Event {
  double t, sd, sdd, j;  // time, s_f' and s_f'' there, s_f''' until the next event
};

}  // namespace

void filtered_quintics(const PathReader& path, const Grid& g, const GridTiming& tm, double tau, Quintics& out,
                       FilteredProfile* profile) {
  const int n = g.n, dof = g.dof;
  const double inf = std::numeric_limits<double>::infinity();
  const double len = g.s[n] - g.s[0];
  std::vector<double> sd(n + 1);
  for (int i = 0; i <= n; ++i) sd[i] = std::sqrt(tm.x[i]);
  // The grid timing on interval k at offset d from its start, with k = -1 before the start
  // and k = n after the end (at rest). sig = s - s_0.
  auto base = [&](int k, double d, double& sig, double& v, double& u) {
    if (k < 0) {
      sig = v = u = 0.0;
    } else if (k >= n) {
      sig = len, v = u = 0.0;
    } else {
      u = tm.u[k];
      sig = (g.s[k] - g.s[0]) + d * (sd[k] + 0.5 * u * d);
      v = sd[k] + u * d;
    }
  };
  // Events: the merge of the breaks t_i (of s(t)) and t_i + tau (of s(t - tau)). Each side
  // keeps the interval it is in and the event that started it, so that the offsets are
  // differences of the events' own times (t_i + tau - tau need not round back to t_i).
  std::vector<Event> ev;
  ev.reserve(2 * static_cast<std::size_t>(n) + 2);
  {
    int ia = 0, ib = 0, ka = -1, kb = -1;
    double ra = 0.0, rb = 0.0;
    while (ia <= n || ib <= n) {
      const double ea = ia <= n ? tm.t[ia] : inf, eb = ib <= n ? tm.t[ib] + tau : inf;
      const double e = std::min(ea, eb);
      if (ea == e) ka = ia, ra = ea, ++ia;
      if (eb == e) kb = ib, rb = eb, ++ib;
      double sa, va, ua, sb, vb, ub;
      base(ka, e - ra, sa, va, ua);
      base(kb, e - rb, sb, vb, ub);
      ev.push_back({e, (sa - sb) / tau, (va - vb) / tau, (ua - ub) / tau});
    }
  }
  const int ne = static_cast<int>(ev.size());
  // Output breaks: the events, less those closer than gmin to the previous one kept (a
  // piece of a few ulps would amplify rounding; s_f stays exact across a dropped event,
  // only the quintic no longer has a break at its jerk step).
  const double gmin = 1e-3 * tm.t[n] / n;
  std::vector<int> keep{0};
  for (int k = 1; k < ne; ++k) {
    if (ev[k].t - ev[keep.back()].t >= gmin)
      keep.push_back(k);
    else if (k == ne - 1)
      keep.back() = k;
  }
  if (keep.size() < 2) keep = {0, ne - 1};
  const int pieces = static_cast<int>(keep.size()) - 1;
  // Per piece, with h its length and ta its start: R = ds - sd_a h - sdd_a h^2 / 2 and
  // Rd = sd_b - sd_a - sdd_a h, the remainders of s_f and s_f' beyond their quadratic and
  // linear parts, as integrals of the piecewise constant jerk of s_f (no cancellation).
  std::vector<double> s(pieces + 1), ds(pieces), rem(pieces), remd(pieces);
  s[0] = g.s[0];
  double sum = 0.0, comp = 0.0;
  for (int m = 0; m < pieces; ++m) {
    const Event& a = ev[keep[m]];
    const double h = ev[keep[m + 1]].t - a.t;
    double R = 0.0, Rd = 0.0;
    for (int k = keep[m]; k < keep[m + 1]; ++k) {
      const double w0 = h - (ev[k].t - a.t), w1 = k + 1 == keep[m + 1] ? 0.0 : h - (ev[k + 1].t - a.t);
      R += ev[k].j * (w0 * w0 * w0 - w1 * w1 * w1) / 6.0;
      Rd += ev[k].j * (w0 * w0 - w1 * w1) / 2.0;
    }
    rem[m] = R, remd[m] = Rd;
    ds[m] = h * (a.sd + 0.5 * h * a.sdd) + R;
    const double y = ds[m] - comp, t = sum + y;  // compensated sum
    comp = (t - sum) - y;
    sum = t;
    s[m + 1] = g.s[0] + sum;
  }
  s[pieces] = g.s[n];
  // Quintic Hermite pieces through q(s_f(t)) with qd = q' s_f', qdd = q'' s_f'^2 + q' s_f''.
  // The residuals r0 = p1 - p0 - v0 h - a0 h^2 / 2 and r1 = v1 - v0 - a0 h come from the
  // Taylor coefficients d_m of the path at s_a (q(s_a + ds) = sum d_m ds^m), where they are
  // O(h^3) and O(h^2) sums of their own: from differences of positions and velocities they
  // would carry rounding errors of the size eps |qd| h, which divided by h^3 show as jerk.
  out.dof = dof;
  out.breaks.resize(pieces + 1);
  out.coeffs.resize(static_cast<std::size_t>(pieces) * dof * 6);
  // (tc: Taylor coefficients at the piece's start, tn: at its end, which the next piece
  // starts from; d_0 = q, d_1 = q', 2 d_2 = q''.)
  const int deg = path.degree();
  std::vector<double> tc((deg + 1) * dof), tn((deg + 1) * dof), dq(dof);
  auto d = [dof, deg](const std::vector<double>& t, int k, int j) { return k <= deg ? t[k * dof + j] : 0.0; };
  int hint = 0, hint_n = 0, hint_d = 0;
  bool smooth = path.taylor(s[0], ds[0], tc.data(), hint);
  for (int m = 0; m < pieces; ++m) {
    const Event& a = ev[keep[m]];
    const Event& b = ev[keep[m + 1]];
    out.breaks[m] = a.t;
    const double h = b.t - a.t, R = rem[m], Rd = remd[m], dsm = ds[m];
    const bool next = path.taylor(s[m + 1], m + 1 < pieces ? ds[m + 1] : 0.0, tn.data(), hint_n);
    const double E1 = 0.5 * a.sdd * h * h + R, E2 = a.sdd * h + Rd, sdb = a.sd + E2;
    if (!smooth) path.diff(s[m], dsm, dq.data(), hint_d);  // a break of the path inside
    for (int j = 0; j < dof; ++j) {
      const double d1 = d(tc, 1, j), d2 = d(tc, 2, j);
      const double v0 = d1 * a.sd, a0 = 2.0 * d2 * a.sd * a.sd + d1 * a.sdd;
      const double v1 = d(tn, 1, j) * b.sd, a1 = 2.0 * d(tn, 2, j) * b.sd * b.sd + d(tn, 1, j) * b.sdd;
      double* c = &out.coeffs[(static_cast<std::size_t>(m) * dof + j) * 6];
      if (!smooth) {
        hermite5(h, tc[j], v0, a0, dq[j], v1, a1, c);
        continue;
      }
      double w0 = 0.0, w1 = 0.0;  // sum_{k>=3} d_k ds^k and sum_{k>=3} k d_k ds^(k-1)
      for (int k = deg; k >= 3; --k) w0 = (w0 + tc[k * dof + j]) * dsm, w1 = w1 * dsm + k * tc[k * dof + j];
      w0 *= dsm * dsm, w1 *= dsm * dsm;
      const double r0 = d1 * R + d2 * E1 * (dsm + a.sd * h) + w0;
      const double r1 = d1 * Rd + 2.0 * d2 * (a.sd * (h * E2 + E1) + E1 * E2) + w1 * sdb;
      hermite5_residuals(h, tc[j], v0, a0, r0, r1, a1 - a0, c);
    }
    std::swap(tc, tn);
    smooth = next;
  }
  out.breaks[pieces] = ev[keep[pieces]].t;
  if (profile) {
    profile->s = s;
    profile->t = out.breaks;
    profile->sd.resize(pieces + 1);
    profile->sdd.resize(pieces);
    for (int m = 0; m <= pieces; ++m) profile->sd[m] = ev[keep[m]].sd;
    for (int m = 0; m < pieces; ++m) profile->sdd[m] = ev[keep[m]].sdd;
  }
}

}  // namespace rvc::traj::detail
