// Thomas algorithm, its cyclic variant, and a band LU with partial pivoting.
#include "rvc/traj/linear_solvers.hpp"

#include <algorithm>
#include <cmath>

#include "rvc/error.hpp"

namespace rvc::traj {

namespace {

// One right-hand side, eliminated from both ends at once (the "twisted" factorisation):
// rows 0..p-1 lose their sub-diagonal entry top-down while rows n-1..p+1 lose their
// super-diagonal entry bottom-up, row p then has x_p alone, and the substitutions run
// outwards from p. The two latency chains of divisions are independent, so the core
// overlaps them: about twice the speed of one sweep, with the pivots of Thomas's
// algorithm on each side (as stable on diagonally dominant systems).
void thomas_twisted(const double* __restrict sub, double* __restrict diag, const double* __restrict sup,
                    double* __restrict rhs, std::size_t n) {
  const std::size_t p = n / 2;  // 1 <= p <= n - 2 for n >= 3
  bool zero = diag[0] == 0.0 || diag[n - 1] == 0.0;
  double fi = 1.0 / diag[0], bi = 1.0 / diag[n - 1];
  double fr = rhs[0], br = rhs[n - 1];
  diag[0] = fi;
  diag[n - 1] = bi;
  // One elimination step from the top (row f) and from the bottom (row b); the previous
  // pivot and right-hand side travel in registers (the loops are latency chains).
  auto down = [&](std::size_t f) {
    const double m = sub[f] * fi, d = diag[f] - m * sup[f - 1];
    zero |= d == 0.0;
    fi = 1.0 / d;
    diag[f] = fi;
    fr = rhs[f] - m * fr;
    rhs[f] = fr;
  };
  auto up = [&](std::size_t b) {
    const double m = sup[b] * bi, d = diag[b] - m * sub[b + 1];
    zero |= d == 0.0;
    bi = 1.0 / d;
    diag[b] = bi;
    br = rhs[b] - m * br;
    rhs[b] = br;
  };
  const std::size_t steps = std::min(p - 1, n - 2 - p);
  std::size_t f = 1, b = n - 2;
  for (std::size_t s = 0; s < steps; ++s, ++f, --b) down(f), up(b);  // the two chains interleaved
  for (; f < p; ++f) down(f);                                        // the longer side's last row (n even)
  for (; b > p; --b) up(b);
  // Row p: sub_p x_{p-1} + diag_p x_p + sup_p x_{p+1}, with x_{p-1} = (r'_{p-1} - sup_{p-1} x_p) / d'_{p-1}
  // and x_{p+1} = (r'_{p+1} - sub_{p+1} x_p) / d'_{p+1}.
  const double mf = sub[p] * diag[p - 1], mb = sup[p] * diag[p + 1];
  const double dp = diag[p] - mf * sup[p - 1] - mb * sub[p + 1];
  zero |= dp == 0.0;
  if (zero) throw InvalidInput("tridiagonal system: zero pivot");
  const double xp = (rhs[p] - mf * rhs[p - 1] - mb * rhs[p + 1]) / dp;
  rhs[p] = xp;
  double xf = xp, xb = xp;
  auto above = [&](std::size_t u) { rhs[u] = xf = (rhs[u] - sup[u] * xf) * diag[u]; };
  auto below = [&](std::size_t d) { rhs[d] = xb = (rhs[d] - sub[d] * xb) * diag[d]; };
  std::size_t u = p - 1, d = p + 1;
  for (std::size_t s = 0; s < steps + 1; ++s, --u, ++d) above(u), below(d);
  for (; u + 1 > 0 && u < p; --u) above(u);  // the row left above after the paired steps (n even)
  for (; d < n; ++d) below(d);
}

}  // namespace

void thomas(const double* __restrict sub, double* __restrict diag, const double* __restrict sup, double* __restrict rhs,
            std::size_t n, std::size_t nrhs) {
  if (n == 0) return;
  if (nrhs == 1 && n >= 3) {
    thomas_twisted(sub, diag, sup, rhs, n);
    return;
  }
  // Forward elimination: row k loses its sub-diagonal entry; diag keeps the reciprocal
  // pivots for the backward pass (one division per row).
  bool zero = diag[0] == 0.0;
  double inv = 1.0 / diag[0];
  diag[0] = inv;
  for (std::size_t k = 1; k < n; ++k) {
    const double m = sub[k] * inv, d = diag[k] - m * sup[k - 1];
    zero |= d == 0.0;
    inv = 1.0 / d;
    diag[k] = inv;
    double* r = rhs + k * nrhs;
    const double* rp = r - nrhs;
    for (std::size_t c = 0; c < nrhs; ++c) r[c] -= m * rp[c];
  }
  if (zero) throw InvalidInput("tridiagonal system: zero pivot");
  // Backward substitution, k from n-1 down to 0.
  for (std::size_t c = 0; c < nrhs; ++c) rhs[(n - 1) * nrhs + c] *= diag[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) {
    double* r = rhs + k * nrhs;
    const double* rn = r + nrhs;
    for (std::size_t c = 0; c < nrhs; ++c) r[c] = (r[c] - sup[k] * rn[c]) * diag[k];
  }
}

void cyclic_thomas(const double* sub, const double* diag, const double* sup, double* rhs, std::size_t n,
                   std::size_t nrhs) {
  if (n < 3) throw InvalidInput(str("cyclic tridiagonal system needs n >= 3, got ", n));
  // A = B + u v^T with u = (gamma, 0, ..., 0, sup[n-1]), v = (1, 0, ..., 0, sub[0]/gamma):
  // B differs from A only in its first and last diagonal entries.
  const double alpha = sup[n - 1], beta = sub[0];  // A[n-1][0], A[0][n-1]
  const double gamma = -diag[0] == 0.0 ? 1.0 : -diag[0];
  std::vector<double> d(diag, diag + n), d2;
  d[0] -= gamma;
  d[n - 1] -= alpha * beta / gamma;
  d2 = d;
  thomas(sub, d.data(), sup, rhs, n, nrhs);  // y = B^-1 rhs
  std::vector<double> z(n, 0.0);
  z[0] = gamma;
  z[n - 1] = alpha;
  thomas(sub, d2.data(), sup, z.data(), n, 1);  // z = B^-1 u
  const double denom = 1.0 + z[0] + beta / gamma * z[n - 1];
  if (denom == 0.0) throw InvalidInput("cyclic tridiagonal system is singular");
  for (std::size_t c = 0; c < nrhs; ++c) {
    const double f = (rhs[c] + beta / gamma * rhs[(n - 1) * nrhs + c]) / denom;
    for (std::size_t k = 0; k < n; ++k) rhs[k * nrhs + c] -= f * z[k];
  }
}

BandMatrix::BandMatrix(std::size_t n, int kl, int ku)
    : n_(n), kl_(kl), ku_(ku), ld_(2 * kl + ku + 1), ab_(n * (2 * kl + ku + 1), 0.0) {}

double& BandMatrix::operator()(std::size_t i, std::size_t j) {
  // Row i stores columns i - kl .. i + ku + kl at offsets 0 .. ld - 1.
  return ab_[i * ld_ + (j + kl_ - i)];
}

void BandMatrix::solve(double* rhs, std::size_t nrhs) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(n_), kl = kl_, ld = ld_;
  auto at = [&](std::ptrdiff_t i, std::ptrdiff_t j) -> double& { return ab_[i * ld + (j + kl - i)]; };
  // Elimination with row interchanges; after a swap the upper band reaches ku + kl.
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const std::ptrdiff_t last = std::min(n - 1, k + kl);
    std::ptrdiff_t p = k;
    for (std::ptrdiff_t i = k + 1; i <= last; ++i)
      if (std::abs(at(i, k)) > std::abs(at(p, k))) p = i;
    if (at(p, k) == 0.0) throw InvalidInput(str("banded system is singular at row ", k));
    const std::ptrdiff_t right = std::min(n - 1, k + kl_ + ku_);
    if (p != k) {
      for (std::ptrdiff_t j = k; j <= right; ++j) std::swap(at(k, j), at(p, j));
      for (std::size_t c = 0; c < nrhs; ++c) std::swap(rhs[k * nrhs + c], rhs[p * nrhs + c]);
    }
    const double inv = 1.0 / at(k, k);
    for (std::ptrdiff_t i = k + 1; i <= last; ++i) {
      const double m = at(i, k) * inv;
      if (m == 0.0) continue;
      at(i, k) = 0.0;
      for (std::ptrdiff_t j = k + 1; j <= right; ++j) at(i, j) -= m * at(k, j);
      for (std::size_t c = 0; c < nrhs; ++c) rhs[i * nrhs + c] -= m * rhs[k * nrhs + c];
    }
  }
  for (std::ptrdiff_t k = n - 1; k >= 0; --k) {
    const std::ptrdiff_t right = std::min(n - 1, k + kl_ + ku_);
    for (std::size_t c = 0; c < nrhs; ++c) {
      double s = rhs[k * nrhs + c];
      for (std::ptrdiff_t j = k + 1; j <= right; ++j) s -= at(k, j) * rhs[j * nrhs + c];
      rhs[k * nrhs + c] = s / at(k, k);
    }
  }
}

}  // namespace rvc::traj
