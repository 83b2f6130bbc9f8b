// Bindings of rvc/traj/time_optimal.hpp: time-optimal timing of a joint path (TOPP-RA).
#include "rvc/traj/time_optimal.hpp"

#include <pybind11/stl.h>

#include "traj.hpp"

namespace rvc::bindings {

namespace {

py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

}  // namespace

void bind_time_optimal(py::module_& m) {
  m.def(
      "time_optimal",
      [](const traj::PiecewisePolynomial& path, const ArrayLike& vmax, const ArrayLike& amax,
         const std::optional<ArrayLike>& jmax, const Integer& grid, bool profile) -> py::object {
        const Eigen::Index dof = path.dof();
        const Eigen::VectorXd v = as_vector(vmax, dof, "vmax"), a = as_vector(amax, dof, "amax");
        traj::TimeOptimalOptions options;
        options.grid = static_cast<int>(as_int(grid, "grid", 2, 1000000));
        if (jmax && !jmax->h.is_none()) options.jmax = as_vector(*jmax, dof, "jmax");
        traj::TimeOptimalProfile prof;
        std::optional<traj::PiecewisePolynomial> result;
        {
          py::gil_scoped_release release;
          result = traj::time_optimal(path, v, a, options, profile ? &prof : nullptr);
        }
        py::object tr = py::cast(std::move(*result));
        if (!profile) return tr;
        py::dict d;
        d["s"] = to_array(prof.s), d["sd"] = to_array(prof.sd), d["u"] = to_array(prof.u), d["t"] = to_array(prof.t);
        return py::make_tuple(tr, d);
      },
      py::arg("path"), py::kw_only(), py::arg("vmax"), py::arg("amax"), py::arg("jmax") = py::none(),
      py::arg("grid") = 1000, py::arg("profile") = false, R"doc(
Minimum-time timing of a geometric joint path under per-joint limits (TOPP-RA).

path is any Trajectory read as a path q(s) in its own parameter s (its time axis); the
result is a Trajectory q(t), t from 0, that follows the same path at rest at both ends with
|qd| <= vmax and |qdd| <= amax per joint: at every point, to 1e-9 relative (the extrema of
each piece are checked, and the limits lowered where the grid alone would overshoot them).

Method: the reachability formulation of H. Pham and Q.-C. Pham (IEEE T-RO 2018) on a
uniform grid of `grid` intervals in s, with the acceleration limits imposed at both ends of
every interval; O(grid) work. Each grid interval becomes one quintic piece through
path(s_i) at its breaks.

With jmax, a documented approximation: the time-optimal s(t) is averaged over the shortest
window tau (searched from amax/jmax) for which |qddd| <= jmax everywhere, B&M's view of a
double-S as a filtered trapezoid; the duration grows by about tau. It is a jerk-bounded
timing near the optimum, not the jerk-limited optimum.

With profile=True, returns (trajectory, {"s", "sd", "u", "t"}): the timing law at the grid
points (sd = ds/dt, u = d2s/dt2 on each interval).

Raises rvc.InvalidInputError for limits <= 0, NaN or of the wrong size, a grid outside
[2, 1e6], a path of zero duration, or a path whose derivative vanishes (a cusp) or jumps (a
corner) inside it, naming s; rvc.InfeasibleTrajectoryError when no timing exists.
)doc");
}

}  // namespace rvc::bindings
