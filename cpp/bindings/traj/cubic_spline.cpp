// Bindings of rvc/traj/cubic_spline.hpp: interpolating and smoothing cubic splines.
#include "rvc/traj/cubic_spline.hpp"

#include <pybind11/stl.h>

#include "traj.hpp"

namespace rvc::bindings {

Waypoints as_waypoints(const ArrayLike& t_obj, const ArrayLike& q_obj) {
  DoubleArray t = as_array(t_obj, "t"), q = as_array(q_obj, "q");
  if (t.ndim() != 1) throw InvalidInput(str("t must be 1-D, got ", t.ndim(), "-D"));
  if (q.ndim() != 1 && q.ndim() != 2)
    throw InvalidInput(str("q must have shape (n,) or (n, dof), got ", q.ndim(), "-D"));
  if (q.shape(0) != t.shape(0)) throw InvalidInput(str("q has ", q.shape(0), " waypoints but t has ", t.shape(0)));
  return Waypoints(std::move(t), std::move(q));
}

namespace {

constexpr char kMethods[] = "'velocities', 'accelerations'";
constexpr char kBoundaries[] = "'clamped', 'natural', 'periodic'";

bool is_zero(const Eigen::VectorXd& v) { return (v.array() == 0.0).all(); }

/// f(), with the GIL released for builds of `n` waypoints that take more than about a
/// millisecond (the builders touch no Python object).
template <class F>
traj::PiecewisePolynomial released(Eigen::Index n, F&& f) {
  if (static_cast<std::size_t>(n) < kReleaseGil / 4) return f();
  py::gil_scoped_release release;
  return f();
}

traj::PiecewisePolynomial cubic_spline(const ArrayLike& t_obj, const ArrayLike& q_obj,
                                       const std::optional<ArrayLike>& velocities, const ArrayLike& v0_obj,
                                       const ArrayLike& vn_obj, const Choice<kMethods>& method_choice,
                                       const std::optional<ArrayLike>& a0_obj, const std::optional<ArrayLike>& an_obj,
                                       const std::optional<Choice<kBoundaries>>& bc_choice) {
  using namespace rvc::traj;
  const Waypoints wp = as_waypoints(t_obj, q_obj);
  const auto& t = wp.t;
  const auto& q = wp.q;
  const Eigen::Index dof = q.cols();
  const Eigen::VectorXd v0 = as_vector(v0_obj, dof, "v0"), vn = as_vector(vn_obj, dof, "vn");
  const bool has_a0 = a0_obj && !a0_obj->h.is_none(), has_an = an_obj && !an_obj->h.is_none();
  const bool has_acc = has_a0 || has_an;
  const Eigen::VectorXd a0 = has_a0 ? as_vector(*a0_obj, dof, "a0") : Eigen::VectorXd::Zero(dof);
  const Eigen::VectorXd an = has_an ? as_vector(*an_obj, dof, "an") : Eigen::VectorXd::Zero(dof);
  const std::string& method = method_choice.value;
  const std::string bc = bc_choice ? bc_choice->value : "clamped";
  if (method != "velocities" && method != "accelerations")
    throw InvalidInput(str("method='", method, "' must be 'velocities' or 'accelerations'"));
  if (bc != "clamped" && bc != "natural" && bc != "periodic")
    throw InvalidInput(str("bc='", bc, "' must be 'clamped', 'natural' or 'periodic'"));

  if (velocities && !velocities->h.is_none()) {
    if (bc != "clamped" || has_acc)
      throw InvalidInput("velocities= fixes every waypoint velocity: bc, a0 and an do not apply");
    if (py::isinstance<py::str>(velocities->h)) {
      const std::string name = py::cast<std::string>(velocities->h);
      if (name != "heuristic") throw InvalidInput(str("velocities='", name, "' must be 'heuristic' or an array"));
      return released(t.size(), [&] { return cubic_hermite(t, q, heuristic_velocities(t, q, v0, vn)); });
    }
    if (!is_zero(v0) || !is_zero(vn))
      throw InvalidInput("velocities= gives the end velocities too: leave v0 and vn at 0");
    const DoubleArray v = as_array(*velocities, "velocities");
    if (v.size() != q.size() || (v.ndim() == 2 ? v.shape(1) : 1) != dof || v.ndim() > 2)
      throw InvalidInput(str("velocities must have the shape of q, (", q.rows(), dof > 1 ? str(", ", dof) : "", ")"));
    const RowMatrix V = Eigen::Map<const RowMatrix>(v.data(), q.rows(), dof);
    return released(t.size(), [&] { return cubic_hermite(t, q, V); });
  }
  if (bc == "periodic") {
    if (has_acc || !is_zero(v0) || !is_zero(vn))
      throw InvalidInput("bc='periodic' wraps velocity and acceleration around: v0, vn, a0, an do not apply");
    return released(t.size(), [&] { return cubic_spline_periodic(t, q); });
  }
  if (bc == "natural") {
    if (!is_zero(v0) || !is_zero(vn))
      throw InvalidInput("bc='natural' imposes the end accelerations (a0, an, default 0), not v0, vn");
    return released(t.size(), [&] { return cubic_spline_end_accelerations(t, q, a0, an); });
  }
  return released(t.size(), [&] {
    if (has_acc) return cubic_spline_velocities_accelerations(t, q, v0, vn, a0, an);
    return method == "velocities" ? cubic_spline_velocities(t, q, v0, vn) : cubic_spline_accelerations(t, q, v0, vn);
  });
}

traj::PiecewisePolynomial smoothing_spline(const ArrayLike& t_obj, const ArrayLike& q_obj, const Number& mu_obj,
                                           const std::optional<ArrayLike>& weights, const ArrayLike& v0,
                                           const ArrayLike& vn) {
  const double mu = as_double(mu_obj, "mu");
  const Waypoints wp = as_waypoints(t_obj, q_obj);
  const auto& t = wp.t;
  const auto& q = wp.q;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(t.size());
  if (weights && !weights->h.is_none()) {
    const DoubleArray a = as_array(*weights, "weights");
    if (a.ndim() != 1 || a.shape(0) != t.size()) throw InvalidInput(str("weights must have shape (", t.size(), ",)"));
    w = Eigen::Map<const Eigen::VectorXd>(a.data(), t.size());
  }
  const Eigen::Index dof = q.cols();
  const Eigen::VectorXd a = as_vector(v0, dof, "v0"), b = as_vector(vn, dof, "vn");
  return released(t.size(), [&] { return traj::smoothing_spline(t, q, mu, w, a, b); });
}

}  // namespace

void bind_cubic_spline(py::module_& m) {
  m.def("cubic_spline", &cubic_spline, py::arg("t"), py::arg("q"), py::kw_only(), py::arg("velocities") = py::none(),
        py::arg("v0") = 0.0, py::arg("vn") = 0.0, py::arg("method") = "velocities", py::arg("a0") = py::none(),
        py::arg("an") = py::none(), py::arg("bc") = py::none(), R"doc(
Cubic spline through the waypoints (t, q), q of shape (n,) or (n, dof).

- velocities=array: the given waypoint velocities (Hermite pieces);
- velocities="heuristic": the Euler-approximation velocities, v0 and vn at the ends;
- default (bc="clamped"): continuous accelerations with end velocities v0, vn, solved on
  the velocities by the Thomas algorithm, or with method="accelerations" on the accelerations
  (the same curve); with a0 and/or an also the end accelerations (two free points are
  added in the first and last segments, B&M 4.4.4);
- bc="natural": end accelerations a0, an (default 0);
- bc="periodic": q[0] == q[-1], velocity and acceleration wrap around.
)doc");

  m.def("smoothing_spline", &smoothing_spline, py::arg("t"), py::arg("q"), py::kw_only(), py::arg("mu"),
        py::arg("weights") = py::none(), py::arg("v0") = 0.0, py::arg("vn") = 0.0, R"doc(
Smoothing cubic spline (B&M 4.4.5): minimises mu * sum w_k (q_k - s(t_k))^2 +
(1 - mu) * integral s''(t)^2 dt with s'(t_0) = v0, s'(t_n) = vn imposed.

A larger weight fits its point more closely; inf makes the spline pass through it, 0
ignores it. mu in (0, 1]: mu = 1 interpolates. O(n): one banded system.
)doc");
}

}  // namespace rvc::bindings
