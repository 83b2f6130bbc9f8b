// Vectorised evaluation of PiecewisePolynomial: the hot path of every trajectory.
//
// Times are processed in chunks. For each chunk the piece index and local time
// tau = t - t_k are found once (a cached index makes sorted input O(1) per time),
// then every requested derivative of every axis is a Horner sweep over the chunk.
// When the whole chunk falls in one piece (the common case) the sweep has constant
// coefficients and a compile-time degree, so it vectorises.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "../clones.hpp"
#include "../parallel.hpp"
#include "rvc/error.hpp"
#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::traj {
namespace {

constexpr int kChunk = 512;
// Output values (samples x dof x derivatives) per thread below which one thread is faster.
constexpr std::size_t kParallelValues = std::size_t{1} << 17;
constexpr int kW = PiecewisePolynomial::kMaxDegree + 1;

// kFactor[k][j] = (j + k)! / j!: the k-th derivative of c_{j+k} tau^{j+k} has
// coefficient c_{j+k} kFactor[k][j] on tau^j.
struct FactorTable {
  double f[PiecewisePolynomial::kMaxDerivative + 1][kW];
  constexpr FactorTable() : f{} {
    for (int k = 0; k <= PiecewisePolynomial::kMaxDerivative; ++k)
      for (int j = 0; j < kW; ++j) {
        double r = 1.0;
        for (int m = j + 1; m <= j + k; ++m) r *= m;
        f[k][j] = r;
      }
  }
};
constexpr FactorTable kFactor;

// Horner with each time's own piece, all derivatives 0..K in one pass: c points at power 0
// of piece 0 (of one axis), pieces are `stride` apart; ys[k] (null: skipped) receives
// sum_j c[idx_i stride + j + k] (j + k)!/j! tau_i^j. Independent across i, so the
// out-of-order core overlaps the chains.
template <int D, int K>
inline __attribute__((always_inline)) void horner_idx_all(const double* __restrict c, int stride,
                                                          const int* __restrict idx, const double* __restrict tau,
                                                          double* const* ys, int n) {
  for (int i = 0; i < n; ++i) {
    const double* ci = c + static_cast<std::ptrdiff_t>(idx[i]) * stride;
    double cc[D + 1];
    for (int j = 0; j <= D; ++j) cc[j] = ci[j];
    const double x = tau[i];
    for (int k = 0; k <= K; ++k) {
      if (!ys[k]) continue;
      double acc = 0.0;
      for (int j = D; j >= k; --j) acc = acc * x + cc[j] * kFactor.f[k][j - k];
      ys[k][i] = acc;
    }
  }
}

template <int D>
inline __attribute__((always_inline)) void horner_idx_k(int K, const double* c, int stride, const int* idx,
                                                        const double* tau, double* const* ys, int n) {
  switch (K) {
    case 0:
      horner_idx_all<D, 0>(c, stride, idx, tau, ys, n);
      break;
    case 1:
      horner_idx_all<D, 1>(c, stride, idx, tau, ys, n);
      break;
    case 2:
      horner_idx_all<D, 2>(c, stride, idx, tau, ys, n);
      break;
    case 3:
      horner_idx_all<D, 3>(c, stride, idx, tau, ys, n);
      break;
    default:
      horner_idx_all<D, 4>(c, stride, idx, tau, ys, n);
      break;
  }
}

inline __attribute__((always_inline)) void horner_indexed_all(int d, int K, const double* c, int stride, const int* idx,
                                                              const double* tau, double* const* ys, int n) {
  switch (d) {
    case 0:
      horner_idx_k<0>(K, c, stride, idx, tau, ys, n);
      break;
    case 1:
      horner_idx_k<1>(K, c, stride, idx, tau, ys, n);
      break;
    case 2:
      horner_idx_k<2>(K, c, stride, idx, tau, ys, n);
      break;
    case 3:
      horner_idx_k<3>(K, c, stride, idx, tau, ys, n);
      break;
    case 4:
      horner_idx_k<4>(K, c, stride, idx, tau, ys, n);
      break;
    case 5:
      horner_idx_k<5>(K, c, stride, idx, tau, ys, n);
      break;
    case 6:
      horner_idx_k<6>(K, c, stride, idx, tau, ys, n);
      break;
    default:
      horner_idx_k<7>(K, c, stride, idx, tau, ys, n);
      break;
  }
}

template <int D>
inline __attribute__((always_inline)) void horner(const double* __restrict c, const double* __restrict tau,
                                                  double* __restrict y, int n) {
  for (int i = 0; i < n; ++i) {
    double acc = c[D];
    for (int j = D - 1; j >= 0; --j) acc = acc * tau[i] + c[j];
    y[i] = acc;
  }
}

inline __attribute__((always_inline)) void horner_dispatch(int d, const double* c, const double* tau, double* y,
                                                           int n) {
  switch (d) {
    case 0:
      horner<0>(c, tau, y, n);
      break;
    case 1:
      horner<1>(c, tau, y, n);
      break;
    case 2:
      horner<2>(c, tau, y, n);
      break;
    case 3:
      horner<3>(c, tau, y, n);
      break;
    case 4:
      horner<4>(c, tau, y, n);
      break;
    case 5:
      horner<5>(c, tau, y, n);
      break;
    case 6:
      horner<6>(c, tau, y, n);
      break;
    default:
      horner<7>(c, tau, y, n);
      break;
  }
}

struct Chunk {
  int idx[kChunk];
  double tau[kChunk];
  double live[kChunk];  // 1 inside [t0, t1], 0 outside (derivatives vanish there)
  bool uniform;         // every time of the chunk is in piece idx[0]
  bool outside;         // some time of the chunk is outside [t0, t1]
};

// Fast path: when the first and the last time of the chunk lie in the same piece and every
// time lies in it too (sorted input, or any input on a single-piece trajectory), the chunk
// is uniform and tau = t - t_k is one vectorised subtraction. NaN fails the range test and
// goes to the general path.
RVC_CLONES bool locate_uniform(const double* b, int k, const double* __restrict t, int n, Chunk& ch) {
  const double lo = b[k], hi = b[k + 1];
  int inside = 0;
  for (int i = 0; i < n; ++i) inside += (t[i] >= lo) & (t[i] <= hi);
  if (inside != n) return false;
  for (int i = 0; i < n; ++i) ch.tau[i] = t[i] - lo;
  ch.idx[0] = k;  // uniform: the other entries are not read
  ch.uniform = true;
  ch.outside = false;
  return true;
}

inline __attribute__((always_inline)) int find_piece(const double* b, int pieces, double ti, int cache) {
  if (b[cache] <= ti && (ti < b[cache + 1] || cache == pieces - 1)) return cache;
  if (cache + 1 < pieces && b[cache + 1] <= ti && (ti < b[cache + 2] || cache + 1 == pieces - 1)) return cache + 1;
  return std::min(static_cast<int>(std::upper_bound(b, b + pieces, ti) - b) - 1, pieces - 1);
}

// Finds piece index and local time for n <= kChunk times; `cache` carries the last
// piece between chunks so that sorted times cost O(1) each. Returns the index of the
// first non-finite time, or -1. (No throw here: exceptions do not cross ifunc clones.)
RVC_CLONES int locate(const std::vector<double>& breaks, const double* t, int n, int& cache, Chunk& ch) {
  const int pieces = static_cast<int>(breaks.size()) - 1;
  const double* b = breaks.data();
  const double t0 = b[0], t1 = b[pieces];
  if (t[0] >= t0 && t[0] <= t1 && t[n - 1] >= t0 && t[n - 1] <= t1) {
    const int k = find_piece(b, pieces, t[0], cache);
    if (find_piece(b, pieces, t[n - 1], k) == k && locate_uniform(b, k, t, n, ch)) {
      cache = k;
      return -1;
    }
  }
  // Sorted and inside (NaN fails the comparisons): one merge pass with the breaks.
  if (t[0] >= t0) {
    int sorted = 0;
    for (int i = 1; i < n; ++i) sorted += (t[i] >= t[i - 1]) & (t[i] <= t1);
    if (sorted == n - 1 && t[0] <= t1) {
      // Piece by piece: scan the run of times below the piece's end, then fill.
      int k = find_piece(b, pieces, t[0], cache);
      for (int i = 0; i < n;) {
        const double hi = k < pieces - 1 ? b[k + 1] : std::numeric_limits<double>::infinity();
        int j = i;
        while (j < n && t[j] < hi) ++j;
        if (j == i) {  // t[i] is beyond this piece: jump to its own
          k = static_cast<int>(std::upper_bound(b + k + 1, b + pieces, t[i]) - b) - 1;
          continue;
        }
        for (int m = i; m < j; ++m) {
          ch.idx[m] = k;
          ch.tau[m] = t[m] - b[k];
        }
        i = j;
      }
      ch.uniform = ch.idx[n - 1] == ch.idx[0];
      ch.outside = false;
      cache = ch.idx[n - 1];
      return -1;
    }
  }
  ch.uniform = true;
  ch.outside = false;
  for (int i = 0; i < n; ++i) {
    const double ti = t[i];
    if (!std::isfinite(ti)) return i;
    int k;
    double live = 1.0, tau;
    if (ti < t0) {
      k = 0, tau = 0.0, live = 0.0;
    } else if (ti > t1) {
      k = pieces - 1, tau = t1 - b[k], live = 0.0;
    } else {
      k = find_piece(b, pieces, ti, cache);
      tau = ti - b[k];
    }
    cache = k;
    ch.idx[i] = k;
    ch.tau[i] = tau;
    ch.live[i] = live;
    ch.uniform &= (k == ch.idx[0]);
    ch.outside |= (live == 0.0);
  }
  return -1;
}

// Copies n doubles with non-temporal stores (no read of the destination's cache lines), for
// outputs too large to stay in cache.
inline void stream_copy(double* __restrict dst, const double* __restrict src, int n) {
  int i = 0;
#if defined(__SSE2__)
  for (; i < n && (reinterpret_cast<std::uintptr_t>(dst + i) & 15) != 0; ++i) dst[i] = src[i];
  for (; i + 2 <= n; i += 2) _mm_stream_pd(dst + i, _mm_loadu_pd(src + i));
#endif
  for (; i < n; ++i) dst[i] = src[i];
}

// Orders this thread's non-temporal stores before what follows (the join, the caller's reads).
inline void stream_fence() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

RVC_CLONES void sweep(const PiecewisePolynomial& pp, const Chunk& ch, int n, int max_derivative, double* const* out,
                      std::size_t start, bool stream) {
  const int dof = pp.dof(), degree = pp.degree(), width = degree + 1;
  const double* coeffs = pp.coefficients().data();
  alignas(64) double buf[PiecewisePolynomial::kMaxDerivative + 1][kChunk];
  for (int a = 0; a < dof; ++a) {
    double* ys[PiecewisePolynomial::kMaxDerivative + 1] = {};
    for (int k = 0; k <= max_derivative; ++k)
      if (out[k]) ys[k] = dof == 1 && !stream ? out[k] + start : buf[k];
    if (ch.uniform) {
      for (int k = 0; k <= max_derivative; ++k) {
        if (!ys[k]) continue;
        const int dk = degree - k;
        if (dk < 0) {
          std::memset(ys[k], 0, sizeof(double) * n);
          continue;
        }
        const double* c = coeffs + (static_cast<std::size_t>(ch.idx[0]) * dof + a) * width;
        double dc[kW];
        for (int j = 0; j <= dk; ++j) dc[j] = c[j + k] * kFactor.f[k][j];
        horner_dispatch(dk, dc, ch.tau, ys[k], n);
      }
    } else {
      // Every time in its own piece: one pass loads each time's coefficients once and
      // writes all requested derivatives.
      horner_indexed_all(degree, max_derivative, coeffs + a * width, dof * width, ch.idx, ch.tau, ys, n);
    }
    for (int k = 0; k <= max_derivative; ++k) {
      double* y = ys[k];
      if (!y) continue;
      if (k > 0 && ch.outside)
        for (int i = 0; i < n; ++i) y[i] *= ch.live[i];
      if (dof == 1 && stream) {
        stream_copy(out[k] + start, y, n);
      } else if (dof > 1) {
        double* o = out[k] + start * dof + a;
        for (int i = 0; i < n; ++i) o[static_cast<std::size_t>(i) * dof] = y[i];
      }
    }
  }
}

}  // namespace

