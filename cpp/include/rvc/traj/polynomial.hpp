// Point-to-point polynomial trajectories of order 3, 5 and 7 (B&M section 2.1).
#pragma once

#include <Eigen/Core>

#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::traj {

/// Boundary values of one end of a polynomial trajectory; each vector has one entry per
/// axis (q is required, the derivatives default to zero when left empty).
struct PolynomialEnd {
  Eigen::VectorXd q, v, a, j;
};

/// The polynomial of degree `order` (3, 5 or 7) on [t0, t1] that meets the positions and
/// the velocities (order 3), velocities and accelerations (order 5), or velocities,
/// accelerations and jerks (order 7) at both ends. Derivatives that the order cannot
/// impose must be zero; otherwise rvc::InvalidInput names them.
PiecewisePolynomial polynomial(const PolynomialEnd& start, const PolynomialEnd& end, double t0, double t1,
                               int order = 5);

}  // namespace rvc::traj
