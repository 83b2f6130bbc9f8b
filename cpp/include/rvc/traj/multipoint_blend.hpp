// Linear segments with parabolic blends through via points (LSPB through waypoints, as
// roboticstoolbox's mstraj): the motion passes near, not through, the inner waypoints.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::traj {

struct BlendRequest {
  Eigen::VectorXd vmax, amax;  // per axis, > 0
  /// At most one: the least duration of every blend (s), or the largest distance (Euclidean,
  /// over the axes) by which the motion may pass an inner waypoint. Without either each
  /// blend is as short as amax allows.
  std::optional<double> blend_time, blend_radius;
};

struct BlendResult {
  PiecewisePolynomial trajectory;
  Eigen::VectorXd deviation;  // distance from each inner waypoint to the blend's middle (n - 2)
  Eigen::VectorXd times;      // when each waypoint's segment lines meet it (n)
};

/// Through the waypoints q (rows, n >= 2): segment k cruises at the velocity that takes the
/// slowest axis at vmax from q_k to q_{k+1} (all axes synchronised), and at every waypoint a
/// parabolic blend of duration tb_k centred on the time the two segments' lines meet there
/// changes the velocity at constant acceleration (v_k - v_{k-1}) / tb_k, starting and ending
/// at rest. The blend's middle passes q_k at the distance |v_k - v_{k-1}| tb_k / 8 (the
/// closest approach is at most that). tb_k is the least that keeps every |qdd| <= amax, or
/// blend_time if longer; with blend_radius the segments next to a waypoint are slowed until
/// that distance is within the radius; a
/// segment too short for its two half blends is lengthened. The ends are exact, at rest.
/// The result is piecewise quadratic, every sample within vmax and amax.
///
/// Throws rvc::InvalidInput for fewer than 2 waypoints, equal consecutive waypoints,
/// non-finite values, limits <= 0 or both blend_time and blend_radius; rvc::Infeasible when
/// the radius cannot be kept.
BlendResult multipoint_blend(const Eigen::MatrixXd& q, const BlendRequest& request, double t0 = 0.0);

}  // namespace rvc::traj
