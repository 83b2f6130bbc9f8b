// Bindings of rvc/traj/piecewise_polynomial.hpp: Trajectory, its samples and evaluation.
#include "rvc/traj/piecewise_polynomial.hpp"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include <limits>
#include <variant>

#include "../common/buffer_pool.hpp"
#include "traj.hpp"

namespace rvc::bindings {

using traj::PiecewisePolynomial;
using Arrays = py::typing::Tuple<py::array_t<double>, py::ellipsis>;

py::array_t<double> new_array(const std::vector<py::ssize_t>& shape) { return pooled_array<double>(shape); }

namespace {

constexpr int kNpyAligned = 0x0100;  // NPY_ARRAY_ALIGNED

/// An ndarray itself, not a subclass (np.matrix, a masked array).
bool is_plain_ndarray(py::handle h) {
  static PyTypeObject* const ndarray = Py_TYPE(py::array_t<double>(0).ptr());
  return Py_TYPE(h.ptr()) == ndarray;
}

}  // namespace

std::string sample_repr(const char* name, const py::array_t<double>& t) {
  const py::ssize_t n = t.size();
  return str(name, "(n=", n, n ? str(", t=[", t.data()[0], ", ", t.data()[n - 1], "]") : "", ")");
}

Eigen::VectorXd as_positions(const ArrayLike& x, const char* name) {
  if (is_number(x.h)) return Eigen::VectorXd::Constant(1, as_double(x.h, name));
  const DoubleArray a = as_array(x, name);
  if (a.ndim() > 1) throw InvalidInput(str(name, " must be a number or a 1-D array, got ", a.ndim(), "-D"));
  if (a.size() == 0) throw InvalidInput(str(name, " is empty"));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.size());
}

DoubleArray sample_times(const std::optional<ArrayLike>& t, const Integer& n_obj, double t0, double t1,
                         double bytes_per_sample) {
  if (t && !t->h.is_none()) return as_array(*t, "t");
  const long long n = as_int(n_obj, "n", 2, std::numeric_limits<py::ssize_t>::max() / 64);
  check_allocation(static_cast<double>(n) * bytes_per_sample, str("sample(n=", n, ")"));
  DoubleArray out(n);
  double* p = out.mutable_data();
  const double step = (t1 - t0) / (n - 1);
  for (long long i = 0; i < n - 1; ++i) p[i] = t0 + step * static_cast<double>(i);
  p[n - 1] = t1;
  return out;
}

std::vector<py::ssize_t> with_tail(const DoubleArray& t, std::initializer_list<py::ssize_t> tail) {
  std::vector<py::ssize_t> s(t.shape(), t.shape() + t.ndim());
  s.insert(s.end(), tail);
  return s;
}

