// Shared pieces of time_optimal(): the path read as polynomials, the grid, the TOPP-RA
// passes, the quintic Hermite output, its exact extrema and the moving-average filter.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::traj::detail {

/// Relative excess over a limit accepted in the result, and how many times the limits are
/// lowered (by a little more than the excess found) before giving up.
constexpr double kTolerance = 1e-9;
constexpr int kCorrections = 8;

/// Positions, derivatives and accurate differences of a path q(s), read from its coefficients.
class PathReader {
 public:
  explicit PathReader(const PiecewisePolynomial& path);
  int dof() const { return dof_; }
  /// The piece holding s as evaluate() picks it (a break belongs to the piece it starts,
  /// the end to the last piece); `hint` is a guess, updated.
  int piece(double s, int& hint) const;
  /// Derivatives 0..k (k <= 3) at s into out[r * dof + j].
  void eval(double s, int k, double* out, int& hint) const;
  /// q(s + ds) - q(s) for ds >= 0, each piece's part as ds times a sum of positive powers
  /// (no cancellation between the two positions); ds is taken as given, not as the
  /// rounded difference of s + ds and s.
  void diff(double s, double ds, double* out, int& hint) const;
  int degree() const { return width_ - 1; }
  /// The Taylor coefficients q^(m)(s) / m!, m = 0..degree(), into out[m * dof + j], of the
  /// piece holding s; false when s + ds lies beyond that piece (they hold up to s + ds).
  bool taylor(double s, double ds, double* out, int& hint) const;

 private:
  const double* b_;
  const double* c_;
  int pieces_, dof_, width_;
};

/// The path on the grid s_0 < ... < s_N: q, q', q'' at each point (row-major (N + 1, dof)),
/// ds_i = s_{i+1} - s_i and dq_i = q(s_{i+1}) - q(s_i) from PathReader::diff.
struct Grid {
  int n = 0, dof = 0;
  std::vector<double> s, ds, q, d1, d2, dq;
};

/// The grid timing: x_i = sd_i^2 and t_i at the N + 1 points, u_i on the N intervals.
struct GridTiming {
  std::vector<double> x, u, t;
};

/// TOPP-RA on the grid under per-joint limits vmax, amax (dof entries). Fills `out`; throws
/// rvc::Infeasible naming s when a controllable set is empty or the timing stalls.
void topp_ra(const Grid& g, const double* vmax, const double* amax, GridTiming& out);

/// Degree-5 pieces, coefficients row-major [piece][axis][power], breaks from 0.
struct Quintics {
  int dof = 0;
  std::vector<double> breaks, coeffs;
};

/// Coefficients of the quintic on [0, h] with p0, v0, a0 at 0 and, at h, the residuals of
/// the quadratic Taylor part: r0 = p1 - p0 - v0 h - a0 h^2 / 2, r1 = v1 - v0 - a0 h,
/// r2 = a1 - a0 (for callers that compute them without cancellation).
inline void hermite5_residuals(double h, double p0, double v0, double a0, double r0, double r1, double r2, double* c) {
  // X = c3 h^3, Y = c4 h^4, Z = c5 h^5 solve X + Y + Z = r0, 3X + 4Y + 5Z = r1 h,
  // 6X + 12Y + 20Z = r2 h^2.
  r1 *= h, r2 *= h * h;
  const double X = 10.0 * r0 - 4.0 * r1 + 0.5 * r2;
  const double Y = -15.0 * r0 + 7.0 * r1 - r2;
  const double Z = 6.0 * r0 - 3.0 * r1 + 0.5 * r2;
  const double ih = 1.0 / h, ih3 = ih * ih * ih;
  c[0] = p0, c[1] = v0, c[2] = 0.5 * a0;
  c[3] = X * ih3, c[4] = Y * ih3 * ih, c[5] = Z * ih3 * ih * ih;
}

/// The same from values p0, v0, a0 at 0 and, at h, position p0 + dp (dp passed rather than
/// p1, so that its accuracy is kept), v1, a1.
inline void hermite5(double h, double p0, double v0, double a0, double dp, double v1, double a1, double* c) {
  hermite5_residuals(h, p0, v0, a0, dp - h * (v0 + 0.5 * a0 * h), v1 - v0 - a0 * h, a1 - a0, c);
}

/// One quintic per grid interval from the grid timing (its own u at both ends).
void grid_quintics(const Grid& g, const GridTiming& tm, Quintics& out);

/// The largest |qd_j|, |qdd_j| and (with `jerk`) |qddd_j| over every point of the pieces,
/// found from the roots of the next derivative on each piece.
struct Peaks {
  std::vector<double> v, a, j;
};
void peaks(const Quintics& qs, bool jerk, Peaks& out);

/// The grid timing averaged over a window of width tau in time, as quintics through the
/// path; `profile` (may be null) receives s, sd, s'' at the breaks as TimeOptimalProfile does.
struct FilteredProfile {
  std::vector<double> s, sd, sdd, t;
};
void filtered_quintics(const PathReader& path, const Grid& g, const GridTiming& tm, double tau, Quintics& out,
                       FilteredProfile* profile);

/// The relative excess of peaks over limits per joint (v, a and, with jmax, j), the largest
/// one and where it is.
struct Excess {
  std::vector<double> v, a, j;
  double worst = 0.0;
  const char* name = "vmax";
  int joint = 0;
  void measure(const Peaks& pk, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax, const Eigen::VectorXd* jmax);
  /// Lowers each limit exceeded (lim_j, by e_j) by a little more than its excess.
  static void lower(const std::vector<double>& e, std::vector<double>& lim, int round);
  /// rvc::Infeasible naming the worst excess and its limit.
  [[noreturn]] void give_up(const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
                            const Eigen::VectorXd* jmax) const;
};

/// The jerk-limited timing (see time_optimal()) as quintics and its profile.
void jerk_limited(const PathReader& path, const Grid& g, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
                  const Eigen::VectorXd& jmax, Quintics& out, FilteredProfile& profile);

}  // namespace rvc::traj::detail
