// Shared pieces of the spline solvers: input checks and conversion to PiecewisePolynomial.
#pragma once

#include "rvc/traj/cubic_spline.hpp"

namespace rvc::traj::detail {

/// t finite, strictly increasing, n >= 2; q (n, dof) finite. Throws rvc::InvalidInput.
void check_waypoints(const Eigen::VectorXd& t, const RowMatrix& q);
/// A per-axis vector of size dof, finite.
void check_axis_vector(const Eigen::VectorXd& v, Eigen::Index dof, const char* name);

/// Cubic pieces from node values s and velocities v (Hermite form).
PiecewisePolynomial from_velocities(const Eigen::VectorXd& t, const RowMatrix& s, const RowMatrix& v);
/// Cubic pieces from node values s and accelerations w.
PiecewisePolynomial from_accelerations(const Eigen::VectorXd& t, const RowMatrix& s, const RowMatrix& w);

}  // namespace rvc::traj::detail
