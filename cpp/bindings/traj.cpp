// Bindings of rvc::traj: Trajectory (PiecewisePolynomial), its samples and the planners.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "buffer_pool.hpp"
#include "rvc/error.hpp"
#include "rvc/traj/cubic_spline.hpp"
#include "rvc/traj/path.hpp"
#include "rvc/traj/piecewise_polynomial.hpp"
#include "rvc/traj/polynomial.hpp"
#include "rvc/traj/trapezoidal.hpp"

namespace py = pybind11;
using rvc::InvalidInput;
using rvc::str;
using rvc::traj::PiecewisePolynomial;

namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Below this many samples the GIL is kept: releasing it costs more than the work.
constexpr std::size_t kReleaseGil = 4096;

py::array_t<double> new_array(const std::vector<py::ssize_t>& shape) {
  return rvc::bindings::pooled_array<double>(shape);
}

bool is_number(py::handle h) { return PyFloat_Check(h.ptr()) || PyLong_Check(h.ptr()); }

double as_double(py::handle h, const char* name) {
  if (PyFloat_Check(h.ptr())) return PyFloat_AS_DOUBLE(h.ptr());
  if (PyLong_Check(h.ptr())) {
    const double v = PyLong_AsDouble(h.ptr());
    if (v == -1.0 && PyErr_Occurred()) {  // an int beyond the double range
      PyErr_Clear();
      throw InvalidInput(str(name, " is an integer too large for a double"));
    }
    return v;
  }
  DoubleArray a = DoubleArray::ensure(h);
  if (!a) PyErr_Clear();
  if (!a || a.size() != 1) throw InvalidInput(str(name, " must be a number"));
  return *a.data();
}

std::optional<double> as_optional(py::handle h, const char* name) {
  if (h.is_none()) return std::nullopt;
  return as_double(h, name);
}

DoubleArray as_array(py::handle h, const char* name) {
  DoubleArray a = DoubleArray::ensure(h);
  if (!a) {
    PyErr_Clear();
    throw InvalidInput(str(name, " must be a number or an array of numbers"));
  }
  return a;
}

// A number or 1-D array for `dof` axes (a number is broadcast).
Eigen::VectorXd as_vector(py::handle h, Eigen::Index dof, const char* name) {
  if (is_number(h)) return Eigen::VectorXd::Constant(dof, as_double(h, name));
  const DoubleArray a = as_array(h, name);
  if (a.ndim() == 0) return Eigen::VectorXd::Constant(dof, *a.data());
  if (a.ndim() != 1 || a.shape(0) != dof)
    throw InvalidInput(str(name, " must be a number or have shape (", dof, ",), got ",
                           a.ndim() == 1 ? str("(", a.shape(0), ",)") : str(a.ndim(), "-D")));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), dof);
}

// The positions q0 (number or 1-D array) that decide the dof.
Eigen::VectorXd as_positions(py::handle h, const char* name) {
  if (is_number(h)) return Eigen::VectorXd::Constant(1, as_double(h, name));
  const DoubleArray a = as_array(h, name);
  if (a.ndim() > 1) throw InvalidInput(str(name, " must be a number or a 1-D array, got ", a.ndim(), "-D"));
  if (a.size() == 0) throw InvalidInput(str(name, " is empty"));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.size());
}

struct Sample {
  py::array t, q, qd, qdd, qddd;
};

// Output shape for times of shape `tshape`: tshape for 1 dof, tshape + (dof,) otherwise.
std::vector<py::ssize_t> out_shape(const DoubleArray& t, int dof) {
  std::vector<py::ssize_t> s(t.shape(), t.shape() + t.ndim());
  if (dof > 1) s.push_back(dof);
  return s;
}

void evaluate(const PiecewisePolynomial& pp, const DoubleArray& t, int max_derivative,
              double* const* outs) {
  const std::size_t n = static_cast<std::size_t>(t.size());
  if (n >= kReleaseGil) {
    py::gil_scoped_release release;
    pp.evaluate(t.data(), n, max_derivative, outs);
  } else {
    pp.evaluate(t.data(), n, max_derivative, outs);
  }
}

py::object call(const PiecewisePolynomial& pp, py::handle t_obj, int derivative) {
  if (derivative < 0 || derivative > PiecewisePolynomial::kMaxDerivative)
    throw InvalidInput(str("derivative=", derivative, " must be in [0, ",
                           PiecewisePolynomial::kMaxDerivative, "]"));
  double* outs[PiecewisePolynomial::kMaxDerivative + 1] = {};
  if (is_number(t_obj)) {
    const Eigen::VectorXd v = pp(as_double(t_obj, "t"), derivative);
    if (pp.dof() == 1) return py::float_(v[0]);
    return py::array_t<double>(v.size(), v.data());
  }
  const DoubleArray t = as_array(t_obj, "t");
  py::array_t<double> out = new_array(out_shape(t, pp.dof()));
  outs[derivative] = out.mutable_data();
  evaluate(pp, t, derivative, outs);
  return std::move(out);
}

