// TOPP-RA on a grid (Pham & Pham 2018): controllable sets by a backward pass, the greedy
// timing by a forward pass. Each step is a two-variable LP in (x_i, u_i) solved exactly.
#include <algorithm>
#include <cmath>
#include <limits>

#include "rvc/error.hpp"
#include "time_optimal_support.hpp"

namespace rvc::traj::detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The constraints of grid interval i in (x, u) = (x_i, u_i), with h2 = 2 ds_i:
//   |al_k u + ga_k x| <= 1   the acceleration limits at s_i, and at s_{i+1} with
//                            x_{i+1} = x + h2 u substituted (collocation), al_k >= 0;
//   0 <= x + h2 u <= k1      x_{i+1} in K_{i+1} = [0, k1];
//   0 <= x <= xonly          the velocity limit at s_i, and the rows with al_k ~ 0 (a joint
//                            at rest in s), which bound x alone.
// For a given x the rows bound u by (1 - ga x) / al from above and (-1 - ga x) / al from
// below; the K_{i+1} rows by (k1 - x) / h2 and -x / h2.
class Interval {
 public:
  explicit Interval(int dof) : al_(2 * dof), ga_(2 * dof), ia_(2 * dof) {}

  void build(const Grid& g, int i, const double* inv_a, double xv, double k_next) {
    const int dof = g.dof;
    h2_ = 2.0 * g.ds[i];
    k1_ = k_next;
    xonly_ = xv;
    m_ = 0;
    const double* a0 = &g.d1[static_cast<std::size_t>(i) * dof];
    const double* b0 = &g.d2[static_cast<std::size_t>(i) * dof];
    const double* a1 = a0 + dof;
    const double* b1 = b0 + dof;
    double big = 0.0;
    for (int j = 0; j < dof; ++j) {
      add(a0[j] * inv_a[j], b0[j] * inv_a[j], big);
      add((a1[j] + h2_ * b1[j]) * inv_a[j], b1[j] * inv_a[j], big);
    }
    // Rows whose u coefficient is negligible against the largest one bound x alone: as
    // lines in u they are nearly vertical, and evaluating them would divide rounding errors
    // by almost nothing. (Rare: a joint at rest in s.)
    const double thr = 1e-13 * big;
    bool tiny = false;
    for (int k = 0; k < m_; ++k) tiny |= al_[k] <= thr;
    if (tiny) {
      int kept = 0;
      for (int k = 0; k < m_; ++k) {
        if (al_[k] <= thr) {
          if (ga_[k] != 0.0) xonly_ = std::min(xonly_, 1.0 / std::abs(ga_[k]));
        } else {
          al_[kept] = al_[k], ga_[kept] = ga_[k];
          ++kept;
        }
      }
      m_ = kept;
    }
    for (int k = 0; k < m_; ++k) ia_[k] = 1.0 / al_[k];
  }

  // The bounds on u at x: lo <= u <= hi.
  void bounds(double x, double& lo, double& hi) const {
    hi = (k1_ - x) / h2_, lo = -x / h2_;
    for (int k = 0; k < m_; ++k) {
      const double g = ga_[k] * x;
      hi = std::min(hi, (1.0 - g) * ia_[k]);
      lo = std::max(lo, (-1.0 - g) * ia_[k]);
    }
  }
  // The rows that set the bounds at x (-1: the K_{i+1} rows), for the infeasible x of a
  // Newton step.
  void active(double x, int& klo, int& khi) const {
    double hi = (k1_ - x) / h2_, lo = -x / h2_;
    klo = khi = -1;
    for (int k = 0; k < m_; ++k) {
      const double g = ga_[k] * x, up = (1.0 - g) * ia_[k], dn = (-1.0 - g) * ia_[k];
      if (up < hi) hi = up, khi = k;
      if (dn > lo) lo = dn, klo = k;
    }
  }

  double h2() const { return h2_; }

  // The largest x of K_i: the projection onto x of the polygon, by Newton's method on the
  // concave g(x) = umax(x) - umin(x) from the right. Each step goes to the x where the two
  // active lines meet (Fourier-Motzkin on that pair: no division by a line's slope); the
  // iterates decrease to the root, which is a vertex, so the steps are finite and few.
  double controllable_max() const {
    double xs = xonly_;
    if (!(xs < kInfinity)) xs = enumerate();
    if (!(xs < kInfinity)) return xs;
    for (int it = 0; it < 4 * m_ + 8; ++it) {
      double lo, hi;
      bounds(xs, lo, hi);
      if (lo <= hi) return xs;
      int klo, khi;
      active(xs, klo, khi);
      double ap, gp, bp, aq, gq, bq;
      upper(khi, ap, gp, bp);
      lower(klo, aq, gq, bq);
      const double d = ap * gq - aq * gp, e = ap * bq - aq * bp;
      if (!(d > 0.0)) return xs;  // lines parallel to rounding: xs is infeasible by rounding only
      const double xn = e / d;
      if (!(xn < xs)) return xs;
      xs = xn;
    }
    return xs;
  }

