// Through waypoints, segment by segment: the waypoint velocities of the report's heuristic
// (section 1.2) and the loop that lowers them where a segment is infeasible. Shared by the
// multipoint trapezoidal and double-S planners.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rvc/error.hpp"
#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::traj::detail {

/// Throws rvc::InvalidInput for fewer than 2 waypoints, no axes or a non-finite entry or t0.
void check_waypoints(const Eigen::MatrixXd& q, double t0);

/// Throws rvc::InvalidInput unless v has one finite (and with `positive`, > 0) entry per axis.
void check_axes(const Eigen::VectorXd& v, Eigen::Index dof, const char* name, bool positive);

/// Waypoint velocities: v0 and vn at the ends; inside zero, or with `heuristic` sign(dq) vmax
/// where the motion keeps its direction and zero where it reverses or stays.
Eigen::MatrixXd waypoint_velocities(const Eigen::MatrixXd& q, const Eigen::VectorXd& vmax, const Eigen::VectorXd& v0,
                                    const Eigen::VectorXd& vn, bool heuristic);

/// Plans every segment with plan(k, V, seg, axis): seg receives one profile per axis of the
/// segment from waypoint k to k + 1 under the waypoint velocities V; on rvc::Infeasible,
/// `axis` names the axis that failed. Where a segment fails, the heuristic velocities of its
/// inner waypoints on that axis are halved (zero below 1e-3 vmax) and planning resumes one
/// segment before it (linear time); a failure with nothing left to lower is rethrown naming
/// the segment.
template <class Profile, class Plan>
std::vector<std::vector<Profile>> plan_segments(const Eigen::MatrixXd& q, const Eigen::VectorXd& vmax,
                                                Eigen::MatrixXd V, Plan plan) {
  const Eigen::Index n = q.rows(), dof = q.cols();
  std::vector<std::vector<Profile>> segs(n - 1, std::vector<Profile>(dof));
  Eigen::Index first = 0;
  for (;;) {
    Eigen::Index failed = -1, axis = 0;
    std::string what;
    for (Eigen::Index k = first; k + 1 < n && failed < 0; ++k) {
      try {
        plan(k, V, segs[k], axis);
      } catch (const Infeasible& e) {
        failed = k, what = e.what();
      }
    }
    if (failed < 0) return segs;
    first = std::max<Eigen::Index>(0, failed - 1);
    bool lowered = false;
    for (Eigen::Index k : {failed, failed + 1}) {
      if (k == 0 || k == n - 1 || V(k, axis) == 0.0) continue;
      V(k, axis) = std::abs(V(k, axis)) < 1e-3 * vmax[axis] ? 0.0 : 0.5 * V(k, axis);  // at most ~11 halvings
      lowered = true;
    }
    if (!lowered)
      throw Infeasible(str("segment ", failed, " (waypoint ", failed, " to ", failed + 1, ")",
                           dof > 1 ? str(", axis ", axis) : std::string(), ": ", what));
  }
}

/// The trajectory of planned segments (segs[k][axis], as plan_segments returns them): each
/// axis's profiles joined by to_trajectory, the axes stacked.
template <class Profile>
PiecewisePolynomial stack_segments(const std::vector<std::vector<Profile>>& segs, double t0) {
  const std::size_t dof = segs.front().size();
  std::vector<PiecewisePolynomial> axes;
  axes.reserve(dof);
  std::vector<Profile> axis_segs(segs.size());
  for (std::size_t i = 0; i < dof; ++i) {
    for (std::size_t k = 0; k < segs.size(); ++k) axis_segs[k] = segs[k][i];
    axes.push_back(to_trajectory(axis_segs, t0));
  }
  return dof == 1 ? std::move(axes.front()) : PiecewisePolynomial::stack(axes);
}

}  // namespace rvc::traj::detail