// The times given, or n times evenly spaced on [t0, t1] (the last exactly t1).
DoubleArray sample_times(py::handle t_obj, int n, double t0, double t1) {
  if (!t_obj.is_none()) return as_array(t_obj, "t");
  if (n < 2) throw InvalidInput(str("n=", n, " must be at least 2"));
  DoubleArray t(n);
  double* p = t.mutable_data();
  const double step = (t1 - t0) / (n - 1);
  for (int i = 0; i < n - 1; ++i) p[i] = t0 + step * i;
  p[n - 1] = t1;
  return t;
}

Sample sample(const PiecewisePolynomial& pp, py::handle t_obj, int n) {
  const DoubleArray t = sample_times(t_obj, n, pp.t0(), pp.t1());
  const auto shape = out_shape(t, pp.dof());
  py::array_t<double> q = new_array(shape), qd = new_array(shape), qdd = new_array(shape),
                      qddd = new_array(shape);
  double* outs[PiecewisePolynomial::kMaxDerivative + 1] = {q.mutable_data(), qd.mutable_data(),
                                                          qdd.mutable_data(), qddd.mutable_data()};
  evaluate(pp, t, 3, outs);
  return Sample{t, q, qd, qdd, qddd};
}

// Derivatives 0..up_to in one pass, into new arrays or into the caller's `out` arrays
// (float64, C-contiguous, writeable, of the output shape), which are then returned.
py::tuple evaluate_up_to(const PiecewisePolynomial& pp, py::handle t_obj, int up_to, py::handle out_obj) {
  if (up_to < 0 || up_to > PiecewisePolynomial::kMaxDerivative)
    throw InvalidInput(str("up_to=", up_to, " must be in [0, ", PiecewisePolynomial::kMaxDerivative, "]"));
  const DoubleArray t = as_array(t_obj, "t");
  const auto shape = out_shape(t, pp.dof());
  py::tuple result(up_to + 1);
  double* outs[PiecewisePolynomial::kMaxDerivative + 1] = {};
  if (out_obj.is_none()) {
    for (int k = 0; k <= up_to; ++k) {
      py::array_t<double> a = new_array(shape);
      outs[k] = a.mutable_data();
      result[k] = a;
    }
  } else {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(out_obj);
    if (!PySequence_Check(out_obj.ptr()) || static_cast<int>(py::len(seq)) != up_to + 1)
      throw InvalidInput(str("out must be a sequence of ", up_to + 1, " arrays (derivatives 0..", up_to, ")"));
    for (int k = 0; k <= up_to; ++k) {
      py::object item = seq[k];
      auto a = py::array_t<double>::ensure(item);
      const bool ok = a && a.ptr() == item.ptr() && (a.flags() & py::array::c_style) && a.writeable() &&
                      std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()) == shape;
      if (!a) PyErr_Clear();
      if (!ok) throw InvalidInput(str("out[", k, "] must be a writeable C-contiguous float64 array of the output shape"));
      outs[k] = a.mutable_data();
      result[k] = a;
    }
  }
  evaluate(pp, t, up_to, outs);
  return result;
}

PiecewisePolynomial from_arrays(py::handle breaks_obj, py::handle coeffs_obj) {
  const DoubleArray b = as_array(breaks_obj, "breaks");
  const DoubleArray c = as_array(coeffs_obj, "coefficients");
  if (b.ndim() != 1) throw InvalidInput(str("breaks must be 1-D, got ", b.ndim(), "-D"));
  if (c.ndim() != 2 && c.ndim() != 3)
    throw InvalidInput(str("coefficients must have shape (pieces, degree+1) or (pieces, dof, degree+1), got ",
                           c.ndim(), "-D"));
  const int dof = c.ndim() == 3 ? static_cast<int>(c.shape(1)) : 1;
  const py::ssize_t width = c.shape(c.ndim() - 1);
  if (c.shape(0) != b.shape(0) - 1)
    throw InvalidInput(str("coefficients has ", c.shape(0), " pieces but breaks defines ", b.shape(0) - 1));
  if (width < 1 || width > PiecewisePolynomial::kMaxDegree + 1)
    throw InvalidInput(str("coefficients has ", width, " powers; 1 to ", PiecewisePolynomial::kMaxDegree + 1,
                           " are supported"));
  return PiecewisePolynomial(std::vector<double>(b.data(), b.data() + b.size()), dof,
                             static_cast<int>(width) - 1,
                             std::vector<double>(c.data(), c.data() + c.size()));
}

// Waypoint times (n,) and positions (n,) or (n, dof), viewed in place (float64 input is
// not copied).
struct Waypoints {
  DoubleArray t_arr, q_arr;
  Eigen::Map<const Eigen::VectorXd> t;
  Eigen::Map<const rvc::traj::RowMatrix> q;
  Waypoints(DoubleArray ta, DoubleArray qa)
      : t_arr(std::move(ta)), q_arr(std::move(qa)), t(t_arr.data(), t_arr.shape(0)),
        q(q_arr.data(), q_arr.shape(0), q_arr.ndim() == 2 ? q_arr.shape(1) : 1) {}
};