void PiecewisePolynomial::evaluate(const double* t, std::size_t n, int max_derivative, double* const* out,
                                   bool stream) const {
  if (max_derivative < 0 || max_derivative > kMaxDerivative)
    throw InvalidInput(str("max_derivative=", max_derivative, " must be in [0, ", kMaxDerivative, "]"));
  auto run = [&](int, std::size_t begin, std::size_t end) {
    Chunk ch;
    int cache = 0;
    for (std::size_t start = begin; start < end; start += kChunk) {
      const int m = static_cast<int>(std::min<std::size_t>(kChunk, end - start));
      const int bad = locate(breaks_, t + start, m, cache, ch);
      if (bad >= 0) throw InvalidInput(str("t[", start + bad, "]=", t[start + bad], " is not finite"));
      sweep(*this, ch, m, max_derivative, out, start, stream);
    }
    if (stream) stream_fence();
  };
  // Each part costs a thread start (about 30 us); a part of kParallelValues output values
  // takes several times that on one core.
  const std::size_t values = n * static_cast<std::size_t>(dof_) * (max_derivative + 1);
  const int parts = values >= 2 * kParallelValues ? detail::parts_for(values, kParallelValues) : 1;
  detail::for_parts(parts, n, kChunk, run);
}

}  // namespace rvc::traj
