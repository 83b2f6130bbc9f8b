// Bindings of rvc/traj/trapezoidal.hpp: trapezoidal profiles, single and through waypoints.
#include "rvc/traj/trapezoidal.hpp"

#include <pybind11/stl.h>

#include "traj.hpp"

namespace rvc::bindings {

Eigen::MatrixXd as_waypoints(const ArrayLike& q_obj, const char* name) {
  const DoubleArray q = as_array(q_obj, name);
  if (q.ndim() != 1 && q.ndim() != 2)
    throw InvalidInput(str(name, " must have shape (n,) or (n, dof), got ", q.ndim(), "-D"));
  const Eigen::Index n = q.shape(0), dof = q.ndim() == 2 ? q.shape(1) : 1;
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(q.data(), n, dof);
}

void bind_trapezoidal(py::module_& m) {
  m.def(
      "trapezoidal",
      [](const ArrayLike& q0_obj, const ArrayLike& q1_obj, const Number& t0_obj, const std::optional<Number>& duration,
         const std::optional<Number>& tc, const std::optional<ArrayLike>& amax, const std::optional<ArrayLike>& vmax,
         const ArrayLike& v0, const ArrayLike& v1) {
        const double t0 = as_double(t0_obj, "t0");
        traj::TrapezoidalRequest r;
        const Eigen::VectorXd q0 = as_positions(q0_obj, "q0");
        const Eigen::Index dof = q0.size();
        const Eigen::VectorXd q1 = as_vector(q1_obj, dof, "q1");
        r.duration = as_optional(duration, "duration");
        r.tc = as_optional(tc, "tc");
        if (amax && !amax->h.is_none()) r.amax = as_vector(*amax, dof, "amax");
        if (vmax && !vmax->h.is_none()) r.vmax = as_vector(*vmax, dof, "vmax");
        r.v0 = as_vector(v0, dof, "v0");
        r.v1 = as_vector(v1, dof, "v1");
        return traj::trapezoidal(q0, q1, r, t0);
      },
      py::arg("q0"), py::arg("q1"), py::kw_only(), py::arg("t0") = 0.0, py::arg("duration") = py::none(),
      py::arg("tc") = py::none(), py::arg("amax") = py::none(), py::arg("vmax") = py::none(), py::arg("v0") = 0.0,
      py::arg("v1") = 0.0, R"doc(
Trapezoidal velocity profile from q0 to q1 starting at t0 (B&M 3.2).

Give exactly one of (duration, tc), (duration, amax), (duration, vmax), (amax, vmax);
v0, v1 are the end velocities. tc is the acceleration time; with duration, amax and vmax
are the acceleration and cruise velocity the profile uses; with (amax, vmax) it is the
minimum-time profile under those limits (triangular when vmax is not reached). For several
dof with (amax, vmax) all axes take the duration of the slowest. Infeasible requests raise
rvc.InfeasibleTrajectoryError naming the violated condition and the limiting value.

A zero move (q0 == q1, zero end velocities) with (amax, vmax) takes no time: the result is a
trajectory of zero duration (t0 == t1) holding q0. Every input is limited to magnitudes of at
most 1e15 (and the trajectory's times to +-1e15 s); an acceleration so large (or tc so short)
that its phase is shorter than the times can resolve raises rvc.InvalidInputError naming the
largest acceleration that can be represented.
)doc");

  m.def(
      "multipoint_trapezoidal",
      [](const ArrayLike& q_obj, const ArrayLike& amax, const ArrayLike& vmax, const ArrayLike& v0, const ArrayLike& vn,
         bool heuristic, const Number& t0_obj) {
        const double t0 = as_double(t0_obj, "t0");
        const Eigen::MatrixXd Q = as_waypoints(q_obj, "q");
        const Eigen::Index dof = Q.cols();
        const Eigen::VectorXd a = as_vector(amax, dof, "amax"), v = as_vector(vmax, dof, "vmax"),
                              w0 = as_vector(v0, dof, "v0"), wn = as_vector(vn, dof, "vn");
        py::gil_scoped_release release;
        return traj::multipoint_trapezoidal(Q, a, v, w0, wn, heuristic, t0);
      },
      py::arg("q"), py::kw_only(), py::arg("amax"), py::arg("vmax"), py::arg("v0") = 0.0, py::arg("vn") = 0.0,
      py::arg("heuristic") = true, py::arg("t0") = 0.0, R"doc(
Trapezoidal segments through the waypoints q, shape (n,) or (n, dof).

Waypoint velocities are zero, or with heuristic=True sign(dq) * vmax where the motion keeps
its direction and zero where it reverses; v0, vn are imposed at the ends. Each segment is
the minimum-time profile under amax, vmax, synchronised across axes. A heuristic velocity
that would make a segment infeasible is halved until it is feasible (down to zero).
A repeated waypoint adds a segment of zero duration; waypoints that are all equal give a
trajectory of zero duration (t0 == t1). Limits as trapezoidal's (magnitudes up to 1e15).
)doc");
}

}  // namespace rvc::bindings