Waypoints as_waypoints(py::handle t_obj, py::handle q_obj) {
  DoubleArray t = as_array(t_obj, "t"), q = as_array(q_obj, "q");
  if (t.ndim() != 1) throw InvalidInput(str("t must be 1-D, got ", t.ndim(), "-D"));
  if (q.ndim() != 1 && q.ndim() != 2)
    throw InvalidInput(str("q must have shape (n,) or (n, dof), got ", q.ndim(), "-D"));
  if (q.shape(0) != t.shape(0))
    throw InvalidInput(str("q has ", q.shape(0), " waypoints but t has ", t.shape(0)));
  return Waypoints(std::move(t), std::move(q));
}

bool is_zero(const Eigen::VectorXd& v) { return (v.array() == 0.0).all(); }

PiecewisePolynomial cubic_spline(py::handle t_obj, py::handle q_obj, py::handle velocities, py::handle v0_obj,
                                 py::handle vn_obj, const std::string& method, py::handle a0_obj,
                                 py::handle an_obj, py::handle bc_obj) {
  using namespace rvc::traj;
  const Waypoints wp = as_waypoints(t_obj, q_obj);
  const auto& t = wp.t;
  const auto& q = wp.q;
  const Eigen::Index dof = q.cols();
  const Eigen::VectorXd v0 = as_vector(v0_obj, dof, "v0"), vn = as_vector(vn_obj, dof, "vn");
  const bool has_acc = !a0_obj.is_none() || !an_obj.is_none();
  const Eigen::VectorXd a0 = a0_obj.is_none() ? Eigen::VectorXd::Zero(dof) : as_vector(a0_obj, dof, "a0");
  const Eigen::VectorXd an = an_obj.is_none() ? Eigen::VectorXd::Zero(dof) : as_vector(an_obj, dof, "an");
  const std::string bc = bc_obj.is_none() ? "clamped" : py::cast<std::string>(bc_obj);
  if (method != "velocities" && method != "accelerations")
    throw InvalidInput(str("method='", method, "' must be 'velocities' or 'accelerations'"));
  if (bc != "clamped" && bc != "natural" && bc != "periodic")
    throw InvalidInput(str("bc='", bc, "' must be 'clamped', 'natural' or 'periodic'"));

  if (!velocities.is_none()) {
    if (bc != "clamped" || has_acc)
      throw InvalidInput("velocities= fixes every waypoint velocity: bc, a0 and an do not apply");
    if (py::isinstance<py::str>(velocities)) {
      if (py::cast<std::string>(velocities) != "heuristic")
        throw InvalidInput(str("velocities='", py::cast<std::string>(velocities),
                               "' must be 'heuristic' or an array"));
      return cubic_hermite(t, q, heuristic_velocities(t, q, v0, vn));
    }
    if (!is_zero(v0) || !is_zero(vn))
      throw InvalidInput("velocities= gives the end velocities too: leave v0 and vn at 0");
    const DoubleArray v = as_array(velocities, "velocities");
    if (v.size() != q.size() || (v.ndim() == 2 ? v.shape(1) : 1) != dof || v.ndim() > 2)
      throw InvalidInput(str("velocities must have the shape of q, (", q.rows(), dof > 1 ? str(", ", dof) : "",
                             ")"));
    return cubic_hermite(t, q, Eigen::Map<const RowMatrix>(v.data(), q.rows(), dof));
  }
  if (bc == "periodic") {
    if (has_acc || !is_zero(v0) || !is_zero(vn))
      throw InvalidInput("bc='periodic' wraps velocity and acceleration around: v0, vn, a0, an do not apply");
    return cubic_spline_periodic(t, q);
  }
  if (bc == "natural") {
    if (!is_zero(v0) || !is_zero(vn))
      throw InvalidInput("bc='natural' imposes the end accelerations (a0, an, default 0), not v0, vn");
    return cubic_spline_end_accelerations(t, q, a0, an);
  }
  if (has_acc) return cubic_spline_velocities_accelerations(t, q, v0, vn, a0, an);
  return method == "velocities" ? cubic_spline_velocities(t, q, v0, vn) : cubic_spline_accelerations(t, q, v0, vn);
}

Eigen::Vector3d as_point(py::handle h, const char* name) {
  const DoubleArray a = as_array(h, name);
  if (a.ndim() != 1 || a.shape(0) != 3) throw InvalidInput(str(name, " must have shape (3,)"));
  return Eigen::Vector3d(a.data()[0], a.data()[1], a.data()[2]);
}

Eigen::Matrix3d as_rotation(py::handle h, const char* name) {
  const DoubleArray a = as_array(h, name);
  if (a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3) throw InvalidInput(str(name, " must have shape (3, 3)"));
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data());
}

std::vector<py::ssize_t> with_tail(const DoubleArray& t, std::initializer_list<py::ssize_t> tail) {
  std::vector<py::ssize_t> s(t.shape(), t.shape() + t.ndim());
  s.insert(s.end(), tail);
  return s;
}

