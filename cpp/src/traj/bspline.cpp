// B-spline interpolation and least squares (B&M chapter 8), converted to piecewise
// polynomials: the checks, the knot vectors, the systems with derivative conditions (banded,
// partial pivoting) and the least-squares normal equations. Basis derivatives by the
// Cox-de Boor recursion (Piegl and Tiller, The NURBS Book, A2.3); interpolation at the points
// alone and the conversion to pieces are in bspline_collocation.cpp.
#include "rvc/traj/bspline.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "../clones.hpp"
#include "../parallel.hpp"
#include "bspline_basis.hpp"
#include "rvc/error.hpp"

namespace rvc::traj {
namespace bspline_detail {

namespace {
constexpr std::size_t kKeepScratch = std::size_t{1} << 22;  // 32 MiB of doubles
thread_local std::vector<double> scratch_buffers[4];
}  // namespace

std::vector<double>& scratch(int which, std::size_t size, bool zero) {
  auto& b = scratch_buffers[which];
  if (zero)
    b.assign(size, 0.0);
  else
    b.resize(size);
  return b;
}

ScratchRelease::~ScratchRelease() {
  for (auto& b : scratch_buffers)
    if (b.capacity() > kKeepScratch) std::vector<double>().swap(b);
}

namespace {

// Rows m = 1..k of the reciprocal widths for j in [begin, end): one division per entry, with
// no branch, so that the loop vectorises.
RVC_CLONES void inverse_widths(const double* U, std::size_t n, int k, std::size_t begin, std::size_t end, double* w) {
  for (int m = 1; m <= k; ++m) {
    double* row = w + (m - 1) * n;
    const std::size_t stop = std::min(end, n - std::min<std::size_t>(n, m));
    for (std::size_t j = begin; j < stop; ++j) {
      const double d = U[j + m] - U[j], r = 1.0 / d;
      row[j] = d > 0.0 ? r : 0.0;
    }
    for (std::size_t j = std::max(begin, stop); j < end; ++j) row[j] = 0.0;
  }
}

}  // namespace

InverseWidths::InverseWidths(const double* U, std::size_t n_knots, int k) : n_(n_knots) {
  double* w = scratch(0, std::size_t(k) * n_, false).data();
  rvc::detail::for_parts(rvc::detail::parts_for(n_, kParallelRows), n_, 8,
                         [&](int, std::size_t begin, std::size_t end) { inverse_widths(U, n_, k, begin, end, w); });
  w_ = w;
}

}  // namespace bspline_detail

namespace {

using namespace bspline_detail;
using Ders = std::array<std::array<double, kMaxDegree + 1>, kMaxDegree + 1>;

// ders[d][r]: derivative d of the basis function s - k + r at x, d = 0..n_ders (A2.3).
void basis_ders(const double* U, const InverseWidths& W, int s, double x, int k, int n_ders, Ders& ders) {
  // ndu: basis functions (upper triangle) and knot differences (lower), whose reciprocals
  // (inv) serve every derivative.
  double ndu[kMaxDegree + 1][kMaxDegree + 1], inv[kMaxDegree + 1][kMaxDegree + 1], left[kMaxDegree + 1],
      right[kMaxDegree + 1], a[2][kMaxDegree + 1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= k; ++j) {
    left[j] = x - U[s + 1 - j];
    right[j] = U[s + j] - x;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // U[s + r + 1] - U[s + r + 1 - j]
      inv[j][r] = W(j, s + r + 1 - j);
      const double temp = ndu[r][j - 1] * inv[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= k; ++j) ders[0][j] = ndu[j][k];
  for (int r = 0; r <= k && n_ders > 0; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int d = 1; d <= n_ders; ++d) {
      double v = 0.0;
      const int rk = r - d, pk = k - d;
      if (r >= d) {
        a[s2][0] = a[s1][0] * inv[pk + 1][rk];
        v = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk, j2 = r - 1 <= pk ? d - 1 : k - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) * inv[pk + 1][rk + j];
        v += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][d] = -a[s1][d - 1] * inv[pk + 1][r];
        v += a[s2][d] * ndu[r][pk];
      }
      ders[d][r] = v;
      std::swap(s1, s2);
    }
  }
  double f = k;
  for (int d = 1; d <= n_ders; ++d) {
    for (int j = 0; j <= k; ++j) ders[d][j] *= f;
    f *= k - d;
  }
}

