// PiecewisePolynomial: the joint-space currency of rvc. Every 1-D/N-D planner builds one.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace rvc::traj {

/// A piecewise polynomial trajectory q(t) in R^dof on breaks t_0 < t_1 < ... < t_n.
///
/// Piece k covers [t_k, t_{k+1}] and holds, for each axis, the coefficients
/// c_0 .. c_degree of q(t) = sum_j c_j (t - t_k)^j (ascending powers). Storage is
/// row-major [piece][axis][power] with degree + 1 entries per (piece, axis).
///
/// Outside [t_0, t_n] the trajectory holds its end position with zero derivatives.
/// A trajectory of zero duration (one piece with t_0 == t_1) is allowed: it is a
/// constant position (a zero move planned for minimum time is one).
///
/// Breaks lie within +-kMaxTime: beyond it the powers of (t - t_k) of a degree-7 piece leave
/// double precision (their coefficients underflow), so longer times are refused.
class PiecewisePolynomial {
 public:
  /// The largest |t| of a break, in seconds (about 32 million years).
  static constexpr double kMaxTime = 1e15;
  static constexpr int kMaxDegree = 7;
  /// Highest derivative evaluate() accepts in one call (snap).
  static constexpr int kMaxDerivative = 4;

  /// Validates and adopts the data; throws rvc::InvalidInput naming the bad value.
  PiecewisePolynomial(std::vector<double> breaks, int dof, int degree, std::vector<double> coefficients);

  /// Adopts data without the O(n) validation, for planners that guarantee it themselves:
  /// breaks finite and strictly increasing, sizes consistent, coefficients finite and not
  /// overflowing on their pieces.
  static PiecewisePolynomial unchecked(std::vector<double> breaks, int dof, int degree,
                                       std::vector<double> coefficients);

  int dof() const { return dof_; }
  int degree() const { return degree_; }
  int pieces() const { return static_cast<int>(breaks_.size()) - 1; }
  double t0() const { return breaks_.front(); }
  double t1() const { return breaks_.back(); }
  double duration() const { return t1() - t0(); }
  const std::vector<double>& breaks() const { return breaks_; }
  const std::vector<double>& coefficients() const { return coeffs_; }
  double coefficient(int piece, int axis, int power) const {
    return coeffs_[(static_cast<std::size_t>(piece) * dof_ + axis) * (degree_ + 1) + power];
  }

  /// Evaluates derivatives 0..max_derivative at n times (sorted or not) in one pass.
  /// out[k] receives derivative k as a row-major (n, dof) block; out[k] may be null
  /// to skip that derivative. Throws rvc::InvalidInput on a non-finite time.
  ///
  /// Large evaluations run on several threads (RVC_NUM_THREADS caps them). `stream` writes a
  /// one-dof trajectory's outputs with non-temporal stores, which do not read the outputs'
  /// cache lines first: faster for outputs already mapped and larger than the cache (about
  /// 64 MB and up), slower for small ones or for freshly allocated memory.
  void evaluate(const double* t, std::size_t n, int max_derivative, double* const* out, bool stream = false) const;

  /// Derivative `derivative` (0 = position) at one time.
  Eigen::VectorXd operator()(double t, int derivative = 0) const;

  /// The same trajectory delayed by dt (breaks + dt).
  PiecewisePolynomial shifted(double dt) const;

  /// The same trajectory with its coefficients written for a higher degree.
  PiecewisePolynomial elevated(int degree) const;

  /// Joins trajectories of equal dof end to end: each part is time-shifted so that it
  /// starts where the previous one ends. Positions are not required to match.
  static PiecewisePolynomial concatenate(const std::vector<PiecewisePolynomial>& parts);

  /// Stacks 1..N trajectories on the same interval [t0, t1] into one with the sum of
  /// their dofs. Breaks are merged; pieces are re-expanded about the new breaks.
  static PiecewisePolynomial stack(const std::vector<PiecewisePolynomial>& axes);

 private:
  struct Unchecked {};
  PiecewisePolynomial(Unchecked, std::vector<double> breaks, int dof, int degree, std::vector<double> coefficients);

  std::vector<double> breaks_;
  std::vector<double> coeffs_;
  int dof_;
  int degree_;
};

}  // namespace rvc::traj