py::tuple path_evaluate(const rvc::traj::Path& path, py::handle s_obj, int up_to) {
  if (up_to < 0 || up_to > 3) throw InvalidInput(str("up_to=", up_to, " must be in [0, 3]"));
  const DoubleArray s = as_array(s_obj, "s");
  py::tuple result(up_to + 1);
  double* d[4] = {nullptr, nullptr, nullptr, nullptr};
  for (int k = 0; k <= up_to; ++k) {
    py::array_t<double> a = new_array(with_tail(s, {3}));
    d[k] = a.mutable_data();
    result[k] = a;
  }
  path.evaluate(s.data(), static_cast<std::size_t>(s.size()), d, nullptr);
  return result;
}

py::array path_frenet(const rvc::traj::Path& path, py::handle s_obj) {
  const DoubleArray s = as_array(s_obj, "s");
  py::array_t<double> f = new_array(with_tail(s, {3, 3}));
  double* d[4] = {nullptr, nullptr, nullptr, nullptr};
  path.evaluate(s.data(), static_cast<std::size_t>(s.size()), d, f.mutable_data());
  return std::move(f);
}

struct CartesianSample {
  py::array t, s, p, v, a, j, R, frenet;
};

CartesianSample cartesian_sample(const rvc::traj::CartesianTrajectory& ct, py::handle t_obj, int n) {
  const DoubleArray t = sample_times(t_obj, n, ct.timing().t0(), ct.timing().t1());
  const auto v3 = with_tail(t, {3}), m33 = with_tail(t, {3, 3});
  CartesianSample r{t, new_array(std::vector<py::ssize_t>(t.shape(), t.shape() + t.ndim())), new_array(v3),
                    new_array(v3), new_array(v3), new_array(v3), new_array(m33), new_array(m33)};
  auto ptr = [](py::array& a) { return static_cast<double*>(a.mutable_data()); };
  const std::size_t count = static_cast<std::size_t>(t.size());
  if (count >= kReleaseGil / 8) {
    py::gil_scoped_release release;
    ct.sample(t.data(), count, ptr(r.s), ptr(r.p), ptr(r.v), ptr(r.a), ptr(r.j), ptr(r.R), ptr(r.frenet));
  } else {
    ct.sample(t.data(), count, ptr(r.s), ptr(r.p), ptr(r.v), ptr(r.a), ptr(r.j), ptr(r.R), ptr(r.frenet));
  }
  return r;
}

py::array readonly(py::array a) {
  a.attr("flags").attr("writeable") = false;
  return a;
}

}  // namespace