// A banded matrix with room for the fill-in of partial pivoting (LAPACK's dgbtrf layout in
// rows): row r holds columns r - kl .. r + kl + ku.
class Band {
 public:
  Band(int n, int kl, int ku) : n_(n), kl_(kl), ku_(ku), w_(2 * kl + ku + 1), a_(scratch(1, std::size_t(n) * w_)) {}
  double& at(int r, int c) { return a_[std::size_t(r) * w_ + (c - r + kl_)]; }

  // Solves A X = B in place (B: n x m, row-major); false for a (numerically) singular A.
  // Every row (with its right-hand side) is first scaled to a largest entry of 1, so the
  // singularity test, a pivot below `relative` times 1, does not depend on the units of the
  // rows (derivative conditions of order d scale as 1/h^d).
  bool solve(double* b, int m, double relative) {
    auto row = [&](int r) { return a_.data() + std::size_t(r) * w_ + kl_ - r; };  // row(r)[c] = A(r, c)
    for (int r = 0; r < n_; ++r) {
      double* rr = row(r);
      double big = 0.0;
      for (int c = std::max(0, r - kl_); c <= std::min(n_ - 1, r + ku_); ++c) big = std::max(big, std::abs(rr[c]));
      if (!(big > 0.0)) return false;
      const double inv = 1.0 / big;
      for (int c = std::max(0, r - kl_); c <= std::min(n_ - 1, r + ku_); ++c) rr[c] *= inv;
      for (int i = 0; i < m; ++i) b[r * m + i] *= inv;
    }
    const double tiny = relative;
    for (int j = 0; j < n_; ++j) {
      const int last = std::min(n_ - 1, j + kl_), right = std::min(n_ - 1, j + kl_ + ku_);
      int p = j;
      for (int r = j + 1; r <= last; ++r)
        if (std::abs(row(r)[j]) > std::abs(row(p)[j])) p = r;
      if (!(std::abs(row(p)[j]) > tiny)) return false;
      double* rj = row(j);
      if (p != j) {
        double* rp = row(p);
        for (int c = j; c <= right; ++c) std::swap(rj[c], rp[c]);
        for (int i = 0; i < m; ++i) std::swap(b[j * m + i], b[p * m + i]);
      }
      const double inv = 1.0 / rj[j];
      for (int r = j + 1; r <= last; ++r) {
        double* rr = row(r);
        const double f = rr[j] * inv;
        if (f == 0.0) continue;
        for (int c = j; c <= right; ++c) rr[c] -= f * rj[c];
        for (int i = 0; i < m; ++i) b[r * m + i] -= f * b[j * m + i];
      }
    }
    for (int j = n_ - 1; j >= 0; --j) {
      const int right = std::min(n_ - 1, j + kl_ + ku_);
      const double* rj = row(j);
      for (int i = 0; i < m; ++i) {
        double v = b[j * m + i];
        for (int c = j + 1; c <= right; ++c) v -= rj[c] * b[c * m + i];
        b[j * m + i] = v / rj[j];
      }
    }
    return true;
  }

 private:
  int n_, kl_, ku_, w_;
  std::vector<double>& a_;
};

InvalidInput singular_interpolation() {
  return InvalidInput(
      "the interpolation system is singular: the knots do not fit the points (each control point's support must "
      "hold a point or an end condition: Schoenberg-Whitney)");
}

void check_degree(int k) {
  if (k < 1 || k > kMaxDegree) throw InvalidInput(str("degree=", k, " is outside 1..", kMaxDegree));
}

