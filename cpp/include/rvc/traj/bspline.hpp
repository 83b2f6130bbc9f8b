// B-splines of any degree (B&M chapter 8): interpolation and least-squares approximation,
// returned as the piecewise polynomials of their knot spans.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "rvc/traj/cubic_spline.hpp"

namespace rvc::traj {

/// Derivative conditions at one end of an interpolating B-spline: (order >= 1, value per
/// axis) pairs.
using BSplineEnd = std::vector<std::pair<int, Eigen::VectorXd>>;

/// The knot vector scipy's make_interp_spline uses without end conditions ("not-a-knot"):
/// degree + 1 copies of each end, and inside the data sites without those next to the ends
/// (odd degree) or the midpoints between sites without the first and last degree/2 (even).
Eigen::VectorXd not_a_knot_knots(Times t, int degree);

/// degree copies of each end around the data sites: the knots of an interpolating spline
/// with degree - 1 end conditions.
Eigen::VectorXd end_condition_knots(Times t, int degree);

/// Clamped (degree + 1 copies of each end) knots on [t0, t1] with n_ctrl - degree - 1
/// interior knots evenly spaced: the knots of a spline with n_ctrl control points.
Eigen::VectorXd uniform_knots(double t0, double t1, int n_ctrl, int degree);

/// The interpolating B-spline of `degree` (1..7) through (t_i, q_i), q of shape (n, dof),
/// on `knots` (n + number of end conditions + degree + 1 of them, non-decreasing, no knot
/// more than degree + 1 times), with the end conditions `left` at t_0 and `right` at t_n.
/// The control points solve the banded collocation system (B&M 8.4): without end conditions
/// by Gaussian elimination without pivoting (the matrix is totally positive), with them by
/// partial pivoting. The result is the polynomial of every non-empty knot span on
/// [knots[degree], knots[n_ctrl]], so it evaluates as fast as any Trajectory.
///
/// Throws rvc::InvalidInput for non-finite or non-increasing t, a degree outside 1..7,
/// fewer points than the degree needs, knots of the wrong count, decreasing, too often
/// repeated, not covering t or spanning beyond the time range +-PiecewisePolynomial::kMaxTime,
/// a condition order outside 1..degree, a singular system (the knots violate the
/// Schoenberg-Whitney conditions), or pieces that overflow double precision, naming the value.
PiecewisePolynomial bspline(Times t, Points q, int degree, Times knots, const BSplineEnd& left = {},
                            const BSplineEnd& right = {});

/// The least-squares B-spline of `degree` on `knots` through the data (t_i, q_i) with
/// weights w_i (empty: all 1), minimising
///   sum_i w_i |q_i - s(t_i)|^2 + smoothing * integral |s^(m)(t)|^2 dt,  m = (degree + 1) / 2
/// over the knots' span (B&M 8.6), by the banded normal equations. t need only be
/// non-decreasing. When the weighted points do not determine every control point
/// (Schoenberg-Whitney) rvc::InvalidInput says so, naming an empty knot span if there is one.
PiecewisePolynomial bspline_fit(Times t, Points q, int degree, Times knots, Times weights, double smoothing);

}  // namespace rvc::traj
