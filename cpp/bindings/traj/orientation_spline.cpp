// Bindings of rvc/traj/orientation_spline.hpp: rotations through waypoints.
#include "rvc/traj/orientation_spline.hpp"

#include <pybind11/stl.h>

#include <cmath>

#include "traj.hpp"

namespace rvc::bindings {

namespace {

using traj::OrientationMethod;
using traj::OrientationSpline;

constexpr double kRotationTolerance = 1e-6;

struct OrientationSample {
  py::array_t<double> t, R, w, dw;
};

/// Rotations (n, 3, 3) or unit quaternions (n, 4) in the order (x, y, z, w), checked.
std::vector<Eigen::Quaterniond> as_rotations(const ArrayLike& obj) {
  const DoubleArray a = as_array(obj, "rotations");
  const bool matrices = a.ndim() == 3 && a.shape(1) == 3 && a.shape(2) == 3;
  const bool quaternions = a.ndim() == 2 && a.shape(1) == 4;
  if (!matrices && !quaternions)
    throw InvalidInput(
        str("rotations must have shape (n, 3, 3) (matrices) or (n, 4) (quaternions x, y, z, w), got ", shape_of(a)));
  std::vector<Eigen::Quaterniond> q;
  const double* d = a.data();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    if (matrices) {
      const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d + 9 * i);
      if (!R.allFinite()) throw InvalidInput(str("rotations[", i, "] is not finite"));
      const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
      if (err > kRotationTolerance || R.determinant() < 0)
        throw InvalidInput(str("rotations[", i, "] is not a rotation: |R^T R - I| = ", err,
                               ", det R = ", R.determinant(), " (tolerance ", kRotationTolerance, ")"));
      q.emplace_back(R);
    } else {
      const Eigen::Quaterniond v(d[4 * i + 3], d[4 * i], d[4 * i + 1], d[4 * i + 2]);
      const double norm = v.norm();
      if (!std::isfinite(norm) || std::abs(norm - 1.0) > kRotationTolerance)
        throw InvalidInput(str("rotations[", i, "] is not a unit quaternion: its norm is ", norm, " (tolerance ",
                               kRotationTolerance, ")"));
      q.push_back(v);
    }
  }
  return q;
}

std::optional<Eigen::Vector3d> as_rate(const std::optional<ArrayLike>& x, const char* name) {
  if (!x || x->h.is_none()) return std::nullopt;
  return as_point(*x, name);
}

OrientationMethod as_method(const std::string& name) {
  if (name == "cubic") return OrientationMethod::Cubic;
  if (name == "squad") return OrientationMethod::Squad;
  if (name == "slerp") return OrientationMethod::Slerp;
  throw InvalidInput(str("method='", name, "' must be 'cubic', 'squad' or 'slerp'"));
}

const char* method_name(OrientationMethod m) {
  return m == OrientationMethod::Cubic ? "cubic" : m == OrientationMethod::Squad ? "squad" : "slerp";
}

OrientationSample sample(const OrientationSpline& sp, const std::optional<ArrayLike>& t_obj, const Integer& n) {
  const DoubleArray t = sample_times(t_obj, n, sp.t0(), sp.t1(), 8.0 * (1 + 9 + 3 + 3));
  OrientationSample r{t, new_array(with_tail(t, {3, 3})), new_array(with_tail(t, {3})), new_array(with_tail(t, {3}))};
  const std::size_t count = static_cast<std::size_t>(t.size());
  auto run = [&] { sp.sample(t.data(), count, r.R.mutable_data(), r.w.mutable_data(), r.dw.mutable_data()); };
  run_released_if(count >= kReleaseGil / 8, run);
  return r;
}

}  // namespace

