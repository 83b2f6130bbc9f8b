// Linear segments with parabolic blends through via points (see multipoint_blend.hpp).
#include "rvc/traj/multipoint_blend.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "rvc/error.hpp"
#include "waypoints.hpp"

namespace rvc::traj {

BlendResult multipoint_blend(const Eigen::MatrixXd& q, const BlendRequest& r, double t0) {
  detail::check_waypoints(q, t0);
  const Eigen::Index n = q.rows(), dof = q.cols(), segs = n - 1;
  detail::check_axes(r.vmax, dof, "vmax", true);
  detail::check_axes(r.amax, dof, "amax", true);
  if (r.blend_time && r.blend_radius) throw InvalidInput("give at most one of blend_time and blend_radius");
  if (r.blend_time && !(std::isfinite(*r.blend_time) && *r.blend_time > 0.0))
    throw InvalidInput(str("blend_time=", *r.blend_time, " must be a positive time"));
  if (r.blend_radius && !(std::isfinite(*r.blend_radius) && *r.blend_radius > 0.0))
    throw InvalidInput(str("blend_radius=", *r.blend_radius, " must be a positive distance"));

  // Segment times: the slowest axis at vmax.
  Eigen::VectorXd T(segs);
  const Eigen::MatrixXd D = q.bottomRows(segs) - q.topRows(segs);
  for (Eigen::Index k = 0; k < segs; ++k) {
    T[k] = (D.row(k).cwiseAbs().transpose().array() / r.vmax.array()).maxCoeff();
    if (!(T[k] > 0.0))
      throw InvalidInput(str("waypoints ", k, " and ", k + 1, " are equal: remove the repeated waypoint"));
  }
  Eigen::MatrixXd V(n + 1, dof);  // V.row(k): velocity before waypoint k (row 0 and n: rest)
  Eigen::VectorXd tb(n), dev = Eigen::VectorXd::Zero(std::max<Eigen::Index>(0, n - 2));
  auto update = [&] {
    V.row(0).setZero(), V.row(n).setZero();
    for (Eigen::Index k = 0; k < segs; ++k) V.row(k + 1) = D.row(k) / T[k];
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::RowVectorXd dv = V.row(k + 1) - V.row(k);
      tb[k] = (dv.cwiseAbs().transpose().array() / r.amax.array()).maxCoeff();
      if (r.blend_time) tb[k] = std::max(tb[k], *r.blend_time);
      if (k > 0 && k < n - 1) dev[k - 1] = dv.norm() * tb[k] / 8.0;
    }
  };
  update();
  for (int round = 0;; ++round) {
    bool changed = false;
    // A segment holds half of each of its blends.
    for (Eigen::Index k = 0; k < segs; ++k) {
      const double need = 0.5 * (tb[k] + tb[k + 1]);
      if (T[k] < need * (1.0 - 1e-12)) T[k] = need, changed = true;
    }
    // The radius: slowing both segments at a waypoint by s shrinks its deviation by s^2. A
    // segment between two such waypoints takes the smaller factor, once per round.
    if (r.blend_radius) {
      Eigen::VectorXd f = Eigen::VectorXd::Ones(segs);
      for (Eigen::Index k = 1; k + 1 < n; ++k)
        if (dev[k - 1] > *r.blend_radius) {
          const double s = std::sqrt(*r.blend_radius / dev[k - 1]) * (1.0 - 1e-9);
          f[k - 1] = std::min(f[k - 1], s), f[k] = std::min(f[k], s);
        }
      if ((f.array() < 1.0).any()) T = T.cwiseQuotient(f), changed = true;
    }
    if (!changed) break;
    if (round == 500)
      throw Infeasible(r.blend_radius ? str("the blends do not settle within the radius ", *r.blend_radius,
                                            " after 500 rounds of slowing down")
                                      : std::string("the blends do not fit their segments after 500 rounds"));
    update();
  }

  // Times at which the segment lines meet the waypoints.
  Eigen::VectorXd times(n);
  times[0] = t0 + 0.5 * tb[0];
  for (Eigen::Index k = 0; k < segs; ++k) times[k + 1] = times[k] + T[k];
  const double t_end = times[n - 1] + 0.5 * tb[n - 1];
  const double min_len = 64 * std::numeric_limits<double>::epsilon() * (std::abs(t0) + std::max(1.0, t_end - t0));
  std::vector<double> breaks{t0}, coeffs;
  auto piece = [&](double a, double b, const Eigen::RowVectorXd& c0, const Eigen::RowVectorXd& c1,
                   const Eigen::RowVectorXd& c2) {
    if (!(b - a > min_len)) return;      // a sliver: the next piece starts where the last one ended
    const double d = breaks.back() - a;  // 0, or the sliver absorbed
    breaks.push_back(b);
    for (Eigen::Index j = 0; j < dof; ++j)
      coeffs.insert(coeffs.end(), {c0[j] + d * (c1[j] + d * c2[j]), c1[j] + 2.0 * d * c2[j], c2[j]});
  };
  for (Eigen::Index k = 0; k < n; ++k) {
    // Blend k: q = q_k + v_before (t - t_k) + (a / 2) (t - t_k + tb / 2)^2 on t_k -+ tb / 2.
    const double a0 = times[k] - 0.5 * tb[k], a1 = times[k] + 0.5 * tb[k];
    if (tb[k] > 0.0) {
      const Eigen::RowVectorXd acc = (V.row(k + 1) - V.row(k)) / tb[k];
      piece(a0, a1, q.row(k) - 0.5 * tb[k] * V.row(k), V.row(k), 0.5 * acc);
    }
    if (k + 1 < n) {  // cruise k: q = q_k + v_k (t - t_k)
      const double c1 = times[k + 1] - 0.5 * tb[k + 1];
      piece(a1, c1, q.row(k) + 0.5 * tb[k] * V.row(k + 1), V.row(k + 1), Eigen::RowVectorXd::Zero(dof));
    }
  }
  breaks.back() = t_end;
  BlendResult out{PiecewisePolynomial(std::move(breaks), static_cast<int>(dof), 2, std::move(coeffs)), dev, times};
  return out;
}

}  // namespace rvc::traj
