// Bindings of rvc/traj/multipoint_blend.hpp: linear segments with parabolic blends.
#include "rvc/traj/multipoint_blend.hpp"

#include <pybind11/stl.h>

#include "traj.hpp"

namespace rvc::bindings {

void bind_multipoint_blend(py::module_& m) {
  m.def(
      "multipoint_blend",
      [](const ArrayLike& q_obj, const ArrayLike& vmax, const ArrayLike& amax, const std::optional<Number>& blend_time,
         const std::optional<Number>& blend_radius, const Number& t0_obj, bool details) -> py::object {
        const double t0 = as_double(t0_obj, "t0");
        const Eigen::MatrixXd Q = as_waypoints(q_obj, "q");
        traj::BlendRequest r;
        r.vmax = as_vector(vmax, Q.cols(), "vmax");
        r.amax = as_vector(amax, Q.cols(), "amax");
        r.blend_time = as_optional(blend_time, "blend_time");
        r.blend_radius = as_optional(blend_radius, "blend_radius");
        traj::BlendResult res = [&] {
          py::gil_scoped_release release;
          return traj::multipoint_blend(Q, r, t0);
        }();
        py::object tr = py::cast(std::move(res.trajectory));
        if (!details) return tr;
        py::dict d;
        d["deviation"] = py::array_t<double>(res.deviation.size(), res.deviation.data());
        d["times"] = py::array_t<double>(res.times.size(), res.times.data());
        return py::make_tuple(tr, d);
      },
      py::arg("q"), py::kw_only(), py::arg("vmax"), py::arg("amax"), py::arg("blend_time") = py::none(),
      py::arg("blend_radius") = py::none(), py::arg("t0") = 0.0, py::arg("details") = false, R"doc(
Linear segments with parabolic blends through (near) the waypoints q, shape (n,) or (n, dof).

As LSPB through via points (roboticstoolbox's mstraj): each segment cruises at the velocity
that takes its slowest axis at vmax (the axes synchronised); at every waypoint a parabolic
blend centred on the time the two segments' lines meet there changes the velocity at
constant acceleration, from and to rest at the ends. The blend's middle passes an inner
waypoint at the distance |v_k - v_{k-1}| tb_k / 8 (tb_k the blend's duration; the closest
approach is at most that): near it, not through it.

tb_k is the least duration that keeps |qdd| <= amax, or blend_time if longer. blend_radius
instead bounds that distance (Euclidean over the axes): the segments next to a waypoint are
slowed down until it holds. A segment too short for its two half blends is lengthened.
Every sample is within vmax and amax; the ends are exact and at rest.

With details=True, returns (trajectory, {"deviation": (n - 2,), "times": (n,)}): the
distance of each blend's middle from its waypoint and the times the segment lines meet the
waypoints.
)doc");
}

}  // namespace rvc::bindings