void check_data(Times t, Points q, bool strict) {
  if (q.rows() != t.size()) throw InvalidInput(str("q has ", q.rows(), " rows but t has ", t.size(), " entries"));
  if (q.cols() < 1) throw InvalidInput("q has no axes");
  // One branch-free pass; the offending entry is searched for only when something is wrong.
  const Eigen::Index n = t.size();
  bool ok = n == 0 || t[0] - t[0] == 0.0;
  for (Eigen::Index i = 1; i < n; ++i) ok &= (strict ? t[i] > t[i - 1] : t[i] >= t[i - 1]) & (t[i] - t[i] == 0.0);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index a = 0; a < q.cols(); ++a) ok &= q(i, a) - q(i, a) == 0.0;
  if (ok) return;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(t[i])) throw InvalidInput(str("t[", i, "]=", t[i], " is not finite"));
    if (i > 0 && (strict ? !(t[i] > t[i - 1]) : t[i] < t[i - 1]))
      throw InvalidInput(str("t[", i, "]=", t[i], strict ? " is not after" : " is before", " t[", i - 1, "]=", t[i - 1],
                             strict ? ": times must increase strictly" : ": times must not decrease"));
    for (Eigen::Index a = 0; a < q.cols(); ++a)
      if (!std::isfinite(q(i, a))) throw InvalidInput(str("q[", i, ", ", a, "]=", q(i, a), " is not finite"));
  }
}

// Knots: finite, non-decreasing, no knot more than k + 1 times, n_ctrl + k + 1 of them.
void check_knots(Times U, int k, int n_ctrl) {
  if (U.size() != n_ctrl + k + 1)
    throw InvalidInput(
        str("knots has ", U.size(), " entries; ", n_ctrl, " control points of degree ", k, " need ", n_ctrl + k + 1));
  // Non-decreasing with no k + 2 equal in a row: every knot above the one k + 1 before it.
  bool ok = U[0] - U[0] == 0.0;
  for (Eigen::Index i = 1; i < U.size(); ++i) ok &= (U[i] >= U[i - 1]) & (U[i] - U[i] == 0.0);
  for (Eigen::Index i = k + 1; i < U.size(); ++i) ok &= U[i] > U[i - k - 1];
  if (!ok) {
    int run = 1;
    for (Eigen::Index i = 0; i < U.size(); ++i) {
      if (!std::isfinite(U[i])) throw InvalidInput(str("knots[", i, "]=", U[i], " is not finite"));
      if (i == 0) continue;
      if (U[i] < U[i - 1])
        throw InvalidInput(
            str("knots[", i, "]=", U[i], " is below knots[", i - 1, "]=", U[i - 1], ": knots must not decrease"));
      run = U[i] == U[i - 1] ? run + 1 : 1;
      if (run > k + 1)
        throw InvalidInput(
            str("knot ", U[i], " appears ", run, " times: at most degree + 1 = ", k + 1, " are allowed"));
    }
  }
  if (!(U[k] < U[n_ctrl])) throw InvalidInput(str("the knots span no interval: knots[", k, "] == knots[", n_ctrl, "]"));
  const double tmax = PiecewisePolynomial::kMaxTime;
  for (const int i : {k, n_ctrl})
    if (!(std::abs(U[i]) <= tmax))
      throw InvalidInput(str("knots[", i, "]=", U[i], " is beyond the time range +-", tmax, " s of a trajectory"));
}

}  // namespace

Eigen::VectorXd not_a_knot_knots(Times t, int k) {
  check_degree(k);
  const Eigen::Index n = t.size();
  if (n < k + 1) throw InvalidInput(str("degree ", k, " needs at least ", k + 1, " points, got ", n));
  // Odd degree: t[(k + 1) / 2 .. n - (k + 1) / 2 - 1]; even: the midpoints from t[k / 2].
  const Eigen::Index h = (k + 1) / 2, inner = n - k - 1;
  Eigen::VectorXd U(n + k + 1);
  U.head(k + 1).setConstant(t[0]);
  if (k % 2 == 1)
    U.segment(k + 1, inner) = t.segment(h, inner);
  else
    U.segment(k + 1, inner) = 0.5 * (t.segment(k / 2, inner) + t.segment(k / 2 + 1, inner));
  U.tail(k + 1).setConstant(t[n - 1]);
  return U;
}

Eigen::VectorXd end_condition_knots(Times t, int k) {
  check_degree(k);
  if (t.size() < 2) throw InvalidInput(str("at least 2 points are needed, got ", t.size()));
  Eigen::VectorXd U(t.size() + 2 * k);
  U.head(k).setConstant(t[0]);
  U.segment(k, t.size()) = t;
  U.tail(k).setConstant(t[t.size() - 1]);
  return U;
}

