// Bindings of rvc/traj/double_s.hpp: jerk-limited double-S profiles, single and through
// waypoints.
#include "rvc/traj/double_s.hpp"

#include <pybind11/stl.h>

#include "traj.hpp"

namespace rvc::bindings {

void bind_double_s(py::module_& m) {
  m.def(
      "double_s",
      [](const ArrayLike& q0_obj, const ArrayLike& q1_obj, const ArrayLike& vmax, const ArrayLike& amax,
         const ArrayLike& jmax, const ArrayLike& v0, const ArrayLike& v1, const std::optional<Number>& duration,
         const Number& t0_obj) {
        const double t0 = as_double(t0_obj, "t0");
        const Eigen::VectorXd q0 = as_positions(q0_obj, "q0");
        const Eigen::Index dof = q0.size();
        const Eigen::VectorXd q1 = as_vector(q1_obj, dof, "q1");
        traj::DoubleSRequest r;
        r.vmax = as_vector(vmax, dof, "vmax");
        r.amax = as_vector(amax, dof, "amax");
        r.jmax = as_vector(jmax, dof, "jmax");
        r.v0 = as_vector(v0, dof, "v0");
        r.v1 = as_vector(v1, dof, "v1");
        r.duration = as_optional(duration, "duration");
        return traj::double_s(q0, q1, r, t0);
      },
      py::arg("q0"), py::arg("q1"), py::kw_only(), py::arg("vmax"), py::arg("amax"), py::arg("jmax"),
      py::arg("v0") = 0.0, py::arg("v1") = 0.0, py::arg("duration") = py::none(), py::arg("t0") = 0.0, R"doc(
Double-S (seven-segment, jerk-limited) profile from q0 to q1 starting at t0 (B&M 3.4).

|qd| <= vmax, |qdd| <= amax, |qddd| <= jmax per axis; v0, v1 are the end velocities, the end
accelerations are zero. The result is a piecewise cubic Trajectory (jerk piecewise
constant: +-jmax or 0).

Without duration it is the minimum-time profile of B&M's class (the peak velocity at least
both end velocities): it cruises at vmax when the displacement allows, otherwise its peak
velocity solves the displacement equation exactly (closed form when amax is reached on both
sides, a Newton iteration to rounding otherwise). With duration it takes exactly that long:
the velocity changes keep jmax and amax and the cruise velocity is lowered (re-solved, not
time-scaled, so non-zero end velocities are kept). For several dof every axis is limited and
all finish together: the slowest axis sets the duration, the others are re-solved for it.

Raises rvc.InfeasibleTrajectoryError naming the value and the limit for |v0| or |v1| > vmax,
a displacement below the least one that changes the velocity from v0 to v1 under amax and
jmax (B&M's feasibility condition), a duration below the minimum time, or a duration too
long for non-zero end velocities; rvc.InvalidInputError for limits <= 0, NaN or inf, and
magnitudes beyond 1e15.
)doc");

  m.def(
      "multipoint_double_s",
      [](const ArrayLike& q_obj, const ArrayLike& vmax, const ArrayLike& amax, const ArrayLike& jmax,
         const ArrayLike& v0, const ArrayLike& vn, bool heuristic, const Number& t0_obj) {
        const double t0 = as_double(t0_obj, "t0");
        const Eigen::MatrixXd Q = as_waypoints(q_obj, "q");
        const Eigen::Index dof = Q.cols();
        const Eigen::VectorXd v = as_vector(vmax, dof, "vmax"), a = as_vector(amax, dof, "amax"),
                              j = as_vector(jmax, dof, "jmax"), w0 = as_vector(v0, dof, "v0"),
                              wn = as_vector(vn, dof, "vn");
        py::gil_scoped_release release;
        return traj::multipoint_double_s(Q, v, a, j, w0, wn, heuristic, t0);
      },
      py::arg("q"), py::kw_only(), py::arg("vmax"), py::arg("amax"), py::arg("jmax"), py::arg("v0") = 0.0,
      py::arg("vn") = 0.0, py::arg("heuristic") = true, py::arg("t0") = 0.0, R"doc(
Double-S segments through the waypoints q, shape (n,) or (n, dof).

Waypoint velocities are zero, or with heuristic=True sign(dq) * vmax where the motion keeps
its direction and zero where it reverses (as multipoint_trapezoidal); v0, vn are imposed at
the ends. Each segment is the minimum-time double-S under vmax, amax, jmax, synchronised
across axes; the accelerations at the waypoints are zero. A heuristic velocity that would
make a segment infeasible is halved until it is feasible (down to zero).
)doc");
}

}  // namespace rvc::bindings