void bind_traj(py::module_& m) {
  py::class_<Sample>(m, "Sample", "Samples of a trajectory: times and q, qd, qdd, qddd.")
      .def_readonly("t", &Sample::t, "Times, shape (N,).")
      .def_readonly("q", &Sample::q, "Position, shape (N,) for 1 dof, (N, dof) otherwise.")
      .def_readonly("qd", &Sample::qd, "Velocity.")
      .def_readonly("qdd", &Sample::qdd, "Acceleration.")
      .def_readonly("qddd", &Sample::qddd, "Jerk.");

  py::class_<PiecewisePolynomial>(m, "Trajectory", R"doc(
A piecewise polynomial joint-space trajectory (1..N dof, degree <= 7).

Piece k covers [breaks[k], breaks[k+1]] with q(t) = sum_j coefficients[k, axis, j] (t - breaks[k])^j.
Outside [t0, t1] the trajectory holds its end position with zero derivatives.
)doc")
      .def(py::init(&from_arrays), py::arg("breaks"), py::arg("coefficients"),
           "From breaks (n+1,) and coefficients (n, dof, degree+1) or (n, degree+1), ascending powers.")
      .def_property_readonly("dof", &PiecewisePolynomial::dof)
      .def_property_readonly("degree", &PiecewisePolynomial::degree)
      .def_property_readonly("pieces", &PiecewisePolynomial::pieces)
      .def_property_readonly("t0", &PiecewisePolynomial::t0)
      .def_property_readonly("t1", &PiecewisePolynomial::t1)
      .def_property_readonly("duration", &PiecewisePolynomial::duration)
      .def_property_readonly(
          "breaks",
          [](const PiecewisePolynomial& p) {
            return readonly(py::array_t<double>(p.breaks().size(), p.breaks().data()));
          },
          "Break times t_0 < ... < t_n, shape (n+1,).")
      .def_property_readonly(
          "coefficients",
          [](const PiecewisePolynomial& p) {
            std::vector<py::ssize_t> shape{p.pieces(), p.dof(), p.degree() + 1};
            return readonly(py::array_t<double>(shape, p.coefficients().data()));
          },
          "Coefficients, shape (pieces, dof, degree+1), ascending powers of (t - breaks[k]).")
      .def("__call__", &call, py::arg("t"), py::arg("derivative") = 0,
           "Derivative `derivative` (0 position .. 4 snap) at t (a number or an array of any shape).")
      .def("evaluate", &evaluate_up_to, py::arg("t"), py::kw_only(), py::arg("up_to") = 2,
           py::arg("out") = py::none(),
           "Derivatives 0..up_to at times t in one pass, as a tuple (q, qd, ...); with out=, written\n"
           "into those arrays (float64, C-contiguous, of the output shape) and returned.")
      .def("sample", &sample, py::arg("t") = py::none(), py::kw_only(), py::arg("n") = 501,
           "q, qd, qdd, qddd at times t (default: n times evenly spaced on [t0, t1]).")
      .def("shifted", &PiecewisePolynomial::shifted, py::arg("dt"), "The trajectory delayed by dt.")
      .def_static("concatenate", &PiecewisePolynomial::concatenate, py::arg("parts"),
                  "Joins trajectories end to end, shifting each to start where the previous ends.")
      .def_static("stack", &PiecewisePolynomial::stack, py::arg("axes"),
                  "Stacks trajectories on the same interval into one with the sum of their dofs.")
      .def(
          "plot",
          [](py::object self, py::args args, py::kwargs kwargs) {
            return py::module_::import("rvc.traj.plot").attr("plot_trajectory")(self, *args, **kwargs);
          },
          "Plots q, qd, qdd, qddd in four stacked axes (matplotlib) and returns the figure;\n"
          "arguments as rvc.traj.plot.plot_trajectory (n, fig=, label=, labels=, title=, breaks=).")
      .def("__repr__", [](const PiecewisePolynomial& p) {
        return str("Trajectory(dof=", p.dof(), ", degree=", p.degree(), ", pieces=", p.pieces(),
                   ", t0=", p.t0(), ", t1=", p.t1(), ")");
      });

  m.def(
      "polynomial",
      [](py::handle q0_obj, py::handle q1_obj, double t0, py::handle t1_obj, py::handle duration_obj,
         int order, py::handle v0, py::handle v1, py::handle a0, py::handle a1, py::handle j0,
         py::handle j1) {
        const auto t1 = as_optional(t1_obj, "t1"), duration = as_optional(duration_obj, "duration");
        if (t1.has_value() == duration.has_value())
          throw InvalidInput(t1 ? "polynomial: give t1 or duration, not both"
                                : "polynomial: give t1 or duration");
        if (duration && !(*duration > 0.0))
          throw InvalidInput(str("duration=", *duration, " must be positive"));
        rvc::traj::PolynomialEnd s, e;
        s.q = as_positions(q0_obj, "q0");
        const Eigen::Index dof = s.q.size();
        e.q = as_vector(q1_obj, dof, "q1");
        s.v = as_vector(v0, dof, "v0"), e.v = as_vector(v1, dof, "v1");
        s.a = as_vector(a0, dof, "a0"), e.a = as_vector(a1, dof, "a1");
        s.j = as_vector(j0, dof, "j0"), e.j = as_vector(j1, dof, "j1");
        return rvc::traj::polynomial(s, e, t0, t1 ? *t1 : t0 + *duration, order);
      },
      py::arg("q0"), py::arg("q1"), py::kw_only(), py::arg("t0") = 0.0, py::arg("t1") = py::none(),
      py::arg("duration") = py::none(), py::arg("order") = 5, py::arg("v0") = 0.0,
      py::arg("v1") = 0.0, py::arg("a0") = 0.0, py::arg("a1") = 0.0, py::arg("j0") = 0.0,
      py::arg("j1") = 0.0, R"doc(
Point-to-point polynomial of order 3, 5 or 7 on [t0, t1] (or [t0, t0 + duration]).

Order 3 meets positions and velocities, 5 also accelerations, 7 also jerks (B&M 2.1).
q0, q1 are numbers or arrays (one entry per dof); the derivatives are numbers or arrays.
)doc");

  m.def(
      "trapezoidal",
      [](py::handle q0_obj, py::handle q1_obj, double t0, py::handle duration, py::handle tc,
         py::handle amax, py::handle vmax, py::handle v0, py::handle v1) {
        rvc::traj::TrapezoidalRequest r;
        const Eigen::VectorXd q0 = as_positions(q0_obj, "q0");
        const Eigen::Index dof = q0.size();
        const Eigen::VectorXd q1 = as_vector(q1_obj, dof, "q1");
        r.duration = as_optional(duration, "duration");
        r.tc = as_optional(tc, "tc");
        if (!amax.is_none()) r.amax = as_vector(amax, dof, "amax");
        if (!vmax.is_none()) r.vmax = as_vector(vmax, dof, "vmax");
        r.v0 = as_vector(v0, dof, "v0");
        r.v1 = as_vector(v1, dof, "v1");
        return rvc::traj::trapezoidal(q0, q1, r, t0);
      },
      py::arg("q0"), py::arg("q1"), py::kw_only(), py::arg("t0") = 0.0,
      py::arg("duration") = py::none(), py::arg("tc") = py::none(), py::arg("amax") = py::none(),
      py::arg("vmax") = py::none(), py::arg("v0") = 0.0, py::arg("v1") = 0.0, R"doc(
Trapezoidal velocity profile from q0 to q1 starting at t0 (B&M 3.2, report 1.2).

Give exactly one of (duration, tc), (duration, amax), (duration, vmax), (amax, vmax);
v0, v1 are the end velocities. tc is the acceleration time; with duration, amax and vmax
are the acceleration and cruise velocity the profile uses; with (amax, vmax) it is the
minimum-time profile under those limits (triangular when vmax is not reached). For several
dof with (amax, vmax) all axes take the duration of the slowest. Infeasible requests raise
rvc.InfeasibleTrajectoryError naming the violated condition and the limiting value.
)doc");

  m.def(
      "multipoint_trapezoidal",
      [](py::handle q_obj, py::handle amax, py::handle vmax, py::handle v0, py::handle vn,
         bool heuristic, double t0) {
        const DoubleArray q = as_array(q_obj, "q");
        if (q.ndim() != 1 && q.ndim() != 2)
          throw InvalidInput(str("q must have shape (n,) or (n, dof), got ", q.ndim(), "-D"));
        const Eigen::Index n = q.shape(0), dof = q.ndim() == 2 ? q.shape(1) : 1;
        Eigen::MatrixXd Q = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic,
                                                           Eigen::RowMajor>>(q.data(), n, dof);
        return rvc::traj::multipoint_trapezoidal(Q, as_vector(amax, dof, "amax"),
                                                 as_vector(vmax, dof, "vmax"),
                                                 as_vector(v0, dof, "v0"),
                                                 as_vector(vn, dof, "vn"), heuristic, t0);
      },
      py::arg("q"), py::kw_only(), py::arg("amax"), py::arg("vmax"), py::arg("v0") = 0.0,
      py::arg("vn") = 0.0, py::arg("heuristic") = true, py::arg("t0") = 0.0, R"doc(
Trapezoidal segments through the waypoints q, shape (n,) or (n, dof) (report 1.2).

Waypoint velocities are zero, or with heuristic=True sign(dq) * vmax where the motion keeps
its direction and zero where it reverses; v0, vn are imposed at the ends. Each segment is
the minimum-time profile under amax, vmax, synchronised across axes. A heuristic velocity
that would make a segment infeasible is halved until it is feasible (down to zero).
)doc");

  m.def("cubic_spline", &cubic_spline, py::arg("t"), py::arg("q"), py::kw_only(),
        py::arg("velocities") = py::none(), py::arg("v0") = 0.0, py::arg("vn") = 0.0,
        py::arg("method") = "velocities", py::arg("a0") = py::none(), py::arg("an") = py::none(),
        py::arg("bc") = py::none(), R"doc(
Cubic spline through the waypoints (t, q), q of shape (n,) or (n, dof) (report 1.3, 1.4).

- velocities=array: the given waypoint velocities (Hermite pieces);
- velocities="heuristic": the report's Euler-approximation velocities, v0 and vn at the ends;
- default (bc="clamped"): continuous accelerations with end velocities v0, vn, solved on
  the velocities by the Thomas algorithm, or with method="accelerations" on the accelerations
  (the same curve); with a0 and/or an also the end accelerations (two free points are
  added in the first and last segments, B&M 4.4.4);
- bc="natural": end accelerations a0, an (default 0);
- bc="periodic": q[0] == q[-1], velocity and acceleration wrap around.
)doc");

  m.def(
      "smoothing_spline",
      [](py::handle t_obj, py::handle q_obj, double mu, py::handle weights, py::handle v0, py::handle vn) {
        const Waypoints wp = as_waypoints(t_obj, q_obj);
        const auto& t = wp.t;
  const auto& q = wp.q;
        Eigen::VectorXd w = Eigen::VectorXd::Ones(t.size());
        if (!weights.is_none()) {
          const DoubleArray a = as_array(weights, "weights");
          if (a.ndim() != 1 || a.shape(0) != t.size())
            throw InvalidInput(str("weights must have shape (", t.size(), ",)"));
          w = Eigen::Map<const Eigen::VectorXd>(a.data(), t.size());
        }
        const Eigen::Index dof = q.cols();
        if (t.size() >= kReleaseGil / 4) {
          const Eigen::VectorXd a = as_vector(v0, dof, "v0"), b = as_vector(vn, dof, "vn");
          py::gil_scoped_release release;
          return rvc::traj::smoothing_spline(t, q, mu, w, a, b);
        }
        return rvc::traj::smoothing_spline(t, q, mu, w, as_vector(v0, dof, "v0"), as_vector(vn, dof, "vn"));
      },
      py::arg("t"), py::arg("q"), py::kw_only(), py::arg("mu"), py::arg("weights") = py::none(),
      py::arg("v0") = 0.0, py::arg("vn") = 0.0, R"doc(
Smoothing cubic spline (B&M 4.4.5): minimises mu * sum w_k (q_k - s(t_k))^2 +
(1 - mu) * integral s''(t)^2 dt with s'(t_0) = v0, s'(t_n) = vn imposed.

A larger weight fits its point more closely; inf makes the spline pass through it, 0
ignores it. mu in (0, 1]: mu = 1 interpolates. O(n): one banded system.
)doc");

  using rvc::traj::CartesianTrajectory;
  using rvc::traj::Orientation;
  using rvc::traj::Path;
  using rvc::traj::Segment;
  py::class_<Path>(m, "Path", R"doc(
A 3-D path of lines and circular arcs parametrised by arc length s in [0, length].

Frenet frame: t = p', n = p''/|p''|, b = t x n. On a straight segment n is undefined: rvc
takes the normal of the nearest arc before it (else after it) made perpendicular to t; on
a path without arcs, the unit vector perpendicular to t closest to +z (+x when t is almost
vertical).
)doc")
      .def_property_readonly("length", &Path::length)
      .def_property_readonly(
          "starts", [](const Path& p) { return readonly(py::array_t<double>(p.starts().size(), p.starts().data())); },
          "Arc length at which each segment starts, then the length.")
      .def_property_readonly(
          "kinds",
          [](const Path& p) {
            std::vector<std::string> k;
            for (const auto& s : p.segments()) k.push_back(s.kind == Segment::Kind::Line ? "line" : "arc");
            return k;
          },
          "'line' or 'arc' per segment.")
      .def_property_readonly(
          "segments",
          [](const Path& p) {
            py::list out;
            auto vec = [](const Eigen::Vector3d& v) { return py::array_t<double>(3, v.data()); };
            for (const auto& s : p.segments()) {
              py::dict d;
              d["kind"] = s.kind == Segment::Kind::Line ? "line" : "arc";
              d["length"] = s.length;
              d["radius"] = s.radius;
              d["a"] = vec(s.a);
              d["e1"] = vec(s.e1);
              d["e2"] = vec(s.e2);
              d["n"] = vec(s.n);
              out.append(d);
            }
            return out;
          },
          "Per segment: kind, length and the geometry (line p(s) = a + s e1; arc p(s) = a + radius\n"
          "(cos(s/radius) e1 + sin(s/radius) e2) about the axis n).")
      .def("__len__", [](const Path& p) { return p.segments().size(); })
      .def("evaluate", &path_evaluate, py::arg("s"), py::kw_only(), py::arg("up_to") = 3,
           "The point and its first up_to derivatives in arc length at s, each of shape s.shape + (3,).")
      .def("frenet", &path_frenet, py::arg("s"), "Frenet frames [t n b] (as columns), shape s.shape + (3, 3).")
      .def("blended", &Path::blended, py::arg("radius"), "Corners between lines rounded by tangent arcs.")
      .def(
          "plot",
          [](py::object self, py::args args, py::kwargs kwargs) {
            return py::module_::import("rvc.traj.plot").attr("plot_path")(self, *args, **kwargs);
          },
          "3-D plot of the path, with Frenet frames (rvc.traj.plot.plot_path).")
      .def("__repr__", [](const Path& p) {
        return str("Path(segments=", p.segments().size(), ", length=", p.length(), ")");
      });

  auto one = [](Segment s) { return Path({std::move(s)}); };
  m.def(
      "line", [one](py::handle p0, py::handle p1) { return one(rvc::traj::line(as_point(p0, "p0"), as_point(p1, "p1"))); },
      py::arg("p0"), py::arg("p1"), "The straight path from p0 to p1.");
  m.def(
      "arc",
      [one](py::handle center, py::handle start, py::handle normal, double angle) {
        return one(
            rvc::traj::arc(as_point(center, "center"), as_point(start, "start"), as_point(normal, "normal"), angle));
      },
      py::kw_only(), py::arg("center"), py::arg("start"), py::arg("normal"), py::arg("angle"),
      "The circular arc about center from start, turning by angle (radians, right-hand rule about normal).");
  m.def(
      "arc_through",
      [one](py::handle p0, py::handle pm, py::handle p1) {
        return one(rvc::traj::arc_through(as_point(p0, "p0"), as_point(pm, "p_mid"), as_point(p1, "p1")));
      },
      py::arg("p0"), py::arg("p_mid"), py::arg("p1"), "The circular arc from p0 through p_mid to p1.");
  m.def(
      "compose",
      [](const std::vector<Path>& parts, py::handle blend_radius, double tolerance) {
        std::vector<Segment> segs;
        for (const auto& p : parts) segs.insert(segs.end(), p.segments().begin(), p.segments().end());
        Path path(std::move(segs), tolerance);
        return blend_radius.is_none() ? path : path.blended(as_double(blend_radius, "blend_radius"));
      },
      py::arg("parts"), py::kw_only(), py::arg("blend_radius") = py::none(), py::arg("tolerance") = 1e-9,
      "Joins paths end to start; a gap above tolerance raises rvc.InvalidInputError naming the segment.\n"
      "blend_radius rounds every corner between two lines with a tangent arc of that radius.");
  m.def(
      "sphere_path",
      [](py::handle center, double radius, py::handle points, double tolerance) {
        const DoubleArray a = as_array(points, "points");
        if (a.ndim() != 2 || a.shape(1) != 3) throw InvalidInput("points must have shape (n, 3)");
        std::vector<Eigen::Vector3d> pts;
        for (py::ssize_t i = 0; i < a.shape(0); ++i)
          pts.emplace_back(a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]);
        return rvc::traj::sphere_path(as_point(center, "center"), radius, pts, tolerance);
      },
      py::arg("center"), py::arg("radius"), py::arg("points"), py::kw_only(), py::arg("tolerance") = 1e-9, R"doc(
Geodesics (great-circle arcs) through points on the sphere, in order (report 1.6).

With orientation="normal" in rvc.traj.cartesian the end effector's z axis is the path's
principal normal, which on a great circle points to the centre (n = d^2 gamma / ds^2).
Points off the sphere (relative tolerance), coincident or antipodal neighbours raise
rvc.InvalidInputError with the reason.
)doc");

  py::class_<CartesianSample>(m, "CartesianSample", "Samples of a Cartesian trajectory.")
      .def_readonly("t", &CartesianSample::t, "Times, shape (N,).")
      .def_readonly("s", &CartesianSample::s, "Arc length s(t), shape (N,).")
      .def_readonly("p", &CartesianSample::p, "Position, (N, 3).")
      .def_readonly("v", &CartesianSample::v, "Velocity, (N, 3).")
      .def_readonly("a", &CartesianSample::a, "Acceleration, (N, 3).")
      .def_readonly("j", &CartesianSample::j, "Jerk, (N, 3).")
      .def_readonly("R", &CartesianSample::R, "Orientation, (N, 3, 3).")
      .def_readonly("frenet", &CartesianSample::frenet, "Frenet frames [t n b] as columns, (N, 3, 3).");

  py::class_<CartesianTrajectory>(m, "CartesianTrajectory", "A path followed with a timing law s(t).")
      .def_property_readonly("path", &CartesianTrajectory::path)
      .def_property_readonly("timing", &CartesianTrajectory::timing)
      .def_property_readonly("t0", [](const CartesianTrajectory& c) { return c.timing().t0(); })
      .def_property_readonly("t1", [](const CartesianTrajectory& c) { return c.timing().t1(); })
      .def_property_readonly("duration", [](const CartesianTrajectory& c) { return c.timing().duration(); })
      .def("sample", &cartesian_sample, py::arg("t") = py::none(), py::kw_only(), py::arg("n") = 501,
           "p, v, a, j, R and the Frenet frame at times t (default: n times on [t0, t1]).")
      .def(
          "plot",
          [](py::object self, py::args args, py::kwargs kwargs) {
            return py::module_::import("rvc.traj.plot").attr("plot_cartesian")(self, *args, **kwargs);
          },
          "Position, velocity, acceleration and jerk per axis against time (rvc.traj.plot.plot_cartesian).");

  m.def(
      "cartesian",
      [](const Path& path, const PiecewisePolynomial& timing, py::handle orientation) {
        Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity(), R1 = Eigen::Matrix3d::Identity();
        Orientation o;
        if (py::isinstance<py::str>(orientation)) {
          const std::string name = py::cast<std::string>(orientation);
          if (name == "frenet")
            o = Orientation::Frenet;
          else if (name == "normal")
            o = Orientation::Normal;
          else if (name == "constant")
            o = Orientation::Constant;
          else
            throw InvalidInput(str("orientation='", name,
                                   "' must be 'frenet', 'normal', 'constant', a 3x3 rotation or a pair (R0, R1)"));
        } else if (py::isinstance<py::tuple>(orientation) || py::isinstance<py::list>(orientation)) {
          const py::sequence seq = py::reinterpret_borrow<py::sequence>(orientation);
          if (py::len(seq) != 2) throw InvalidInput("orientation=(R0, R1) needs exactly two rotations");
          R0 = as_rotation(seq[0], "R0");
          R1 = as_rotation(seq[1], "R1");
          o = Orientation::Slerp;
        } else {
          R0 = as_rotation(orientation, "orientation");
          o = Orientation::Constant;
        }
        return CartesianTrajectory(path, timing, o, R0, R1);
      },
      py::arg("path"), py::arg("timing"), py::kw_only(), py::arg("orientation") = "frenet", R"doc(
A Cartesian trajectory: `path` followed with the timing law `timing` (a 1-dof Trajectory
from s = 0 to s = path.length, for example traj.trapezoidal(0, path.length, ...)).

orientation: "frenet" (R = [t n b]), "normal" (x along t, z along n), a 3x3 rotation
(constant), or a pair (R0, R1): slerp from R0 to R1 with the fraction s / length.
)doc");

  m.def("concatenate", &PiecewisePolynomial::concatenate, py::arg("parts"),
        "Joins trajectories end to end, shifting each to start where the previous ends.");
}
