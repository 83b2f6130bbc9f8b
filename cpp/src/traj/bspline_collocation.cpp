// Interpolation at the points alone by elimination without pivoting, and the conversion of a
// B-spline to the polynomials of its knot spans, for a degree fixed at compile time. The
// collocation rows and the conversion work on blocks of consecutive spans with the span index
// innermost, so that their loops vectorise (built for AVX-512, AVX2 and baseline x86-64:
// RVC_CLONES), on every core; the elimination is serial.
#include <cmath>
#include <limits>

#include "../clones.hpp"
#include "../parallel.hpp"
#include "bspline_basis.hpp"
#include "rvc/error.hpp"

namespace rvc::traj::bspline_detail {
namespace {

// Rows r in [begin, end) of the collocation matrix, with the right-hand sides: rows[r * (K +
// 2)] is s_r - r (s_r the span of t[r]), then the K + 1 basis values at t[r] (columns s_r - K
// .. s_r); P row r is q row r. Runs of rows whose span is a fixed distance from the row are
// one block. Returns false if some s_r - r is outside 0..K (Schoenberg-Whitney fails).
template <int K>
RVC_CLONES bool form_rows(const double* U, const InverseWidths& W, int n, const double* t, const double* q,
                          Eigen::Index q_stride, int dof, int begin, int end, double* rows, double* P) {
  constexpr int kRow = K + 2;
  bool inside = true;
  double N[K + 1][K + 1][kBlock];
  int spans[kBlock];
  int s = find_span(U, n, K, t[begin]);
  for (int r0 = begin; r0 < end;) {
    const int limit = std::min(kBlock, end - r0);
    int count = 0;
    for (; count < limit; ++count) {
      const int next = next_span(U, n, K, t[r0 + count], s);
      if (count > 0 && next - (r0 + count) != spans[0] - r0) break;
      spans[count] = s = next;
    }
    const int offset = spans[0] - r0;
    inside &= offset >= 0 && offset <= K;
    basis_block<K>(U, W, spans[0], t + r0, count, N);
    for (int j = 0; j < count; ++j) {
      double* row = rows + std::size_t(r0 + j) * kRow;
      row[0] = offset;
      RVC_UNROLL for (int i = 0; i <= K; ++i) row[1 + i] = N[K][i][j];
      for (int a = 0; a < dof; ++a) P[std::size_t(r0 + j) * dof + a] = q[(r0 + j) * q_stride + a];
    }
    r0 += count;
  }
  return inside;
}

// Gaussian elimination without pivoting of the formed rows (see solve) and back substitution,
// in place on P (n x m). U (unit diagonal) keeps its K superdiagonals in u. Row r - 1 of U, and
// with one axis (kOne) its right-hand side, stay in registers: each row waits on that one
// alone; the older rows are read back from memory, and columns left of a row's first entry
// are skipped.
template <int K, bool kOne>
bool eliminate(const double* rows, int n, int m, double* P, double* u) {
  constexpr int kRow = K + 2;
  double prev[K] = {};  // U's superdiagonal of row r - 1
  double prev_b = 0.0;  // kOne: the reduced right-hand side of row r - 1
  for (int r = 0; r < n; ++r) {
    const double* row = rows + std::size_t(r) * kRow;
    double w[2 * K + 1];                           // row r at columns r - K .. r + K
    const int offset = static_cast<int>(row[0]);   // its first entry is in column r - K + offset
    RVC_UNROLL for (int i = 0; i <= 2 * K; ++i) {  // constant indices: w stays in registers
      const int j = i - offset;
      w[i] = j >= 0 && j <= K ? row[1 + std::clamp(j, 0, K)] : 0.0;
    }
    double* pr = P + std::size_t(r) * m;
    double b = kOne ? pr[0] : 0.0;
    // Eliminate column r - K + i with row r - K + i (which exists where i >= offset: s_r >= K).
    RVC_UNROLL for (int i = 0; i < K; ++i) {
      if (i < offset) continue;
      const double l = w[i];
      const double* ui = i == K - 1 ? prev : u + std::ptrdiff_t(r - K + i) * K;
      RVC_UNROLL for (int j = 1; j <= K; ++j) w[i + j] -= l * ui[j - 1];
      const double* pi = pr - std::ptrdiff_t(K - i) * m;
      if constexpr (kOne) {
        b -= l * (i == K - 1 ? prev_b : pi[0]);
      } else {
        for (int a = 0; a < m; ++a) pr[a] -= l * pi[a];
      }
    }
    if (!(std::abs(w[K]) > kSingularPivot)) return false;
    const double inv = 1.0 / w[K];
    RVC_UNROLL for (int j = 0; j < K; ++j) u[std::size_t(r) * K + j] = prev[j] = w[K + 1 + j] * inv;
    if constexpr (kOne) {
      pr[0] = prev_b = b * inv;
    } else {
      for (int a = 0; a < m; ++a) pr[a] *= inv;
    }
  }
  if constexpr (kOne) {
    double x[K] = {};  // x[j - 1]: the solution at row r + j (beyond the last row: zero)
    for (int r = n - 1; r >= 0; --r) {
      const double* ur = u + std::size_t(r) * K;
      double v = P[r];
      RVC_UNROLL for (int j = K; j >= 1; --j) v -= ur[j - 1] * x[j - 1];  // the row solved last comes last
      RVC_UNROLL for (int j = K - 1; j >= 1; --j) x[j] = x[j - 1];
      P[r] = x[0] = v;
    }
  } else {
    for (int r = n - 1; r >= 0; --r) {
      double* pr = P + std::size_t(r) * m;
      const double* ur = u + std::size_t(r) * K;
      for (int j = std::min(K, n - 1 - r); j >= 1; --j) {
        const double* pj = pr + std::ptrdiff_t(j) * m;
        for (int a = 0; a < m; ++a) pr[a] -= ur[j - 1] * pj[a];
      }
    }
  }
  return true;
}

// Row r of the collocation matrix holds the K + 1 basis values at t[r] from column s_r - K.
// The matrix is totally positive (Karlin; de Boor 1976), so Gaussian elimination without
// pivoting is stable (de Boor and Pinkus 1977) and keeps the band: U has a unit diagonal and
// K superdiagonals. Schoenberg-Whitney puts every s_r in r .. r + K; outside that the system
// is singular. A row of basis values sums to 1, so a pivot at or below kSingularPivot marks a singular
// system too. The rows are formed in parallel.
template <int K>
bool solve(const double* U, const InverseWidths& W, Times t, Points q, double* P) {
  const int n = static_cast<int>(t.size()), m = static_cast<int>(q.cols());
  constexpr int kRow = K + 2;
  double* rows = scratch(2, std::size_t(n) * kRow, false).data();  // every entry written
  const int parts = rvc::detail::parts_for(n, kParallelRows);
  std::vector<char> inside(parts, 0);
  rvc::detail::for_parts(parts, n, 1, [&](int part, std::size_t begin, std::size_t end) {
    inside[part] = form_rows<K>(U, W, n, t.data(), q.data(), q.outerStride(), m, int(begin), int(end), rows, P);
  });
  for (const char in : inside)
    if (!in) return false;
  double* u = scratch(1, std::size_t(n) * K, false).data();  // row r written before it is read
  return m == 1 ? eliminate<K, true>(rows, n, 1, P, u) : eliminate<K, false>(rows, n, m, P, u);
}

// Pieces [begin, end) of the spline with control points P: piece p on span span(p) (strictly
// increasing). On span s the derivatives at its left knot are those of the derivative splines
//   f^(d)(U[s]) = sum_i N_{s-K+d+i, K-d}(U[s]) P^(d)_{s-K+i},  i = 0..K-d,
//   P^(d)_g = (K - d + 1) (P^(d-1)_{g+1} - P^(d-1)_g) / (U[g+K+1] - U[g+d])
// (Piegl and Tiller, eq. 3.8), with the basis values of every degree from one triangle. Runs
// of consecutive spans are one block, whose derivative control points are differenced once
// over the block's window. Returns 0, or NaN if a piece's derivatives up to snap can overflow
// (PiecewisePolynomial's own bound).
template <int K, class Span>
RVC_CLONES double convert(const double* U, const InverseWidths& W, Span span, int begin, int end, const double* P,
                          int dof, double* breaks, double* coeffs) {
  double inv_fact[K + 1] = {1.0};
  for (int j = 1; j <= K; ++j) inv_fact[j] = inv_fact[j - 1] / j;
  double dmax = 1.0;  // degree^kMaxDerivative bounds the derivative factors
  for (int j = 0; j < PiecewisePolynomial::kMaxDerivative; ++j) dmax *= K;
  double N[K + 1][K + 1][kBlock], x[kBlock], M[kBlock], coef[K + 1][kBlock];
  double G[K + 1][kBlock + K];  // G[d][e] = P^(d)_{s0 - K + e}
  double bad = 0.0;
  for (int p0 = begin; p0 < end;) {
    const int s0 = span(p0), limit = std::min(kBlock, end - p0);
    int count = 1;
    while (count < limit && span(p0 + count) == s0 + count) ++count;
    for (int j = 0; j < count; ++j) {
      x[j] = breaks[p0 + j] = U[s0 + j];
      M[j] = std::max(1.0, U[s0 + j + 1] - U[s0 + j]);
    }
    basis_block<K, true>(U, W, s0, x, count, N);
    for (int a = 0; a < dof; ++a) {
      const double* pa = P + std::ptrdiff_t(s0 - K) * dof + a;
      for (int e = 0; e < count + K; ++e) G[0][e] = pa[std::ptrdiff_t(e) * dof];
      RVC_UNROLL for (int d = 1; d <= K; ++d) {
        const double* inv = W.row(K - d + 1) + s0 - K + d;  // 1 / (U[g + K + 1] - U[g + d])
        for (int e = 0; e < count + K - d; ++e) G[d][e] = (K - d + 1) * ((G[d - 1][e + 1] - G[d - 1][e]) * inv[e]);
      }
      // At the knot N_{s, K-d} = 0: the sum stops one short, except for d = K (N_{s,0} = 1).
      RVC_UNROLL for (int d = 0; d < K; ++d) for (int j = 0; j < count; ++j) {
        double v = 0.0;
        RVC_UNROLL for (int i = 0; i < K - d; ++i) v += N[K - d][i][j] * G[d][j + i];
        coef[d][j] = v * inv_fact[d];
      }
      for (int j = 0; j < count; ++j) coef[K][j] = G[K][j] * inv_fact[K];
      for (int j = 0; j < count; ++j) {
        double bound = 0.0;
        RVC_UNROLL for (int d = K; d >= 0; --d) bound = bound * M[j] + std::abs(coef[d][j]);
        bad += bound * dmax * 0.0;  // NaN for an infinite bound
        double* out = coeffs + (std::size_t(p0 + j) * dof + a) * (K + 1);
        RVC_UNROLL for (int d = 0; d <= K; ++d) out[d] = coef[d][j];
      }
    }
    p0 += count;
  }
  return bad;
}

template <int K>
PiecewisePolynomial pieces_of(const double* U, const InverseWidths& W, int n_ctrl, int dof, const double* P) {
  // The non-empty spans, each the piece that starts at U[s]; when none is empty (no
  // repeated inner knot), piece p is span K + p and no list is needed.
  bool all = true;
  for (int s = K; s < n_ctrl; ++s) all &= U[s] < U[s + 1];
  std::vector<int> spans;
  if (!all)
    for (int s = K; s < n_ctrl; ++s)
      if (U[s] < U[s + 1]) spans.push_back(s);
  const int pieces = all ? n_ctrl - K : static_cast<int>(spans.size());
  std::vector<double> breaks(std::size_t(pieces) + 1), coeffs(std::size_t(pieces) * dof * (K + 1));
  const int parts = rvc::detail::parts_for(pieces, kParallelRows);
  std::vector<double> bad(parts, 0.0);
  rvc::detail::for_parts(parts, pieces, 1, [&](int part, std::size_t begin, std::size_t end) {
    bad[part] =
        all ? convert<K>(
                  U, W, [](int p) { return K + p; }, int(begin), int(end), P, dof, breaks.data(), coeffs.data())
            : convert<K>(
                  U, W, [&](int p) { return spans[p]; }, int(begin), int(end), P, dof, breaks.data(), coeffs.data());
  });
  for (const double b : bad)
    if (b != 0.0)
      throw InvalidInput(
          "the B-spline overflows double precision: the points are too large or too close together for its degree");
  breaks[pieces] = U[n_ctrl];
  return PiecewisePolynomial::unchecked(std::move(breaks), dof, K, std::move(coeffs));
}

}  // namespace

bool collocation_solve(const double* U, const InverseWidths& W, int k, Times t, Points q, double* P) {
  return with_degree(k, [&](auto K) { return solve<K()>(U, W, t, q, P); });
}

PiecewisePolynomial to_pieces(const double* U, const InverseWidths& W, int k, int n_ctrl, int dof, const double* P) {
  return with_degree(k, [&](auto K) { return pieces_of<K()>(U, W, n_ctrl, dof, P); });
}

}  // namespace rvc::traj::bspline_detail