void bind_orientation_spline(py::module_& m) {
  py::class_<OrientationSample>(m, "OrientationSample", "Samples of an orientation spline.")
      .def_readonly("t", &OrientationSample::t, "Times, shape (N,).")
      .def_readonly("R", &OrientationSample::R, "Rotations, (N, 3, 3).")
      .def_readonly("w", &OrientationSample::w, "Angular velocity in the base frame (dR/dt = [w]x R), (N, 3).")
      .def_readonly("dw", &OrientationSample::dw, "Angular acceleration dw/dt, (N, 3).")
      .def("__repr__", [](const OrientationSample& s) { return sample_repr("OrientationSample", s.t); });

  py::class_<OrientationSpline>(m, "OrientationSpline", "A rotation R(t) through waypoint rotations.")
      .def_property_readonly("t0", &OrientationSpline::t0)
      .def_property_readonly("t1", &OrientationSpline::t1)
      .def_property_readonly("duration", [](const OrientationSpline& s) { return s.t1() - s.t0(); })
      .def_property_readonly("method", [](const OrientationSpline& s) { return method_name(s.method()); })
      .def_property_readonly(
          "times", [](const OrientationSpline& s) { return py::array_t<double>(s.times().size(), s.times().data()); },
          "The waypoint times.")
      .def_property_readonly(
          "quaternions",
          [](const OrientationSpline& s) {
            py::array_t<double> q({static_cast<py::ssize_t>(s.rotations().size()), py::ssize_t{4}});
            for (std::size_t i = 0; i < s.rotations().size(); ++i) {
              const auto& r = s.rotations()[i];
              double* d = q.mutable_data(static_cast<py::ssize_t>(i));
              d[0] = r.x(), d[1] = r.y(), d[2] = r.z(), d[3] = r.w();
            }
            return q;
          },
          "The waypoint rotations as unit quaternions (x, y, z, w), each in the hemisphere of the one before.")
      .def("sample", &sample, py::arg("t") = py::none(), py::kw_only(), py::arg("n") = 501,
           "R, w and dw at times t (default: n times on [t0, t1]).")
      .def("__repr__", [](const OrientationSpline& s) {
        return str("OrientationSpline(method='", method_name(s.method()), "', waypoints=", s.times().size(),
                   ", t0=", s.t0(), ", t1=", s.t1(), ")");
      });

  m.def(
      "orientation_spline",
      [](const ArrayLike& times, const ArrayLike& rotations, const std::string& method,
         const std::optional<ArrayLike>& w0, const std::optional<ArrayLike>& w1) {
        const DoubleArray t = as_array(times, "times");
        if (t.ndim() != 1) throw InvalidInput(str("times must have shape (n,), got ", shape_of(t)));
        std::vector<Eigen::Quaterniond> q = as_rotations(rotations);
        if (static_cast<py::ssize_t>(q.size()) != t.shape(0))
          throw InvalidInput(str("got ", t.shape(0), " times but ", q.size(), " rotations"));
        const OrientationMethod m = as_method(method);
        std::vector<double> tv(t.data(), t.data() + t.shape(0));
        const auto a = as_rate(w0, "w0"), b = as_rate(w1, "w1");
        py::gil_scoped_release release;
        return OrientationSpline(std::move(tv), std::move(q), m, a, b);
      },
      py::arg("times"), py::arg("rotations"), py::kw_only(), py::arg("method") = "cubic", py::arg("w0") = py::none(),
      py::arg("w1") = py::none(), R"doc(
A smooth rotation R(t) through waypoint rotations at strictly increasing times.

rotations: (n, 3, 3) rotation matrices or (n, 4) unit quaternions in the order (x, y, z, w)
(scipy's and ROS's order); each is checked to 1e-6.

method:
  - "cubic" (default): on each interval R(t) = R_i Exp(theta(t)) with theta a cubic in the
    tangent space; the knot angular velocities make the angular acceleration continuous (C2
    on SO(3)). They solve a block-tridiagonal system, nonlinear through the derivative of
    the right Jacobian, by Newton's method (Park & Ravani's construction). Where steps near
    pi meet short intervals no such spline may exist: rvc.InvalidInputError then names the
    largest step (add waypoints, lengthen the intervals, or use "squad").
  - "squad": Shoemake's spherical quadrangle interpolation, C1: its inner control points are
    chosen for unequal intervals so that the angular velocity is continuous, at waypoint i
    the body angular velocity (Log(R_{i-1}^T R_i) + Log(R_i^T R_{i+1})) / (t_{i+1} - t_{i-1}).
  - "slerp": the geodesic between consecutive waypoints at constant angular velocity (C0).

w0, w1: angular velocities (rad/s, base frame) at t0 and t1. Without them "cubic" takes zero
angular acceleration at the ends (natural) and "squad" its end control points at the
waypoints; "slerp" accepts neither. For "squad" an end rate must leave its control point
within pi/2 of the waypoint (where its slerps stay continuous): a faster one is refused.

The result's sample(t) gives R (N, 3, 3), w (N, 3) the angular velocity in the base frame
(dR/dt = [w]x R, the frame of a Jacobian's angular rows) and dw (N, 3), all exact (no
differences). Outside [t0, t1] R holds its end value with w = dw = 0. Consecutive
rotations pi apart (the geodesic is not unique) and non-rotations raise rvc.InvalidInputError.
)doc");
}

}  // namespace rvc::bindings