Eigen::VectorXd uniform_knots(double t0, double t1, int n_ctrl, int k) {
  check_degree(k);
  if (n_ctrl < k + 1) throw InvalidInput(str("n_ctrl=", n_ctrl, " is below degree + 1 = ", k + 1));
  if (!(std::isfinite(t0) && std::isfinite(t1) && t1 > t0))
    throw InvalidInput(str("the interval [", t0, ", ", t1, "] is not a finite, non-empty interval"));
  Eigen::VectorXd U(n_ctrl + k + 1);
  const int inner = n_ctrl - k - 1;
  for (int i = 0; i <= k; ++i) U[i] = t0, U[n_ctrl + i] = t1;
  for (int i = 1; i <= inner; ++i) U[k + i] = t0 + (t1 - t0) * i / (inner + 1);
  return U;
}

PiecewisePolynomial bspline(Times t, Points q, int k, Times U, const BSplineEnd& left, const BSplineEnd& right) {
  const ScratchRelease release_scratch;  // declared first: released after every use
  check_degree(k);
  check_data(t, q, true);
  const int n = static_cast<int>(t.size()), dof = static_cast<int>(q.cols());
  const int nl = static_cast<int>(left.size()), nr = static_cast<int>(right.size());
  if (n + nl + nr < k + 1)
    throw InvalidInput(str("degree ", k, " needs at least ", k + 1, " points and end conditions, got ", n + nl + nr));
  const int N = n + nl + nr;
  check_knots(U, k, N);
  const InverseWidths W(U.data(), U.size(), k);
  if (t[0] < U[k] || t[n - 1] > U[N])
    throw InvalidInput(str("the points span [", t[0], ", ", t[n - 1], "] beyond the knots' [", U[k], ", ", U[N], "]"));
  for (const auto* end : {&left, &right})
    for (const auto& [order, value] : *end) {
      if (order < 1 || order > k) throw InvalidInput(str("an end condition of order ", order, " is outside 1..", k));
      if (value.size() != dof)
        throw InvalidInput(str("an end condition has ", value.size(), " values but q has ", dof, " axes"));
      for (Eigen::Index a = 0; a < dof; ++a)
        if (!std::isfinite(value[a])) throw InvalidInput(str("an end condition value ", value[a], " is not finite"));
    }
  if (nl == 0 && nr == 0) {
    double* P = scratch(3, std::size_t(N) * dof, false).data();  // every entry written
    if (!collocation_solve(U.data(), W, k, t, q, P)) throw singular_interpolation();
    return to_pieces(U.data(), W, k, N, dof, P);
  }
  Rows B(N, dof);
  // Rows: the left conditions, the points, the right conditions; row r has its k + 1
  // entries from column c0(r).
  std::vector<int> spans(N);
  int kl = 0, ku = 0;
  int span = k;
  for (int r = 0; r < N; ++r) {
    const double x = r < nl ? t[0] : r >= nl + n ? t[n - 1] : t[r - nl];
    spans[r] = span = next_span(U.data(), N, k, x, span);
    const int c0 = spans[r] - k;
    kl = std::max(kl, r - c0);
    ku = std::max(ku, c0 + k - r);
  }
  // Schoenberg-Whitney puts each row's span within k of its own column, so a wider band
  // means a singular system: refused before the band is allocated.
  if (kl > k || ku > k) throw singular_interpolation();
  Band A(N, kl, ku);
  auto assemble = [&](int, std::size_t begin, std::size_t end) {
    Ders D;
    for (int r = static_cast<int>(begin); r < static_cast<int>(end); ++r) {
      int order = 0;
      double x;
      if (r < nl) {
        order = left[r].first, x = t[0], B.row(r) = left[r].second.transpose();
      } else if (r >= nl + n) {
        order = right[r - nl - n].first, x = t[n - 1], B.row(r) = right[r - nl - n].second.transpose();
      } else {
        x = t[r - nl], B.row(r) = q.row(r - nl);
      }
      basis_ders(U.data(), W, spans[r], x, k, order, D);
      for (int j = 0; j <= k; ++j) A.at(r, spans[r] - k + j) = D[order][j];
    }
  };
  rvc::detail::for_parts(rvc::detail::parts_for(N, kParallelRows), N, 1, assemble);
  if (!A.solve(B.data(), dof, kSingularPivot)) throw singular_interpolation();
  return to_pieces(U.data(), W, k, N, dof, B.data());
}

