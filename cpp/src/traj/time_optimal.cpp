// time_optimal(): input checks, the path on the grid, and the loop that lowers the limits
// where the result overshoots between grid points. The jerk limit is time_optimal_jerk.cpp.
#include "rvc/traj/time_optimal.hpp"

#include <algorithm>
#include <cmath>

#include "rvc/error.hpp"
#include "time_optimal_support.hpp"

namespace rvc::traj {

using detail::Excess;
using detail::Grid;
using detail::GridTiming;
using detail::kCorrections;
using detail::kTolerance;
using detail::PathReader;
using detail::Peaks;
using detail::Quintics;

namespace {

constexpr int kMaxGrid = 1000000;

void check_limits(const Eigen::VectorXd& v, int dof, const char* name) {
  if (v.size() != dof) throw InvalidInput(str(name, " has ", v.size(), " entries but the path has dof=", dof));
  for (int j = 0; j < dof; ++j)
    if (!(std::isfinite(v[j]) && v[j] > 0.0))
      throw InvalidInput(str(name, "[", j, "]=", v[j], " must be finite and > 0"));
}

// The path on the uniform grid; refuses interior points where q' vanishes, corners and gaps.
// Returns false for a path without motion (q' = 0 at every grid point and no displacement).
bool sample(const PiecewisePolynomial& path, const PathReader& reader, int n, Grid& g) {
  const int dof = path.dof();
  const double t0 = path.t0(), t1 = path.t1(), span = t1 - t0;
  g.n = n, g.dof = dof;
  g.s.resize(n + 1);
  g.ds.resize(n);
  for (int i = 0; i < n; ++i) g.s[i] = t0 + span * (static_cast<double>(i) / n);
  g.s[n] = t1;
  for (int i = 0; i < n; ++i) g.ds[i] = g.s[i + 1] - g.s[i];
  const std::size_t rows = static_cast<std::size_t>(n + 1) * dof;
  g.q.resize(rows), g.d1.resize(rows), g.d2.resize(rows), g.dq.resize(rows - dof);
  std::vector<double> e(3 * dof);
  int hint = 0, hint_d = 0;
  std::vector<double> speed(n + 1);  // max_j |q'_j(s_i)|
  double top = 0.0, qtop = 0.0;
  for (int i = 0; i <= n; ++i) {
    reader.eval(g.s[i], 2, e.data(), hint);
    const std::size_t r = static_cast<std::size_t>(i) * dof;
    double w = 0.0;
    for (int j = 0; j < dof; ++j) {
      g.q[r + j] = e[j], g.d1[r + j] = e[dof + j], g.d2[r + j] = e[2 * dof + j];
      w = std::max(w, std::abs(e[dof + j]));
      qtop = std::max(qtop, std::abs(e[j]));
    }
    speed[i] = w, top = std::max(top, w);
    if (i < n) reader.diff(g.s[i], g.ds[i], &g.dq[r], hint_d);
  }
  // Breaks inside (t0, t1): the two pieces must meet in position and direction.
  const int w = path.degree() + 1;
  for (int k = 1; k < path.pieces(); ++k) {
    const double b = path.breaks()[k];
    if (!(b > t0 && b < t1)) continue;
    const double L = b - path.breaks()[k - 1];
    for (int j = 0; j < dof; ++j) {
      const double* cl = &path.coefficients()[(static_cast<std::size_t>(k - 1) * dof + j) * w];
      const double* cr = cl + static_cast<std::size_t>(dof) * w;
      double p = 0.0, d = 0.0;
      for (int m = w - 1; m >= 0; --m) d = d * L + p, p = p * L + cl[m];
      if (std::abs(p - cr[0]) > 1e-9 * std::max(qtop, top * span))
        throw InvalidInput(str("the path jumps at s=", b, " (joint ", j, " by ", cr[0] - p, "); split the path there"));
      if (w > 1 && std::abs(d - cr[1]) > 1e-6 * top)
        throw InvalidInput(str("the path's derivative jumps at s=", b, " (joint ", j, ": ", d, " to ", cr[1],
                               "), a corner that needs a stop; split the path there"));
    }
  }
  if (!(top > 0.0)) {
    for (double d : g.dq)
      if (d != 0.0) throw InvalidInput(str("the path's derivative vanishes at every grid point but the path moves"));
    return false;
  }
  for (int i = 1; i < n; ++i)
    if (speed[i] < 1e-9 * top)
      throw InvalidInput(str("the path's derivative vanishes at s=", g.s[i], " (|q'|=", speed[i], ", up to ", top,
                             " elsewhere), a cusp or a stop; split the path there"));
  return true;
}

PiecewisePolynomial to_polynomial(Quintics& qs) {
  return PiecewisePolynomial(std::move(qs.breaks), qs.dof, 5, std::move(qs.coeffs));
}

}  // namespace

PiecewisePolynomial time_optimal(const PiecewisePolynomial& path, const Eigen::VectorXd& vmax,
                                 const Eigen::VectorXd& amax, const TimeOptimalOptions& options,
                                 TimeOptimalProfile* profile) {
  const int dof = path.dof();
  check_limits(vmax, dof, "vmax");
  check_limits(amax, dof, "amax");
  if (options.jmax) check_limits(*options.jmax, dof, "jmax");
  const int n = options.grid;
  if (n < 2 || n > kMaxGrid) throw InvalidInput(str("grid=", n, " must be in [2, ", kMaxGrid, "]"));
  if (!(path.t1() > path.t0()))
    throw InvalidInput(str("the path has zero duration (t0=t1=", path.t0(), "): there is no path to time"));

  const PathReader reader(path);
  Grid g;
  if (!sample(path, reader, n, g)) {  // no motion: a trajectory of zero duration
    std::vector<double> c(static_cast<std::size_t>(dof) * 6, 0.0);
    for (int j = 0; j < dof; ++j) c[static_cast<std::size_t>(j) * 6] = g.q[j];
    if (profile) *profile = {{path.t0(), path.t1()}, {0.0, 0.0}, {0.0}, {0.0, 0.0}};
    return PiecewisePolynomial({0.0, 0.0}, dof, 5, std::move(c));
  }

  if (options.jmax) {
    Quintics qs;
    detail::FilteredProfile fp;
    detail::jerk_limited(reader, g, vmax, amax, *options.jmax, qs, fp);
    if (profile) profile->s = fp.s, profile->sd = fp.sd, profile->u = fp.sdd, profile->t = fp.t;
    return to_polynomial(qs);
  }
  std::vector<double> v_eff(vmax.data(), vmax.data() + dof), a_eff(amax.data(), amax.data() + dof);
  GridTiming tm;
  Quintics qs;
  Peaks pk;
  Excess ex;
  for (int round = 0;; ++round) {
    detail::topp_ra(g, v_eff.data(), a_eff.data(), tm);
    detail::grid_quintics(g, tm, qs);
    detail::peaks(qs, false, pk);
    ex.measure(pk, vmax, amax, nullptr);
    if (ex.worst <= kTolerance) break;
    if (round == kCorrections) ex.give_up(vmax, amax, nullptr);
    Excess::lower(ex.v, v_eff, round);
    Excess::lower(ex.a, a_eff, round);
  }
  if (profile) {
    profile->s = g.s;
    profile->sd.resize(n + 1);
    for (int i = 0; i <= n; ++i) profile->sd[i] = std::sqrt(tm.x[i]);
    profile->u = tm.u;
    profile->t = tm.t;
  }
  return to_polynomial(qs);
}

namespace detail {

void Excess::measure(const Peaks& pk, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
                     const Eigen::VectorXd* jmax) {
  const int dof = static_cast<int>(vmax.size());
  v.resize(dof), a.resize(dof), j.assign(jmax ? dof : 0, 0.0);
  worst = -1.0;
  auto note = [&](double e, const char* what, int k) {
    if (e > worst) worst = e, name = what, joint = k;
  };
  for (int k = 0; k < dof; ++k) {
    note(v[k] = pk.v[k] / vmax[k] - 1.0, "vmax", k);
    note(a[k] = pk.a[k] / amax[k] - 1.0, "amax", k);
    if (jmax) note(j[k] = pk.j[k] / (*jmax)[k] - 1.0, "jmax", k);
  }
}

void Excess::lower(const std::vector<double>& e, std::vector<double>& lim, int round) {
  // A little more than the excess, doubling with every round: the recomputed timing can
  // overshoot again by nearly as much (its switches move with the limits).
  const double gain = 1.5 * std::ldexp(1.0, round);
  for (std::size_t k = 0; k < lim.size(); ++k)
    if (e[k] > 0.5 * kTolerance) lim[k] /= 1.0 + gain * e[k];
}

void Excess::give_up(const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax, const Eigen::VectorXd* jmax) const {
  const Eigen::VectorXd& limit = name[0] == 'v' ? vmax : name[0] == 'a' || !jmax ? amax : *jmax;
  throw Infeasible(str("the timing still exceeds ", name, "[", joint, "]=", limit[joint], " by ", worst,
                       " (relative) after ", kCorrections, " corrections of the limits; refine the grid"));
}

}  // namespace detail

}  // namespace rvc::traj
