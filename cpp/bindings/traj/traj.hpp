// Helpers shared by the bindings of rvc::traj.
#pragma once

#include <pybind11/numpy.h>

#include <vector>

#include "../common/convert.hpp"
#include "rvc/traj/cubic_spline.hpp"  // RowMatrix
#include "rvc/traj/piecewise_polynomial.hpp"

namespace rvc::bindings {

// Below this many samples the GIL is kept: releasing it costs more than the work.
constexpr std::size_t kReleaseGil = 4096;

/// A float64 output array from the buffer pool.
py::array_t<double> new_array(const std::vector<py::ssize_t>& shape);

/// The positions q0 (number or 1-D array) that decide the dof.
Eigen::VectorXd as_positions(const ArrayLike& x, const char* name);

/// The times given, or n times evenly spaced on [t0, t1] (the last exactly t1); n >= 2, and
/// n * bytes_per_sample (what the sample's arrays take) within check_allocation's limit.
DoubleArray sample_times(const std::optional<ArrayLike>& t, const Integer& n, double t0, double t1,
                         double bytes_per_sample);

/// Waypoints of shape (n,) or (n, dof) as an n x dof matrix.
Eigen::MatrixXd as_waypoints(const ArrayLike& q, const char* name);

/// Calls f, without the GIL when `release` (work large enough to pay for the switch).
template <class F>
void run_released_if(bool release, F&& f) {
  if (release) {
    py::gil_scoped_release unlocked;
    f();
  } else {
    f();
  }
}

/// "<name>(n=..., t=[first, last])", the repr of a sample at times t.
std::string sample_repr(const char* name, const py::array_t<double>& t);

// Waypoint times (n,) and positions (n,) or (n, dof), viewed in place (float64 input is
// not copied).
struct Waypoints {
  DoubleArray t_arr, q_arr;
  Eigen::Map<const Eigen::VectorXd> t;
  Eigen::Map<const traj::RowMatrix> q;
  Waypoints(DoubleArray ta, DoubleArray qa)
      : t_arr(std::move(ta)),
        q_arr(std::move(qa)),
        t(t_arr.data(), t_arr.shape(0)),
        q(q_arr.data(), q_arr.shape(0), q_arr.ndim() == 2 ? q_arr.shape(1) : 1) {}
};

/// Waypoint times t (n,) and positions q (n,) or (n, dof), checked for shapes and count.
Waypoints as_waypoints(const ArrayLike& t_obj, const ArrayLike& q_obj);

/// `shape` followed by `tail`.
std::vector<py::ssize_t> with_tail(const DoubleArray& t, std::initializer_list<py::ssize_t> tail);

void bind_piecewise_polynomial(py::module_& m);
void bind_polynomial(py::module_& m);
void bind_trapezoidal(py::module_& m);
void bind_double_s(py::module_& m);
void bind_time_optimal(py::module_& m);
void bind_bspline(py::module_& m);
void bind_multipoint_blend(py::module_& m);
void bind_orientation_spline(py::module_& m);
void bind_cubic_spline(py::module_& m);
void bind_path(py::module_& m);

}  // namespace rvc::bindings