PiecewisePolynomial bspline_fit(Times t, Points q, int k, Times U, Times w, double smoothing) {
  const ScratchRelease release_scratch;  // declared first: released after every use
  check_degree(k);
  check_data(t, q, false);
  const int n = static_cast<int>(t.size()), dof = static_cast<int>(q.cols());
  if (!(std::isfinite(smoothing) && smoothing >= 0.0))
    throw InvalidInput(str("smoothing=", smoothing, " must be finite and >= 0"));
  if (w.size() != 0 && w.size() != n) throw InvalidInput(str("weights has ", w.size(), " entries but t has ", n));
  for (Eigen::Index i = 0; i < w.size(); ++i)
    if (!(std::isfinite(w[i]) && w[i] >= 0.0)) throw InvalidInput(str("weights[", i, "]=", w[i], " must be >= 0"));
  const int N = static_cast<int>(U.size()) - k - 1;
  if (N < k + 1) throw InvalidInput(str("knots has ", U.size(), " entries: degree ", k, " needs at least ", 2 * k + 2));
  check_knots(U, k, N);
  const InverseWidths W(U.data(), U.size(), k);
  if (n < 1 || t[0] < U[k] || t[n - 1] > U[N])
    throw InvalidInput(str("the points span [", n ? t[0] : 0.0, ", ", n ? t[n - 1] : 0.0, "] beyond the knots' [", U[k],
                           ", ", U[N], "]"));
  Band A(N, k, k);
  Rows B = Rows::Zero(N, dof);
  Ders D;
  int s = k;
  for (int i = 0; i < n; ++i) {
    s = next_span(U.data(), N, k, t[i], s);
    basis_ders(U.data(), W, s, t[i], k, 0, D);
    const double wi = w.size() ? w[i] : 1.0;
    for (int a = 0; a <= k; ++a) {
      for (int b = 0; b <= k; ++b) A.at(s - k + a, s - k + b) += wi * D[0][a] * D[0][b];
      B.row(s - k + a) += wi * D[0][a] * q.row(i);
    }
  }
  if (smoothing > 0.0) {
    // integral of B_a^(m) B_b^(m): Gauss-Legendre with k - m + 1 points per span is exact
    // for the degree 2 (k - m) products.
    const int m = (k + 1) / 2, g = k - m + 1;
    static const double nodes[5][5] = {
        {0.0},
        {-0.5773502691896257, 0.5773502691896257},
        {-0.7745966692414834, 0.0, 0.7745966692414834},
        {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526},
        {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640}};
    static const double weights[5][5] = {
        {2.0},
        {1.0, 1.0},
        {0.5555555555555556, 0.8888888888888888, 0.5555555555555556},
        {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538},
        {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891}};
    for (int s = k; s < N; ++s) {
      const double h = U[s + 1] - U[s];
      if (!(h > 0.0)) continue;
      for (int p = 0; p < g; ++p) {
        const double x = U[s] + 0.5 * h * (1.0 + nodes[g - 1][p]), wq = 0.5 * h * weights[g - 1][p];
        basis_ders(U.data(), W, s, x, k, m, D);
        for (int a = 0; a <= k; ++a)
          for (int b = 0; b <= k; ++b) A.at(s - k + a, s - k + b) += smoothing * wq * D[m][a] * D[m][b];
      }
    }
  }
  // The normal equations square the condition number: only a pivot at rounding level of the
  // scaled rows marks a singular system.
  if (!A.solve(B.data(), dof, 4 * std::numeric_limits<double>::epsilon())) {
    std::string hint;
    for (int s2 = k; s2 < N && smoothing == 0.0; ++s2) {
      const bool has = [&] {
        for (int i = 0; i < n; ++i)
          if (t[i] >= U[s2] && t[i] <= U[s2 + 1] && (w.size() == 0 || w[i] > 0.0)) return true;
        return false;
      }();
      if (U[s2] < U[s2 + 1] && !has) {
        hint = str(" (the knot span [", U[s2], ", ", U[s2 + 1], "] holds no weighted point)");
        break;
      }
    }
    throw InvalidInput(
        str("the least-squares system is singular: the weighted points do not determine every "
            "control point (Schoenberg-Whitney)",
            hint, smoothing == 0.0 ? "; add points, remove knots or smooth" : "; add points"));
  }
  return to_pieces(U.data(), W, k, N, dof, B.data());
}

}  // namespace rvc::traj
