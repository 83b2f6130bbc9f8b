// The output of time_optimal(): the path read from its coefficients, quintic Hermite pieces
// of q(s(t)) on the grid, and the exact extrema of quintic pieces.
//
// Accuracy: a quintic's third-order coefficients come from p1 - p0 - v0 h - a0 h^2 / 2 over
// h^3, so p1 - p0 is taken from PathReader::diff (relative accuracy) rather than from two
// rounded positions (whose error, divided by h^2 on a fine grid, would show as acceleration).
#include <algorithm>
#include <cmath>
#include <limits>

#include "time_optimal_support.hpp"

namespace rvc::traj::detail {

PathReader::PathReader(const PiecewisePolynomial& path)
    : b_(path.breaks().data()),
      c_(path.coefficients().data()),
      pieces_(path.pieces()),
      dof_(path.dof()),
      width_(path.degree() + 1) {}

int PathReader::piece(double s, int& hint) const {
  auto in = [&](int k) { return b_[k] <= s && (s < b_[k + 1] || k == pieces_ - 1); };
  if (hint >= 0 && hint < pieces_) {
    if (in(hint)) return hint;
    if (hint + 1 < pieces_ && in(hint + 1)) return ++hint;
  }
  hint = static_cast<int>(std::upper_bound(b_, b_ + pieces_, s) - b_) - 1;
  hint = std::clamp(hint, 0, pieces_ - 1);
  return hint;
}

void PathReader::eval(double s, int k, double* out, int& hint) const {
  const int p = piece(s, hint);
  const double tau = s - b_[p];
  for (int j = 0; j < dof_; ++j) {
    const double* c = c_ + (static_cast<std::size_t>(p) * dof_ + j) * width_;
    // Horner for the Taylor coefficients v_r = q^(r)(s) / r!.
    double v0 = 0.0, v1 = 0.0, v2 = 0.0, v3 = 0.0;
    for (int m = width_ - 1; m >= 0; --m) {
      v3 = v3 * tau + v2;
      v2 = v2 * tau + v1;
      v1 = v1 * tau + v0;
      v0 = v0 * tau + c[m];
    }
    out[j] = v0;
    if (k >= 1) out[dof_ + j] = v1;
    if (k >= 2) out[2 * dof_ + j] = 2.0 * v2;
    if (k >= 3) out[3 * dof_ + j] = 6.0 * v3;
  }
}

void PathReader::diff(double s, double ds, double* out, int& hint) const {
  std::fill(out, out + dof_, 0.0);
  int p = piece(s, hint);
  double lo = s - b_[p], left = ds;
  for (;;) {
    // The part in piece p: [lo, lo + len] in local coordinates.
    const bool last = p == pieces_ - 1 || s + ds <= b_[p + 1];
    const double len = last ? left : std::min(left, (b_[p + 1] - b_[p]) - lo);
    const double hi = lo + len;
    for (int j = 0; j < dof_; ++j) {
      // q(hi) - q(lo) = len * sum_m c_m P_m with P_m = sum_{l<m} hi^l lo^(m-1-l), all terms >= 0.
      const double* c = c_ + (static_cast<std::size_t>(p) * dof_ + j) * width_;
      double acc = 0.0, pm = 1.0, lom = lo;
      for (int m = 1; m < width_; ++m) {
        acc += c[m] * pm;
        pm = hi * pm + lom;
        lom *= lo;
      }
      out[j] += len * acc;
    }
    left -= len;
    if (last || !(left > 0.0)) break;
    ++p, lo = 0.0;
  }
  hint = p;
}

bool PathReader::taylor(double s, double ds, double* out, int& hint) const {
  const int p = piece(s, hint);
  const double o = s - b_[p];
  const int deg = width_ - 1;
  double c[PiecewisePolynomial::kMaxDegree + 1];
  for (int j = 0; j < dof_; ++j) {
    std::copy_n(c_ + (static_cast<std::size_t>(p) * dof_ + j) * width_, width_, c);
    for (int k = 0; k < deg; ++k)  // Taylor shift by o: repeated synthetic division
      for (int i = deg - 1; i >= k; --i) c[i] += o * c[i + 1];
    for (int m = 0; m <= deg; ++m) out[m * dof_ + j] = c[m];
  }
  return p == pieces_ - 1 || s + ds <= b_[p + 1];
}

void grid_quintics(const Grid& g, const GridTiming& tm, Quintics& out) {
  const int n = g.n, dof = g.dof;
  out.dof = dof;
  out.breaks = tm.t;
  out.coeffs.resize(static_cast<std::size_t>(n) * dof * 6);
  double sd0 = std::sqrt(tm.x[0]);
  for (int i = 0; i < n; ++i) {
    const double sd1 = std::sqrt(tm.x[i + 1]), x0 = tm.x[i], x1 = tm.x[i + 1], u = tm.u[i];
    // The interval's own duration, not the difference of the rounded breaks: the data are
    // consistent on it, and the evaluator's rounding of t - t_i only shifts the end by ulps.
    const double h = 2.0 * g.ds[i] / (sd0 + sd1);
    const std::size_t r0 = static_cast<std::size_t>(i) * dof, r1 = r0 + dof;
    for (int j = 0; j < dof; ++j) {
      const double d10 = g.d1[r0 + j], d11 = g.d1[r1 + j];
      hermite5(h, g.q[r0 + j], d10 * sd0, g.d2[r0 + j] * x0 + d10 * u, g.dq[r0 + j], d11 * sd1,
               g.d2[r1 + j] * x1 + d11 * u, &out.coeffs[(r0 + j) * 6]);
    }
    sd0 = sd1;
  }
}

namespace {

// Real roots of a t^2 + b t + c in (0, h), sorted; returns their number.
int roots2(double a, double b, double c, double h, double* r) {
  double x[2];
  int m = 0;
  if (a == 0.0) {
    if (b != 0.0) x[m++] = -c / b;
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      if (q != 0.0) {
        x[m++] = q / a;
        x[m++] = c / q;
      } else {
        x[m++] = 0.0;
      }
    }
  }
  int k = 0;
  for (int i = 0; i < m; ++i)
    if (x[i] > 0.0 && x[i] < h) r[k++] = x[i];
  if (k == 2 && r[0] > r[1]) std::swap(r[0], r[1]);
  return k;
}

double poly(const double* c, int n, double t) {  // sum_{k<n} c_k t^k
  double v = 0.0;
  for (int k = n - 1; k >= 0; --k) v = v * t + c[k];
  return v;
}

// The root of the cubic a (coefficients ac) on [lo, hi], where it changes sign and is
// monotone: Newton steps kept inside the bracket, bisection when they leave it.
double cubic_root(const double* ac, double lo, double hi, double flo) {
  const double dc[3] = {ac[1], 2.0 * ac[2], 3.0 * ac[3]};
  double t = 0.5 * (lo + hi);
  for (int it = 0; it < 60; ++it) {
    const double f = poly(ac, 4, t);
    if (f == 0.0) return t;
    if ((f < 0.0) == (flo < 0.0))
      lo = t;
    else
      hi = t;
    const double d = poly(dc, 3, t);
    double tn = d != 0.0 ? t - f / d : 0.5 * (lo + hi);
    if (!(tn > lo && tn < hi)) tn = 0.5 * (lo + hi);
    if (std::abs(tn - t) <= 1e-15 * (hi + std::abs(t))) return tn;
    t = tn;
  }
  return t;
}

}  // namespace

