// The extension module rvc._traj: trajectories in joint and operational space.
#include "../common/checked.hpp"
#include "../common/errors.hpp"
#include "traj.hpp"

PYBIND11_MODULE(_traj, m) {
  m.doc() = "rvc C++ core: joint-space trajectories (piecewise polynomials), paths and Cartesian trajectories.";
  rvc::bindings::register_errors();
  rvc::bindings::add_checked(m);
  rvc::bindings::bind_piecewise_polynomial(m);
  rvc::bindings::bind_polynomial(m);
  rvc::bindings::bind_trapezoidal(m);
  rvc::bindings::bind_double_s(m);
  rvc::bindings::bind_time_optimal(m);
  rvc::bindings::bind_bspline(m);
  rvc::bindings::bind_multipoint_blend(m);
  rvc::bindings::bind_orientation_spline(m);
  rvc::bindings::bind_cubic_spline(m);
  rvc::bindings::bind_path(m);
}