namespace {

struct Sample {
  py::array_t<double> t, q, qd, qdd, qddd;
};

// Output shape for times of shape `tshape`: tshape for 1 dof, tshape + (dof,) otherwise.
std::vector<py::ssize_t> out_shape(const DoubleArray& t, int dof) {
  std::vector<py::ssize_t> s(t.shape(), t.shape() + t.ndim());
  if (dof > 1) s.push_back(dof);
  return s;
}

// `given`: the outputs are the caller's arrays (already mapped), which non-temporal stores
// fill faster once they outgrow the cache.
void evaluate(const PiecewisePolynomial& pp, const DoubleArray& t, int max_derivative, double* const* outs,
              bool given = false) {
  const std::size_t n = static_cast<std::size_t>(t.size());
  constexpr std::size_t kStreamBytes = std::size_t{64} << 20;
  const bool stream = given && n * sizeof(double) * (max_derivative + 1) >= kStreamBytes;
  if (n >= kReleaseGil) {
    py::gil_scoped_release release;
    pp.evaluate(t.data(), n, max_derivative, outs, stream);
  } else {
    pp.evaluate(t.data(), n, max_derivative, outs, stream);
  }
}

std::variant<double, py::array_t<double>> call(const PiecewisePolynomial& pp, const ArrayLike& t_obj,
                                               const Integer& derivative_obj) {
  const int derivative = static_cast<int>(as_int(derivative_obj, "derivative", 0, PiecewisePolynomial::kMaxDerivative));
  double* outs[PiecewisePolynomial::kMaxDerivative + 1] = {};
  if (is_number(t_obj.h)) {
    const Eigen::VectorXd v = pp(as_double(t_obj.h, "t"), derivative);
    if (pp.dof() == 1) return v[0];
    return py::array_t<double>(v.size(), v.data());
  }
  const DoubleArray t = as_array(t_obj, "t");
  py::array_t<double> out = new_array(out_shape(t, pp.dof()));
  outs[derivative] = out.mutable_data();
  evaluate(pp, t, derivative, outs);
  return out;
}

Sample sample(const PiecewisePolynomial& pp, const std::optional<ArrayLike>& t_obj, const Integer& n) {
  const DoubleArray t = sample_times(t_obj, n, pp.t0(), pp.t1(), 8.0 * (1 + 4 * pp.dof()));
  const auto shape = out_shape(t, pp.dof());
  py::array_t<double> q = new_array(shape), qd = new_array(shape), qdd = new_array(shape), qddd = new_array(shape);
  double* outs[PiecewisePolynomial::kMaxDerivative + 1] = {q.mutable_data(), qd.mutable_data(), qdd.mutable_data(),
                                                           qddd.mutable_data()};
  evaluate(pp, t, 3, outs);
  return Sample{t, q, qd, qdd, qddd};
}

// Derivatives 0..up_to in one pass, into new arrays or into the caller's `out` arrays
// (float64, C-contiguous, writeable, of the output shape), which are then returned.
Arrays evaluate_up_to(const PiecewisePolynomial& pp, const ArrayLike& t_obj, const Integer& up_to_obj,
                      const std::optional<ArrayList>& out_obj) {
  const int up_to = static_cast<int>(as_int(up_to_obj, "up_to", 0, PiecewisePolynomial::kMaxDerivative));
  const DoubleArray t = as_array(t_obj, "t");
  const auto shape = out_shape(t, pp.dof());
  py::tuple result(up_to + 1);
  double* outs[PiecewisePolynomial::kMaxDerivative + 1] = {};
  if (!out_obj || out_obj->h.is_none()) {
    for (int k = 0; k <= up_to; ++k) {
      py::array_t<double> a = new_array(shape);
      outs[k] = a.mutable_data();
      result[k] = a;
    }
  } else {
    const py::handle h = out_obj->h;
    if (!PySequence_Check(h.ptr()) || PySequence_Size(h.ptr()) != up_to + 1) {
      PyErr_Clear();
      throw InvalidInput(str("out must be a sequence of ", up_to + 1, " arrays (derivatives 0..", up_to, ")"));
    }
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(h);
    for (int k = 0; k <= up_to; ++k) {
      py::object item = seq[k];
      // Checked as it is, never converted: a converted copy would not be the caller's array
      // (and converting arbitrary contents can itself fail).
      // An ndarray itself (not a subclass such as a masked array), of native float64, aligned.
      const bool is_double = py::array_t<double>::check_(item) && is_plain_ndarray(item) &&
                             (py::reinterpret_borrow<py::array>(item).flags() & kNpyAligned);
      auto a = is_double ? py::reinterpret_borrow<py::array_t<double>>(item) : py::array_t<double>();
      const bool ok = is_double && (a.flags() & py::array::c_style) && a.writeable() &&
                      std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()) == shape;
      if (!ok)
        throw InvalidInput(str("out[", k, "] must be a writeable C-contiguous float64 array of the output shape"));
      outs[k] = a.mutable_data();
      result[k] = a;
    }
    // The outputs are written in one pass: they must not share memory with each other or
    // with the times.
    const std::size_t bytes = static_cast<std::size_t>(t.size()) * pp.dof() * sizeof(double);
    auto overlaps = [bytes](const void* a, const void* b, std::size_t b_bytes) {
      const auto* x = static_cast<const char*>(a);
      const auto* y = static_cast<const char*>(b);
      return bytes > 0 && b_bytes > 0 && x < y + b_bytes && y < x + bytes;
    };
    for (int k = 0; k <= up_to; ++k) {
      if (overlaps(outs[k], t.data(), static_cast<std::size_t>(t.size()) * sizeof(double)))
        throw InvalidInput(str("out[", k, "] shares memory with t; give separate output arrays"));
      for (int j = 0; j < k; ++j)
        if (overlaps(outs[k], outs[j], bytes))
          throw InvalidInput(str("out[", k, "] shares memory with out[", j, "]; give one array per derivative"));
    }
  }
  evaluate(pp, t, up_to, outs, out_obj && !out_obj->h.is_none());
  return py::reinterpret_borrow<Arrays>(result);
}

PiecewisePolynomial from_arrays(const ArrayLike& breaks_obj, const ArrayLike& coeffs_obj) {
  const DoubleArray b = as_array(breaks_obj, "breaks");
  const DoubleArray c = as_array(coeffs_obj, "coefficients");
  if (b.ndim() != 1) throw InvalidInput(str("breaks must be 1-D, got ", b.ndim(), "-D"));
  if (c.ndim() != 2 && c.ndim() != 3)
    throw InvalidInput(
        str("coefficients must have shape (pieces, degree+1) or (pieces, dof, degree+1), got ", c.ndim(), "-D"));
  const int dof = c.ndim() == 3 ? static_cast<int>(c.shape(1)) : 1;
  const py::ssize_t width = c.shape(c.ndim() - 1);
  if (c.shape(0) != b.shape(0) - 1)
    throw InvalidInput(str("coefficients has ", c.shape(0), " pieces but breaks defines ", b.shape(0) - 1));
  if (width < 1 || width > PiecewisePolynomial::kMaxDegree + 1)
    throw InvalidInput(
        str("coefficients has ", width, " powers; 1 to ", PiecewisePolynomial::kMaxDegree + 1, " are supported"));
  return PiecewisePolynomial(std::vector<double>(b.data(), b.data() + b.size()), dof, static_cast<int>(width) - 1,
                             std::vector<double>(c.data(), c.data() + c.size()));
}

}  // namespace

