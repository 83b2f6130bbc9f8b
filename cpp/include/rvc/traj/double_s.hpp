// Double-S (seven-segment, jerk-limited) velocity profiles (B&M section 3.4) and their
// multi-axis, multi-point compositions.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::traj {

/// One double-S profile of one axis, written in the planning frame where the displacement
/// h = sigma (q1 - q0) is >= 0 and velocities are sigma times the real ones (B&M 3.4).
///
/// Three phases: a velocity change from v0 to vp over Ta, a cruise at vp over Tv, a change
/// from vp to v1 over Td. Each change is B&M's jerk-limited transition: jerk +-jmax for Tj,
/// a constant acceleration alim for Ta - 2 Tj (absent when amax is not reached), jerk -+jmax
/// for Tj. alim1 and alim2 carry the sign of their phase (alim2 < 0 when decelerating).
/// Minimum-time profiles have vp >= max(v0, v1); profiles stretched to a longer duration
/// may cruise below an end velocity, and where no cruise velocity between v0 != v1 fits
/// (two velocity changes would not fit in the duration) they hold v0 for Tv0 first, then
/// change once to vp = v1 and hold it.
struct DoubleSProfile {
  double q0 = 0.0, q1 = 0.0, h = 0.0, sigma = 1.0;
  double v0 = 0.0, vp = 0.0, v1 = 0.0;
  double Tv0 = 0.0, Tj1 = 0.0, Ta = 0.0, Tv = 0.0, Tj2 = 0.0, Td = 0.0, T = 0.0;
  double alim1 = 0.0, alim2 = 0.0, jmax = 0.0;
};

/// The limits and end velocities of one axis. With `duration` the profile takes exactly that
/// long: the transitions keep jmax and amax and the cruise velocity is lowered (the profile
/// is re-solved for the duration, not time-scaled, so non-zero end velocities are kept).
struct DoubleSSpec {
  double vmax = 0.0, amax = 0.0, jmax = 0.0;
  double v0 = 0.0, v1 = 0.0;
  std::optional<double> duration;
};

/// Plans one axis from q0 to q1, starting at time 0.
///
/// The minimum-time profile is the fastest of B&M's class (peak velocity vp >= max(v0, v1),
/// zero end accelerations): with these ends it is the time-optimal jerk-limited motion.
/// vp = vmax (with a cruise) or the vp whose two transitions cover h exactly; in closed form
/// where B&M give one (cruise; amax reached on both sides), otherwise the root of the exact
/// displacement equation (a safeguarded Newton iteration to rounding, in place of B&M's
/// approximate reduction of amax).
///
/// Throws rvc::InvalidInput for non-finite values, limits <= 0 or magnitudes beyond 1e15;
/// rvc::Infeasible naming the value and the limit for |v0| or |v1| > vmax, a displacement
/// below the least one that changes the velocity from v0 to v1 (B&M's feasibility condition
/// in section 3.4), a duration shorter than the minimum time, or one too long for the end
/// velocities (the motion cannot slow down enough to cover only h).
DoubleSProfile plan_double_s(double q0, double q1, const DoubleSSpec& spec);

/// The piecewise cubic trajectory (jerk piecewise constant) of consecutive profiles of one
/// axis, starting at t0. Phases only a few ulps long are absorbed by their neighbours; the
/// acceleration and cruise pieces are written from their start state, the deceleration
/// pieces from the end state, so both ends hold to rounding.
PiecewisePolynomial to_trajectory(const std::vector<DoubleSProfile>& segments, double t0);

/// Per-axis request for N axes; vectors have one entry per axis (v0, v1 empty means zero).
/// Without `duration` every axis is planned for minimum time and all finish together: the
/// slowest sets the duration and the others are re-solved for it (plan_double_s with that
/// duration: same jerk and acceleration limits, a lower cruise velocity).
struct DoubleSRequest {
  Eigen::VectorXd vmax, amax, jmax, v0, v1;
  std::optional<double> duration;
};

PiecewisePolynomial double_s(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const DoubleSRequest& request,
                             double t0 = 0.0);

/// Through waypoints q (rows), one synchronised double-S segment per pair of waypoints.
/// Waypoint velocities are zero, or with `heuristic` sign(dq_k) vmax where the motion keeps
/// its direction (as multipoint_trapezoidal); v0, vn are imposed at the ends. A heuristic
/// velocity that makes a segment infeasible is halved until it is feasible (down to zero).
PiecewisePolynomial multipoint_double_s(const Eigen::MatrixXd& q, const Eigen::VectorXd& vmax,
                                        const Eigen::VectorXd& amax, const Eigen::VectorXd& jmax,
                                        const Eigen::VectorXd& v0, const Eigen::VectorXd& vn, bool heuristic,
                                        double t0 = 0.0);

}  // namespace rvc::traj
