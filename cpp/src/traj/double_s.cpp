// From double-S profiles to PiecewisePolynomial; synchronised multi-axis and multipoint
// requests.
#include "rvc/traj/double_s.hpp"

#include <algorithm>
#include <cmath>

#include "phases.hpp"
#include "rvc/error.hpp"
#include "waypoints.hpp"

namespace rvc::traj {
namespace {

// The state (p, v, a) after dt (negative: before) under constant jerk j.
struct State {
  double p, v, a;
};
State advance(const State& s, double j, double dt) {
  return {s.p + dt * (s.v + dt * (0.5 * s.a + dt * j / 6.0)), s.v + dt * (s.a + 0.5 * dt * j), s.a + dt * j};
}

// The phases of a profile that starts at time `ts`, in the real frame: the hold at v0, the
// first change and the cruise from the start state (q0, v0, 0), the second change from the end state
// (q1, v1, 0). Returns the profile's largest speed.
double append_phases(const DoubleSProfile& pr, double ts, std::vector<detail::Phase>& out) {
  const double s = pr.sigma;
  const double j1 = pr.alim1 >= 0.0 ? s * pr.jmax : -s * pr.jmax, j2 = pr.alim2 >= 0.0 ? s * pr.jmax : -s * pr.jmax;
  const double first[5][2] = {{pr.Tv0, 0.0}, {pr.Tj1, j1}, {pr.Ta - 2.0 * pr.Tj1, 0.0}, {pr.Tj1, -j1}, {pr.Tv, 0.0}};
  const double second[3][2] = {{pr.Tj2, j2}, {pr.Td - 2.0 * pr.Tj2, 0.0}, {pr.Tj2, -j2}};
  State st{pr.q0, s * pr.v0, 0.0};
  double t = ts;
  for (const auto& [len, j] : first) {
    const double L = std::max(0.0, len);
    out.push_back({t, t + L, st.p, st.v, st.a, j, false});
    st = advance(st, j, L);
    t += L;
  }
  // Backwards from the end: phase k ends where phase k + 1 starts.
  double ends[3];
  State end_states[3];
  State e{pr.q1, s * pr.v1, 0.0};
  double t_end = ts + pr.T;
  for (int k = 2; k >= 0; --k) {
    ends[k] = t_end, end_states[k] = e;
    const double L = std::max(0.0, second[k][0]);
    e = advance(e, second[k][1], -L);
    t_end -= L;
  }
  // The first change and the cruise end where the second change starts (t_end, up to rounding
  // of the sums of phase lengths).
  out.back().end = std::max(out.back().start, t_end);
  double start = out.back().end;
  for (int k = 0; k < 3; ++k) {
    out.push_back({start, ends[k], end_states[k].p, end_states[k].v, end_states[k].a, second[k][1], true});
    start = ends[k];
  }
  return std::max({std::abs(pr.v0), std::abs(pr.vp), std::abs(pr.v1)});
}

}  // namespace

PiecewisePolynomial to_trajectory(const std::vector<DoubleSProfile>& segments, double t0) {
  return detail::profiles_to_trajectory(segments, t0, 3, append_phases,
                                        "lower jmax, amax or vmax, or lengthen the duration");
}

namespace {

DoubleSSpec spec_of(const DoubleSRequest& r, Eigen::Index i, double v0, double v1) {
  DoubleSSpec s;
  s.vmax = r.vmax[i], s.amax = r.amax[i], s.jmax = r.jmax[i], s.v0 = v0, s.v1 = v1;
  return s;
}

// One synchronised segment: each axis for minimum time (or `duration`), then every axis
// re-solved for the slowest one's duration. `axis` names the axis being planned.
void plan_segment(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const DoubleSRequest& r,
                  const Eigen::VectorXd& v0, const Eigen::VectorXd& v1, std::vector<DoubleSProfile>& seg,
                  Eigen::Index& axis) {
  const Eigen::Index dof = q0.size();
  Eigen::Index slow = 0;
  for (axis = 0; axis < dof; ++axis) {
    DoubleSSpec s = spec_of(r, axis, v0[axis], v1[axis]);
    s.duration = r.duration;
    seg[axis] = plan_double_s(q0[axis], q1[axis], s);
    if (seg[axis].T > seg[slow].T) slow = axis;
  }
  if (r.duration) return;
  const double T = seg[slow].T;
  for (axis = 0; axis < dof; ++axis) {
    if (seg[axis].T == T) continue;
    DoubleSSpec s = spec_of(r, axis, v0[axis], v1[axis]);
    s.duration = T;
    try {
      seg[axis] = plan_double_s(q0[axis], q1[axis], s);
    } catch (const Infeasible& e) {
      throw Infeasible(str("synchronised to the duration T=", T, " of axis ", slow, ": ", e.what()));
    }
  }
}

}  // namespace

PiecewisePolynomial double_s(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const DoubleSRequest& r, double t0) {
  const Eigen::Index dof = q0.size();
  if (dof < 1) throw InvalidInput("q0 is empty");
  if (q1.size() != dof) throw InvalidInput(str("q1 has ", q1.size(), " entries but q0 has ", dof));
  detail::check_axes(r.vmax, dof, "vmax", false);
  detail::check_axes(r.amax, dof, "amax", false);
  detail::check_axes(r.jmax, dof, "jmax", false);
  const Eigen::VectorXd v0 = r.v0.size() ? r.v0 : Eigen::VectorXd::Zero(dof);
  const Eigen::VectorXd v1 = r.v1.size() ? r.v1 : Eigen::VectorXd::Zero(dof);
  detail::check_axes(v0, dof, "v0", false);
  detail::check_axes(v1, dof, "v1", false);
  std::vector<DoubleSProfile> seg(dof);
  Eigen::Index axis = 0;
  try {
    plan_segment(q0, q1, r, v0, v1, seg, axis);
  } catch (const Infeasible& e) {
    throw dof == 1 ? Infeasible(e.what()) : Infeasible(str("axis ", axis, ": ", e.what()));
  } catch (const InvalidInput& e) {
    throw dof == 1 ? InvalidInput(e.what()) : InvalidInput(str("axis ", axis, ": ", e.what()));
  }
  if (dof == 1) return to_trajectory(seg, t0);
  std::vector<PiecewisePolynomial> axes;
  axes.reserve(dof);
  for (Eigen::Index i = 0; i < dof; ++i) axes.push_back(to_trajectory({seg[i]}, t0));
  return PiecewisePolynomial::stack(axes);
}

PiecewisePolynomial multipoint_double_s(const Eigen::MatrixXd& q, const Eigen::VectorXd& vmax,
                                        const Eigen::VectorXd& amax, const Eigen::VectorXd& jmax,
                                        const Eigen::VectorXd& v0, const Eigen::VectorXd& vn, bool heuristic,
                                        double t0) {
  detail::check_waypoints(q, t0);
  const Eigen::Index dof = q.cols();
  detail::check_axes(vmax, dof, "vmax", true);
  detail::check_axes(amax, dof, "amax", true);
  detail::check_axes(jmax, dof, "jmax", true);
  detail::check_axes(v0, dof, "v0", false);
  detail::check_axes(vn, dof, "vn", false);
  DoubleSRequest r;
  r.vmax = vmax, r.amax = amax, r.jmax = jmax;
  auto plan = [&](Eigen::Index k, const Eigen::MatrixXd& V, std::vector<DoubleSProfile>& seg, Eigen::Index& axis) {
    plan_segment(q.row(k).transpose(), q.row(k + 1).transpose(), r, V.row(k).transpose(), V.row(k + 1).transpose(), seg,
                 axis);
  };
  const auto segs =
      detail::plan_segments<DoubleSProfile>(q, vmax, detail::waypoint_velocities(q, vmax, v0, vn, heuristic), plan);
  return detail::stack_segments(segs, t0);
}

}  // namespace rvc::traj