void peaks(const Quintics& qs, bool jerk, Peaks& out) {
  const int dof = qs.dof, pieces = static_cast<int>(qs.breaks.size()) - 1;
  out.v.assign(dof, 0.0);
  out.a.assign(dof, 0.0);
  out.j.assign(jerk ? dof : 0, 0.0);
  for (int k = 0; k < pieces; ++k) {
    const double h = qs.breaks[k + 1] - qs.breaks[k];
    for (int j = 0; j < dof; ++j) {
      const double* c = &qs.coeffs[(static_cast<std::size_t>(k) * dof + j) * 6];
      const double vc[5] = {c[1], 2 * c[2], 3 * c[3], 4 * c[4], 5 * c[5]};
      const double ac[4] = {2 * c[2], 6 * c[3], 12 * c[4], 20 * c[5]};
      const double jc[3] = {6 * c[3], 24 * c[4], 60 * c[5]};
      const double a0 = ac[0], a1 = poly(ac, 4, h);
      // The acceleration's Bernstein coefficients on [0, h] bound it (convex hull): where
      // they all have one sign the velocity is monotone (its extrema are the ends), where
      // they are within the largest |a| found so far the piece cannot raise it.
      const double b1 = a0 + jc[0] * h / 3.0, b2 = a1 - poly(jc, 3, h) * h / 3.0;
      const bool one_sign = (a0 > 0 && a1 > 0 && b1 > 0 && b2 > 0) || (a0 < 0 && a1 < 0 && b1 < 0 && b2 < 0);
      double& vmax = out.v[j];
      double& amax = out.a[j];
      vmax = std::max({vmax, std::abs(vc[0]), std::abs(poly(vc, 5, h))});
      amax = std::max({amax, std::abs(a0), std::abs(a1)});
      if (!one_sign || std::max(std::abs(b1), std::abs(b2)) > amax) {
        // Exactly: the acceleration at the roots of the jerk, which split [0, h] into
        // stretches where the acceleration is monotone, each holding at most one velocity
        // extremum (where the acceleration changes sign).
        double pts[4] = {0.0, 0.0, 0.0, h};
        const int nr = roots2(jc[2], jc[1], jc[0], h, pts + 1);
        pts[nr + 1] = h;
        double aprev = a0;
        for (int m = 0; m <= nr; ++m) {
          const double an = m == nr ? a1 : poly(ac, 4, pts[m + 1]);
          amax = std::max(amax, std::abs(an));
          if (!one_sign) {
            if ((aprev < 0.0) != (an < 0.0) && aprev != 0.0 && an != 0.0)
              vmax = std::max(vmax, std::abs(poly(vc, 5, cubic_root(ac, pts[m], pts[m + 1], aprev))));
            else if (an == 0.0)
              vmax = std::max(vmax, std::abs(poly(vc, 5, pts[m + 1])));
          }
          aprev = an;
        }
      }
      if (jerk) {
        double jm = std::max(std::abs(jc[0]), std::abs(poly(jc, 3, h)));
        if (jc[2] != 0.0) {
          const double t = -jc[1] / (2.0 * jc[2]);
          if (t > 0.0 && t < h) jm = std::max(jm, std::abs(poly(jc, 3, t)));
        }
        out.j[j] = std::max(out.j[j], jm);
      }
    }
  }
}

}  // namespace rvc::traj::detail
