// time_optimal(): input checks, the path on the grid, and the loops that lower the limits
// where the result overshoots between grid points (and, with jmax, search the filter width).
#include "rvc/traj/time_optimal.hpp"

#include <algorithm>
#include <cmath>

#include "rvc/error.hpp"
#include "time_optimal_support.hpp"

namespace rvc::traj {

using detail::Grid;
using detail::GridTiming;
using detail::PathReader;
using detail::Peaks;
using detail::Quintics;

namespace {

constexpr int kMaxGrid = 1000000;
constexpr double kTolerance = 1e-9;  // relative excess over a limit accepted in the result
constexpr int kCorrections = 5;      // lowerings of the limits before giving up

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

// Relative excess of the peaks over the limits, the largest one, and what it was.
struct Excess {
  std::vector<double> v, a, j;
  double worst = 0.0;
  const char* name = "vmax";
  int joint = 0;
};

void excess(const Peaks& pk, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax, const Eigen::VectorXd* jmax,
            Excess& ex) {
  const int dof = static_cast<int>(vmax.size());
  ex.v.resize(dof), ex.a.resize(dof), ex.j.assign(jmax ? dof : 0, 0.0);
  ex.worst = -1.0;
  auto note = [&](double e, const char* name, int j) {
    if (e > ex.worst) ex.worst = e, ex.name = name, ex.joint = j;
  };
  for (int j = 0; j < dof; ++j) {
    note(ex.v[j] = pk.v[j] / vmax[j] - 1.0, "vmax", j);
    note(ex.a[j] = pk.a[j] / amax[j] - 1.0, "amax", j);
    if (jmax) note(ex.j[j] = pk.j[j] / (*jmax)[j] - 1.0, "jmax", j);
  }
}

// Lowers each limit that was exceeded by a little more than its excess.
void lower_limits(const std::vector<double>& e, std::vector<double>& lim) {
  for (std::size_t j = 0; j < lim.size(); ++j)
    if (e[j] > 0.5 * kTolerance) lim[j] /= 1.0 + 1.5 * e[j];
}

[[noreturn]] void give_up(const Excess& ex, const Eigen::VectorXd& limit) {
  throw Infeasible(str("the timing still exceeds ", ex.name, "[", ex.joint, "]=", limit[ex.joint], " by ", ex.worst,
                       " (relative) after ", kCorrections, " corrections of the limits; refine the grid"));
}

const Eigen::VectorXd& limit_of(const Excess& ex, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                const Eigen::VectorXd& j) {
  return ex.name[0] == 'v' ? v : ex.name[0] == 'a' ? a : j;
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

  std::vector<double> v_eff(vmax.data(), vmax.data() + dof), a_eff(amax.data(), amax.data() + dof);
  GridTiming tm;
  Quintics qs;
  Peaks pk;
  Excess ex;
  if (!options.jmax) {
    for (int round = 0;; ++round) {
      detail::topp_ra(g, v_eff.data(), a_eff.data(), tm);
      detail::grid_quintics(g, tm, qs);
      detail::peaks(qs, false, pk);
      excess(pk, vmax, amax, nullptr, ex);
      if (ex.worst <= kTolerance) break;
      if (round == kCorrections) give_up(ex, ex.name[0] == 'v' ? vmax : amax);
      lower_limits(ex.v, v_eff);
      lower_limits(ex.a, a_eff);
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

  // jmax: the filter width tau by doubling and bisection on the largest jerk ratio.
  const Eigen::VectorXd& jmax = *options.jmax;
  detail::FilteredProfile fp, fp_try;
  Quintics try_qs;
  Peaks try_pk;
  auto jerk_ratio = [&](const Peaks& p) {
    double r = 0.0;
    for (int j = 0; j < dof; ++j) r = std::max(r, p.j[j] / jmax[j]);
    return r;
  };
  double plo = 0.0, phi = 0.0;  // the last round's bracket of tau
  for (int round = 0;; ++round) {
    detail::topp_ra(g, v_eff.data(), a_eff.data(), tm);
    // Try tau: true when the jerk is within jmax; the passing result is kept.
    double ratio = 0.0;
    auto attempt = [&](double tau) {
      detail::filtered_quintics(reader, g, tm, tau, try_qs, &fp_try);
      detail::peaks(try_qs, true, try_pk);
      ratio = jerk_ratio(try_pk);
      if (ratio > 1.0 + 0.5 * kTolerance) return false;  // (a width that is exact passes despite rounding)
      std::swap(qs, try_qs), std::swap(pk, try_pk), std::swap(fp, fp_try);
      return true;
    };
    double lo = 0.0, hi = 0.0;  // tau failing (0: none found) and passing (0: none yet)
    int bisections = 4;
    if (phi > 0.0 && plo > 0.0 && attempt(phi) && !attempt(plo)) {
      hi = phi, lo = plo, bisections = 0;  // the limits moved little: the last bracket holds
    } else {
      // From max_j amax_j / jmax_j (the width that turns an acceleration step of amax_j into a
      // ramp at jmax_j): halving while it passes, or doubling until it does.
      // tau stays above 5% of the mean grid interval: the window then spans more than
      // rounding, so s(t) - s(t - tau) keeps its digits.
      const double tau_min = 0.05 * tm.t[n] / n;
      double tau = phi;
      if (tau == 0.0)
        for (int j = 0; j < dof; ++j) tau = std::max(tau, a_eff[j] / jmax[j]);
      tau = std::max(tau, tau_min);
      if (attempt(tau)) {
        hi = tau;
        for (int k = 0; k < 3 && lo == 0.0 && 0.5 * hi >= tau_min; ++k) (attempt(0.5 * hi) ? hi : lo) = 0.5 * hi;
      } else {
        lo = tau;
        double prev = ratio;
        for (int k = 0; k < 20; ++k) {
          if (attempt(2.0 * lo)) {
            hi = 2.0 * lo;
            break;
          }
          lo *= 2.0;
          if (ratio > 0.95 * prev && k >= 2) break;  // the filter no longer lowers the jerk
          prev = ratio;
        }
      }
    }
    if (hi == 0.0) {
      // The jerk is the path's own (q''' sd^3 and q'' sd sdd), which averaging does not
      // lower: slow down and search again.
      if (round == kCorrections)
        throw Infeasible(str("the jerk stays ", ratio, " times jmax for every filter width tried; lower vmax or amax"));
      for (int j = 0; j < dof; ++j) v_eff[j] /= std::cbrt(ratio) * 1.01, a_eff[j] /= std::cbrt(ratio * ratio) * 1.01;
      plo = phi = 0.0;
      continue;
    }
    for (int k = 0; k < bisections && lo > 0.0; ++k) {
      const double mid = 0.5 * (lo + hi);
      (attempt(mid) ? hi : lo) = mid;
    }
    plo = lo, phi = hi;
    excess(pk, vmax, amax, &jmax, ex);
    if (ex.worst <= kTolerance) break;
    if (round == kCorrections) give_up(ex, limit_of(ex, vmax, amax, jmax));
    lower_limits(ex.v, v_eff);
    lower_limits(ex.a, a_eff);
  }
  if (profile) profile->s = fp.s, profile->sd = fp.sd, profile->u = fp.sdd, profile->t = fp.t;
  return to_polynomial(qs);
}

}  // namespace rvc::traj
