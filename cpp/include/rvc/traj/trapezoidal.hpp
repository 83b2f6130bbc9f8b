// Trapezoidal velocity profiles (B&M sections 3.2 and 3.4) and their multi-axis,
// multi-point compositions.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::traj {

/// One trapezoidal (or triangular) velocity profile, written in the planning frame where
/// the displacement h = sigma (q1 - q0) is >= 0 (B&M section 3.4): velocities v0, vc, v1
/// are sigma times the real ones. Phases: [0, ta] with acceleration a_acc, cruise at vc,
/// [T - td, T] with acceleration a_dec.
struct TrapezoidProfile {
  double q0 = 0.0, q1 = 0.0, h = 0.0, sigma = 1.0;
  double v0 = 0.0, vc = 0.0, v1 = 0.0;
  double ta = 0.0, td = 0.0, T = 0.0;
  double a_acc = 0.0, a_dec = 0.0;
};

/// The keyword sets of a trapezoidal request. Exactly one of the combinations
/// (duration, tc), (duration, amax), (duration, vmax), (amax, vmax) must be set.
struct TrapezoidSpec {
  std::optional<double> duration, tc, amax, vmax;
  double v0 = 0.0, v1 = 0.0;
};

/// The largest magnitude of any input of a profile planner, trapezoidal or double-S
/// (positions, velocities, limits, times): within it no intermediate product overflows.
constexpr double kMaxMagnitude = 1e15;

/// Plans one axis from q0 to q1, starting at time 0. Throws rvc::InvalidInput for a bad
/// keyword combination or value (non-finite, beyond kMaxMagnitude, or a profile that
/// overflows), rvc::Infeasible (naming the condition and the limiting value) when no
/// profile of this kind exists.
TrapezoidProfile plan_trapezoid(double q0, double q1, const TrapezoidSpec& spec);

/// Planning-frame solvers, one per constraint case; h >= 0.
namespace profile {
TrapezoidProfile duration_tc(double h, double T, double tc, double v0, double v1);
/// Given the duration and the acceleration magnitude a. Accepts any v0, v1: the phases
/// accelerate or decelerate towards the cruise velocity as needed (B&M's profile when
/// vc >= max(v0, v1)).
TrapezoidProfile duration_amax(double h, double T, double a, double v0, double v1);
TrapezoidProfile duration_vmax(double h, double T, double vc, double v0, double v1);
/// The minimum-time profile under |v| <= vmax, |a| <= amax (B&M section 3.2.7).
TrapezoidProfile amax_vmax(double h, double amax, double vmax, double v0, double v1);
}  // namespace profile

/// The trajectory of consecutive profiles of one axis, starting at t0. Acceleration and
/// cruise phases are written from their start state, deceleration phases from their end
/// state (q1, v1), so that both ends hold to rounding at the trajectory's own break times.
/// Phases only a few ulps long are absorbed by their neighbours; one that would change the
/// velocity by more than rounding (an acceleration the time grid cannot resolve) throws
/// rvc::InvalidInput naming the acceleration and the largest one resolved.
PiecewisePolynomial to_trajectory(const std::vector<TrapezoidProfile>& segments, double t0);

/// Per-axis request for N axes. Vectors have one entry per axis; amax/vmax/duration/tc
/// follow TrapezoidSpec's combinations. With (amax, vmax) the axes are synchronised: all
/// take the duration of the slowest, the others are re-planned with (duration, amax).
struct TrapezoidalRequest {
  std::optional<double> duration, tc;
  std::optional<Eigen::VectorXd> amax, vmax;
  Eigen::VectorXd v0, v1;  // empty means zero
};

PiecewisePolynomial trapezoidal(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const TrapezoidalRequest& request,
                                double t0 = 0.0);

/// Through waypoints q (rows) segment by segment under per-axis amax, vmax. Waypoint
/// velocities are zero, or with `heuristic` sign(dq_k) vmax where the motion keeps its
/// direction (report section 1.2); v0, vn are imposed at the ends. Segments are
/// synchronised across axes; where a heuristic velocity makes a synchronised segment
/// infeasible it is halved until feasible (down to zero).
PiecewisePolynomial multipoint_trapezoidal(const Eigen::MatrixXd& q, const Eigen::VectorXd& amax,
                                           const Eigen::VectorXd& vmax, const Eigen::VectorXd& v0,
                                           const Eigen::VectorXd& vn, bool heuristic, double t0 = 0.0);

}  // namespace rvc::traj
