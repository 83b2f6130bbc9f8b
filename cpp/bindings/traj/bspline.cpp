// Bindings of rvc/traj/bspline.hpp: interpolating and least-squares B-splines of any degree.
#include "rvc/traj/bspline.hpp"

#include <pybind11/stl.h>

#include "traj.hpp"

namespace rvc::bindings {

namespace {

int as_degree(const Integer& degree) { return static_cast<int>(as_int(degree, "degree", 1, 7)); }

Eigen::VectorXd as_knots(const ArrayLike& knots) {
  const DoubleArray U = as_array(knots, "knots");
  if (U.ndim() != 1) throw InvalidInput(str("knots must be 1-D, got ", U.ndim(), "-D"));
  return Eigen::Map<const Eigen::VectorXd>(U.data(), U.shape(0));
}

// bc: "clamped" (derivatives 1 .. (k-1)/2 zero), "natural" ((k+1)/2 .. k-1 zero), or a pair
// of lists of (order, value) for the start and the end.
std::pair<traj::BSplineEnd, traj::BSplineEnd> as_ends(const py::object& bc, int k, Eigen::Index dof) {
  traj::BSplineEnd left, right;
  if (py::isinstance<py::str>(bc)) {
    const std::string name = bc.cast<std::string>();
    if (name != "clamped" && name != "natural")
      throw InvalidInput(str("bc='", name,
                             "' is not one of None, 'clamped', 'natural' or ([(order, value), ...], "
                             "[(order, value), ...])"));
    if (k % 2 == 0)
      throw InvalidInput(str("bc='", name, "' needs an odd degree (", k - 1,
                             " end conditions do not split evenly): give the conditions as two lists"));
    const int h = (k - 1) / 2, first = name == "clamped" ? 1 : (k + 1) / 2;
    for (int d = first; d < first + h; ++d) {
      left.emplace_back(d, Eigen::VectorXd::Zero(dof));
      right.emplace_back(d, Eigen::VectorXd::Zero(dof));
    }
    return {left, right};
  }
  if (!py::isinstance<py::sequence>(bc) || py::len(bc) != 2)
    throw InvalidInput(
        "bc must be None, 'clamped', 'natural' or a pair ([(order, value), ...], [(order, value), ...])");
  for (int side = 0; side < 2; ++side) {
    const py::object list = bc[py::int_(side)];
    if (!py::isinstance<py::sequence>(list))
      throw InvalidInput("each side of bc must be a list of (order, value) pairs");
    for (const py::handle pair : list) {
      if (!py::isinstance<py::sequence>(pair) || py::len(pair) != 2)
        throw InvalidInput("each end condition must be a pair (order, value)");
      const py::sequence p = py::reinterpret_borrow<py::sequence>(pair);
      const int order = static_cast<int>(as_int(p[0].cast<Integer>(), "order", 1, k));
      (side == 0 ? left : right).emplace_back(order, as_vector(p[1], dof, "value"));
    }
  }
  return {left, right};
}

}  // namespace

void bind_bspline(py::module_& m) {
  m.def(
      "bspline",
      [](const ArrayLike& t_obj, const ArrayLike& q_obj, const Integer& degree_obj, const py::object& bc,
         const std::optional<ArrayLike>& knots) {
        const Waypoints d = as_waypoints(t_obj, q_obj);
        const int k = as_degree(degree_obj);
        traj::BSplineEnd left, right;
        if (!bc.is_none()) std::tie(left, right) = as_ends(bc, k, d.q.cols());
        const Eigen::VectorXd U = knots && !knots->h.is_none()    ? as_knots(*knots)
                                  : left.empty() && right.empty() ? traj::not_a_knot_knots(d.t, k)
                                                                  : traj::end_condition_knots(d.t, k);
        py::gil_scoped_release release;
        return traj::bspline(d.t, d.q, k, U, left, right);
      },
      py::arg("t"), py::arg("q"), py::arg("degree") = 3, py::kw_only(), py::arg("bc") = py::none(),
      py::arg("knots") = py::none(), R"doc(
Interpolating B-spline of any degree (1..7) through (t, q), q of shape (n,) or (n, dof) (B&M 8.4).

bc: None (no end conditions: scipy's "not-a-knot" knots), "clamped" (the derivatives 1 ..
(degree - 1)/2 zero at both ends; degree 3: zero end velocities), "natural" (the
derivatives (degree + 1)/2 .. degree - 1 zero; degree 3: zero end accelerations), or a pair
([(order, value), ...], [(order, value), ...]) of derivative conditions at t[0] and t[-1]
(values per axis). Without knots, degree copies of the ends around t when there are end
conditions, which must then number degree - 1 in all. The control points solve the banded collocation system; the result is the
polynomial of every knot span (a Trajectory of that degree), the same curve as scipy's
make_interp_spline on the same knots.

Raises rvc.InvalidInputError for fewer points than the degree needs, times not strictly
increasing, knots of the wrong count, decreasing or repeated more than degree + 1 times,
or knots that do not fit the points (a singular system), naming the value.
)doc");

  m.def(
      "bspline_fit",
      [](const ArrayLike& t_obj, const ArrayLike& q_obj, const Integer& degree_obj,
         const std::optional<Integer>& n_ctrl, const std::optional<ArrayLike>& knots,
         const std::optional<ArrayLike>& weights, const std::optional<Number>& smoothing) {
        const Waypoints d = as_waypoints(t_obj, q_obj);
        const int k = as_degree(degree_obj);
        const bool has_n = n_ctrl && !n_ctrl->h.is_none(), has_knots = knots && !knots->h.is_none();
        if (has_n == has_knots) throw InvalidInput("give exactly one of n_ctrl and knots");
        if (d.t.size() < 1) throw InvalidInput("t is empty");
        const Eigen::VectorXd U =
            has_knots ? as_knots(*knots)
                      : traj::uniform_knots(d.t.minCoeff(), d.t.maxCoeff(),
                                            static_cast<int>(as_int(*n_ctrl, "n_ctrl", k + 1, 100000000)), k);
        Eigen::VectorXd w;
        if (weights && !weights->h.is_none()) {
          const DoubleArray wa = as_array(*weights, "weights");
          if (wa.ndim() != 1) throw InvalidInput(str("weights must be 1-D, got ", wa.ndim(), "-D"));
          w = Eigen::Map<const Eigen::VectorXd>(wa.data(), wa.shape(0));
        }
        const double lam = as_optional(smoothing, "smoothing").value_or(0.0);
        py::gil_scoped_release release;
        return traj::bspline_fit(d.t, d.q, k, U, w, lam);
      },
      py::arg("t"), py::arg("q"), py::arg("degree") = 3, py::kw_only(), py::arg("n_ctrl") = py::none(),
      py::arg("knots") = py::none(), py::arg("weights") = py::none(), py::arg("smoothing") = py::none(), R"doc(
Least-squares B-spline of any degree (1..7) approximating (t, q) (B&M 8.6).

Give n_ctrl (that many control points on clamped knots with evenly spaced interior knots
over [min t, max t]) or knots. Minimises sum_i w_i |q_i - s(t_i)|^2 + smoothing *
integral |s^(m)|^2 with m = (degree + 1) // 2 (degree 3: the second derivative) over the
knots' span; weights default to 1 (scipy's make_lsq_spline takes their square roots: it
squares weighted residuals), smoothing to 0. t need only be non-decreasing. Weighted points
that do not determine every control point (Schoenberg-Whitney) raise rvc.InvalidInputError,
naming an empty knot span if there is one.
)doc");
}

}  // namespace rvc::bindings
