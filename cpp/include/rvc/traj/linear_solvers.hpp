// Banded linear solvers used by the splines: O(n) and allocation-light.
#pragma once

#include <cstddef>
#include <vector>

namespace rvc::traj {

/// Solves the tridiagonal system  sub[i] x[i-1] + diag[i] x[i] + sup[i] x[i+1] = rhs[i]
/// (sub[0] and sup[n-1] are ignored) for `nrhs` right-hand sides at once, by the Thomas
/// algorithm (forward elimination, backward substitution, B&M section 4.4.1).
/// `rhs` is row-major (n, nrhs) and is overwritten by the solution; `diag` is used as
/// workspace and overwritten. With one right-hand side (n >= 3) the elimination runs from
/// both ends at once and meets in the middle row (twice as fast: two independent chains of
/// divisions), so its pivots are not the one-sided ones. No pivoting: meant for diagonally
/// dominant systems (every spline system is), on which both orders are stable. Throws
/// rvc::InvalidInput on a zero pivot.
void thomas(const double* sub, double* diag, const double* sup, double* rhs, std::size_t n, std::size_t nrhs = 1);

/// Solves the cyclic tridiagonal system of `thomas` with the corner entries
/// A[0][n-1] = sub[0] and A[n-1][0] = sup[n-1], by Sherman-Morrison on top of two Thomas
/// solves (still O(n)). Requires n >= 3. Inputs are not modified.
void cyclic_thomas(const double* sub, const double* diag, const double* sup, double* rhs, std::size_t n,
                   std::size_t nrhs = 1);

/// A general band matrix with kl sub- and ku super-diagonals, solved by LU with partial
/// pivoting (the LINPACK dgbfa/dgbsl scheme): O(n kl (kl + ku)).
class BandMatrix {
 public:
  BandMatrix(std::size_t n, int kl, int ku);
  /// Entry (i, j), |i - j| within the band.
  double& operator()(std::size_t i, std::size_t j);
  /// Factorises in place and solves for `nrhs` right-hand sides (rhs row-major (n, nrhs),
  /// overwritten by the solution). Throws rvc::InvalidInput when the matrix is singular.
  void solve(double* rhs, std::size_t nrhs = 1);
  std::size_t size() const { return n_; }

 private:
  std::size_t n_;
  int kl_, ku_, ld_;        // ld_ = 2 kl + ku + 1 stored diagonals (room for fill-in)
  std::vector<double> ab_;  // row i holds columns i - kl .. i + ku + kl
};

}  // namespace rvc::traj