 private:
  void add(double al, double ga, double& big) {
    const double sg = std::copysign(1.0, al);  // (branch-free: the signs are random)
    al_[m_] = al * sg, ga_[m_] = ga * sg;
    big = std::max(big, al_[m_]);
    ++m_;
  }
  // Row k as a half-plane a u + g x <= b bounding u from above (a > 0) or below (a < 0).
  void upper(int k, double& a, double& g, double& b) const {
    if (k < 0)
      a = h2_, g = 1.0, b = k1_;
    else
      a = al_[k], g = ga_[k], b = 1.0;
  }
  void lower(int k, double& a, double& g, double& b) const {
    if (k < 0)
      a = -h2_, g = -1.0, b = 0.0;
    else
      a = -al_[k], g = -ga_[k], b = 1.0;
  }
  // Every pair of an upper and a lower bound: the projection of the polygon is where each
  // lower line lies below each upper one. Used only when no row bounds x alone (a grid point
  // where the path is at rest in s and has no curvature).
  double enumerate() const {
    double best = xonly_;
    for (int p = -1; p < m_; ++p) {
      double ap, gp, bp;
      upper(p, ap, gp, bp);
      for (int q = -1; q < m_; ++q) {
        double aq, gq, bq;
        lower(q, aq, gq, bq);
        const double d = ap * gq - aq * gp, e = ap * bq - aq * bp;
        if (d > 0.0) best = std::min(best, e / d);
      }
    }
    return best;
  }

  std::vector<double> al_, ga_, ia_;  // ia = 1 / al
  int m_ = 0;
  double h2_ = 0.0, k1_ = 0.0, xonly_ = kInfinity;
};

}  // namespace

void topp_ra(const Grid& g, const double* vmax, const double* amax, GridTiming& out) {
  const int n = g.n, dof = g.dof;
  std::vector<double> inv_a(dof), xv(n + 1), k(n + 1);
  for (int j = 0; j < dof; ++j) inv_a[j] = 1.0 / amax[j];
  // Velocity limit at each point: x <= min_j (vmax_j / |q'_j|)^2.
  for (int i = 0; i <= n; ++i) {
    double w = 0.0;
    const double* d1 = &g.d1[static_cast<std::size_t>(i) * dof];
    for (int j = 0; j < dof; ++j) w = std::max(w, std::abs(d1[j]) / vmax[j]);
    xv[i] = w > 0.0 ? 1.0 / (w * w) : kInfinity;
  }
  Interval iv(dof);
  // Backward: K_N = [0, 0] (rest at the end); K_i = [0, k_i]. x = 0 with u = 0 is always
  // admissible, so the lower end stays 0 and only the upper end is computed.
  k[n] = 0.0;
  for (int i = n - 1; i >= 0; --i) {
    iv.build(g, i, inv_a.data(), xv[i], k[i + 1]);
    k[i] = iv.controllable_max();
    if (!(k[i] >= 0.0))
      throw Infeasible(str("no path velocity is admissible at s=", g.s[i],
                           " under the velocity and acceleration limits (the controllable set is empty)"));
  }
  // Forward: from rest, the largest u_i that keeps x_{i+1} in K_{i+1}.
  out.x.assign(n + 1, 0.0);
  out.u.assign(n, 0.0);
  out.t.assign(n + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    iv.build(g, i, inv_a.data(), xv[i], k[i + 1]);
    double lo, hi;
    const double x = out.x[i];
    iv.bounds(x, lo, hi);
    const double u = hi < lo ? lo : hi;  // an empty range only by rounding
    const double xn = std::clamp(x + iv.h2() * u, 0.0, k[i + 1]);
    out.x[i + 1] = xn;
    out.u[i] = (xn - x) / iv.h2();
  }
  // Times: constant u on an interval makes sd linear in t, so dt = 2 ds / (sd_i + sd_{i+1}).
  double sd0 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double sd1 = std::sqrt(out.x[i + 1]);
    const double den = sd0 + sd1;
    if (!(den > 0.0))
      throw Infeasible(str("the path velocity is zero at both s=", g.s[i], " and s=", g.s[i + 1],
                           ": the velocity and acceleration limits admit no motion there"));
    out.t[i + 1] = out.t[i] + 2.0 * g.ds[i] / den;
    sd0 = sd1;
  }
}

}  // namespace rvc::traj::detail