void bind_piecewise_polynomial(py::module_& m) {
  py::class_<Sample>(m, "Sample", "Samples of a trajectory: times and q, qd, qdd, qddd.")
      .def_readonly("t", &Sample::t, "Times, shape (N,).")
      .def_readonly("q", &Sample::q, "Position, shape (N,) for 1 dof, (N, dof) otherwise.")
      .def_readonly("qd", &Sample::qd, "Velocity.")
      .def_readonly("qdd", &Sample::qdd, "Acceleration.")
      .def_readonly("qddd", &Sample::qddd, "Jerk.")
      .def("__repr__", [](const Sample& s) {
        const py::ssize_t n = s.t.size();
        const py::ssize_t dof = s.q.ndim() > s.t.ndim() ? s.q.shape(s.q.ndim() - 1) : 1;
        return str("Sample(n=", n, ", dof=", dof, n ? str(", t=[", s.t.data()[0], ", ", s.t.data()[n - 1], "]") : "",
                   ")");
      });

  py::class_<PiecewisePolynomial>(m, "Trajectory", R"doc(
A piecewise polynomial joint-space trajectory (1..N dof, degree <= 7).

Piece k covers [breaks[k], breaks[k+1]] with q(t) = sum_j coefficients[k, axis, j] (t - breaks[k])^j.
Outside [t0, t1] the trajectory holds its end position with zero derivatives. Breaks are
strictly increasing and lie within +-1e15 s, except that a trajectory of zero duration (two
equal breaks, one piece: a constant position) is allowed.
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
      .def(py::pickle(
          [](const PiecewisePolynomial& p) {
            std::vector<py::ssize_t> shape{p.pieces(), p.dof(), p.degree() + 1};
            return py::make_tuple(py::array_t<double>(p.breaks().size(), p.breaks().data()),
                                  py::array_t<double>(shape, p.coefficients().data()));
          },
          [](const py::tuple& t) {
            if (t.size() != 2)
              throw InvalidInput(str("cannot unpickle Trajectory: its state has ", t.size(), " entries, 2 expected"));
            return from_arrays(ArrayLike{py::reinterpret_borrow<py::object>(t[0])},
                               ArrayLike{py::reinterpret_borrow<py::object>(t[1])});
          }))
      .def("__call__", &call, py::arg("t"), py::arg("derivative") = 0,
           "Derivative `derivative` (0 position .. 4 snap) at t (a number or an array of any shape).")
      .def("evaluate", &evaluate_up_to, py::arg("t"), py::kw_only(), py::arg("up_to") = 2, py::arg("out") = py::none(),
           "Derivatives 0..up_to at times t in one pass, as a tuple (q, qd, ...); with out=, written\n"
           "into those arrays (float64, C-contiguous, of the output shape) and returned.")
      .def("sample", &sample, py::arg("t") = py::none(), py::kw_only(), py::arg("n") = 501,
           "q, qd, qdd, qddd at times t (default: n times evenly spaced on [t0, t1]).")
      .def(
          "shifted", [](const PiecewisePolynomial& p, const Number& dt) { return p.shifted(as_double(dt, "dt")); },
          py::arg("dt"), "The trajectory delayed by dt.")
      .def_static("concatenate", &PiecewisePolynomial::concatenate, py::arg("parts"),
                  "Joins trajectories end to end, shifting each to start where the previous ends.")
      .def_static("stack", &PiecewisePolynomial::stack, py::arg("axes"),
                  "Stacks trajectories on the same interval into one with the sum of their dofs.")
      .def(
          "plot",
          [](py::object self, py::args args, py::kwargs kwargs) {
            return call_plot("rvc.traj.plot", "plot_trajectory", self, args, kwargs);
          },
          "Plots q, qd, qdd, qddd in four stacked axes (matplotlib) and returns the figure;\n"
          "arguments as rvc.traj.plot.plot_trajectory (n, fig=, label=, labels=, title=, breaks=, unit=).")
      .def("__repr__", [](const PiecewisePolynomial& p) {
        return str("Trajectory(dof=", p.dof(), ", degree=", p.degree(), ", pieces=", p.pieces(), ", t0=", p.t0(),
                   ", t1=", p.t1(), ")");
      });

  m.def("concatenate", &PiecewisePolynomial::concatenate, py::arg("parts"),
        "Joins trajectories end to end, shifting each to start where the previous ends.");
}

}  // namespace rvc::bindings
