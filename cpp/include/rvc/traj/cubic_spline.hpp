// Multipoint cubic splines (B&M sections 4.4.1-4.4.5, report sections 1.3, 1.4).
//
// Waypoints are rows: t has n entries, q is (n, dof) row-major. Every function validates
// its input (t finite and strictly increasing, sizes matching, n >= 2) and throws
// rvc::InvalidInput naming the index and the value.
#pragma once

#include <Eigen/Core>

#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::traj {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// Inputs are taken by reference, so numpy arrays (and Eigen maps) bind without a copy.
using Times = Eigen::Ref<const Eigen::VectorXd>;
using Points = Eigen::Ref<const RowMatrix>;
using AxisValues = Eigen::Ref<const Eigen::VectorXd>;

/// Cubic pieces through (t_k, q_k) with the given waypoint velocities v (n, dof): the
/// Hermite form of report 1.3.1.
PiecewisePolynomial cubic_hermite(Times t, Points q, Points v);

/// The report's heuristic waypoint velocities (Euler approximation, section 1.3.1):
/// zero where the slope changes sign, the mean of the two slopes otherwise; v0, vn at the ends.
RowMatrix heuristic_velocities(Times t, Points q, AxisValues v0, AxisValues vn);

/// Continuous accelerations with imposed end velocities, solved on the waypoint
/// velocities by the Thomas algorithm (report 1.3.2, B&M 4.4.1).
PiecewisePolynomial cubic_spline_velocities(Times t, Points q, AxisValues v0, AxisValues vn);

/// The same spline solved on the waypoint accelerations (report 1.4.1, B&M 4.4.2).
PiecewisePolynomial cubic_spline_accelerations(Times t, Points q, AxisValues v0, AxisValues vn);

/// Imposed end accelerations a0, an (zero: the natural spline).
PiecewisePolynomial cubic_spline_end_accelerations(Times t, Points q, AxisValues a0, AxisValues an);

/// Periodic spline: q_0 must equal q_{n-1}; velocity and acceleration wrap around
/// (cyclic tridiagonal system, Sherman-Morrison).
PiecewisePolynomial cubic_spline_periodic(Times t, Points q);

/// Imposed end velocities and accelerations, by two free points in the middle of the first
/// and last segments (thirds of the segment when n = 2) (B&M 4.4.4). The result has two
/// more pieces than segments.
PiecewisePolynomial cubic_spline_velocities_accelerations(Times t, Points q, AxisValues v0, AxisValues vn,
                                                          AxisValues a0, AxisValues an);

/// The smoothing cubic spline of B&M 4.4.5: minimises
///   mu sum_k w_k (q_k - s(t_k))^2 + (1 - mu) integral s''(t)^2 dt
/// with s'(t_0) = v0, s'(t_n) = vn. w_k = inf makes s pass through q_k; w_k = 0 ignores it.
/// mu in (0, 1]; mu = 1 interpolates. Solved as one banded system in O(n).
PiecewisePolynomial smoothing_spline(Times t, Points q, double mu, AxisValues w, AxisValues v0, AxisValues vn);

}  // namespace rvc::traj
