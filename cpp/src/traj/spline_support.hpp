// Shared pieces of the spline solvers: input checks and conversion to PiecewisePolynomial.
#pragma once

#include "rvc/traj/cubic_spline.hpp"

namespace rvc::traj::detail {

/// t finite, strictly increasing, n >= 2; q (n, dof) finite. Throws rvc::InvalidInput.
void check_waypoints(Times t, Points q);
/// A per-axis vector of size dof, finite.
void check_axis_vector(AxisValues v, Eigen::Index dof, const char* name);

/// Cubic pieces from node values s and velocities v (Hermite form).
PiecewisePolynomial from_velocities(Times t, Points s, Points v);
/// Cubic pieces from node values s and accelerations w.
PiecewisePolynomial from_accelerations(Times t, Points s, Points w);

}  // namespace rvc::traj::detail
