// Bindings of rvc/traj/path.hpp: paths of lines and arcs, geodesics on a sphere, and
// Cartesian trajectories (a path with a timing law).
#include "rvc/traj/path.hpp"

#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include "traj.hpp"

namespace rvc::bindings {

namespace {

using traj::CartesianTrajectory;
using traj::Orientation;
using traj::Path;
using traj::Segment;
using Arrays = py::typing::Tuple<py::array_t<double>, py::ellipsis>;

Arrays path_evaluate(const Path& path, const ArrayLike& s_obj, const Integer& up_to_obj) {
  const int up_to = static_cast<int>(as_int(up_to_obj, "up_to", 0, 3));
  const DoubleArray s = as_array(s_obj, "s");
  py::tuple result(up_to + 1);
  double* d[4] = {nullptr, nullptr, nullptr, nullptr};
  for (int k = 0; k <= up_to; ++k) {
    py::array_t<double> a = new_array(with_tail(s, {3}));
    d[k] = a.mutable_data();
    result[k] = a;
  }
  path.evaluate(s.data(), static_cast<std::size_t>(s.size()), d, nullptr);
  return py::reinterpret_borrow<Arrays>(result);
}

py::array_t<double> path_frenet(const Path& path, const ArrayLike& s_obj) {
  const DoubleArray s = as_array(s_obj, "s");
  py::array_t<double> f = new_array(with_tail(s, {3, 3}));
  double* d[4] = {nullptr, nullptr, nullptr, nullptr};
  path.evaluate(s.data(), static_cast<std::size_t>(s.size()), d, f.mutable_data());
  return f;
}

struct CartesianSample {
  py::array_t<double> t, s, p, v, a, j, R, frenet, w, dw;
};

CartesianSample cartesian_sample(const CartesianTrajectory& ct, const std::optional<ArrayLike>& t_obj,
                                 const Integer& n) {
  // t, s, sd, sdd, p, v, a (3 each), R (9)
  const DoubleArray t = sample_times(t_obj, n, ct.timing().t0(), ct.timing().t1(), 8.0 * (2 + 6 * 3 + 2 * 9));
  const auto v3 = with_tail(t, {3}), m33 = with_tail(t, {3, 3});
  CartesianSample r{t,
                    new_array(std::vector<py::ssize_t>(t.shape(), t.shape() + t.ndim())),
                    new_array(v3),
                    new_array(v3),
                    new_array(v3),
                    new_array(v3),
                    new_array(m33),
                    new_array(m33),
                    new_array(v3),
                    new_array(v3)};
  // The output pointers are taken with the GIL held.
  double* const out[9] = {r.s.mutable_data(),      r.p.mutable_data(), r.v.mutable_data(),
                          r.a.mutable_data(),      r.j.mutable_data(), r.R.mutable_data(),
                          r.frenet.mutable_data(), r.w.mutable_data(), r.dw.mutable_data()};
  const double* const times = t.data();
  const std::size_t count = static_cast<std::size_t>(t.size());
  auto run = [&] { ct.sample(times, count, out[0], out[1], out[2], out[3], out[4], out[5], out[6], out[7], out[8]); };
  run_released_if(count >= kReleaseGil / 8, run);
  return r;
}

CartesianTrajectory cartesian(const Path& path, const traj::PiecewisePolynomial& timing, const ArrayLike& orientation) {
  Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity(), R1 = Eigen::Matrix3d::Identity();
  Orientation o;
  const py::handle h = orientation.h;
  if (py::isinstance<traj::OrientationSpline>(h))
    return CartesianTrajectory(path, timing, h.cast<traj::OrientationSpline>());
  if (py::isinstance<py::str>(h)) {
    const std::string name = py::cast<std::string>(h);
    if (name == "frenet")
      o = Orientation::Frenet;
    else if (name == "normal")
      o = Orientation::Normal;
    else if (name == "constant")
      o = Orientation::Constant;
    else
      throw InvalidInput(
          str("orientation='", name,
              "' must be 'frenet', 'normal', 'constant', a 3x3 rotation, a pair (R0, R1) or an OrientationSpline"));
  } else if (py::isinstance<py::tuple>(h) || py::isinstance<py::list>(h)) {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(h);
    if (py::len(seq) != 2) throw InvalidInput("orientation=(R0, R1) needs exactly two rotations");
    R0 = as_matrix3(seq[0], "R0");
    R1 = as_matrix3(seq[1], "R1");
    o = Orientation::Slerp;
  } else {
    R0 = as_matrix3(h, "orientation");
    o = Orientation::Constant;
  }
  return CartesianTrajectory(path, timing, o, R0, R1);
}

const char* kind_name(const Segment& s) { return s.kind == Segment::Kind::Line ? "line" : "arc"; }

}  // namespace

void bind_path(py::module_& m) {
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
            for (const auto& s : p.segments()) k.emplace_back(kind_name(s));
            return k;
          },
          "'line' or 'arc' per segment.")
      .def_property_readonly(
          "segments",
          [](const Path& p) {
            py::typing::List<py::typing::Dict<py::str, py::object>> out;
            auto vec = [](const Eigen::Vector3d& v) { return py::array_t<double>(3, v.data()); };
            for (const auto& s : p.segments()) {
              py::dict d;
              d["kind"] = kind_name(s);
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
            return call_plot("rvc.traj.plot", "plot_path", self, args, kwargs);
          },
          "3-D plot of the path, with Frenet frames (rvc.traj.plot.plot_path).")
      .def("__repr__",
           [](const Path& p) { return str("Path(segments=", p.segments().size(), ", length=", p.length(), ")"); });

  auto one = [](Segment s) { return Path({std::move(s)}); };
  m.def(
      "line",
      [one](const ArrayLike& p0, const ArrayLike& p1) {
        return one(traj::line(as_point(p0, "p0"), as_point(p1, "p1")));
      },
      py::arg("p0"), py::arg("p1"), "The straight path from p0 to p1.");
  m.def(
      "arc",
      [one](const ArrayLike& center, const ArrayLike& start, const ArrayLike& normal, const Number& angle_obj) {
        const double angle = as_double(angle_obj, "angle");
        return one(traj::arc(as_point(center, "center"), as_point(start, "start"), as_point(normal, "normal"), angle));
      },
      py::kw_only(), py::arg("center"), py::arg("start"), py::arg("normal"), py::arg("angle"),
      "The circular arc about center from start, turning by angle (radians, right-hand rule about normal).");
  m.def(
      "arc_through",
      [one](const ArrayLike& p0, const ArrayLike& pm, const ArrayLike& p1) {
        return one(traj::arc_through(as_point(p0, "p0"), as_point(pm, "p_mid"), as_point(p1, "p1")));
      },
      py::arg("p0"), py::arg("p_mid"), py::arg("p1"), "The circular arc from p0 through p_mid to p1.");
  m.def(
      "compose",
      [](const std::vector<Path>& parts, const std::optional<Number>& blend_radius, const Number& tolerance_obj) {
        const double tolerance = as_double(tolerance_obj, "tolerance");
        std::vector<Segment> segs;
        for (const auto& p : parts) segs.insert(segs.end(), p.segments().begin(), p.segments().end());
        Path path(std::move(segs), tolerance);
        const auto r = as_optional(blend_radius, "blend_radius");
        return r ? path.blended(*r) : path;
      },
      py::arg("parts"), py::kw_only(), py::arg("blend_radius") = py::none(), py::arg("tolerance") = 1e-9,
      "Joins paths end to start; a gap above tolerance raises rvc.InvalidInputError naming the segment.\n"
      "blend_radius rounds every corner between two lines with a tangent arc of that radius.");
  m.def(
      "sphere_path",
      [](const ArrayLike& center, const Number& radius_obj, const ArrayLike& points, const Number& tolerance_obj) {
        const double radius = as_double(radius_obj, "radius");
        const double tolerance = as_double(tolerance_obj, "tolerance");
        const DoubleArray a = as_array(points, "points");
        if (a.ndim() != 2 || a.shape(1) != 3)
          throw InvalidInput(str("points must have shape (n, 3), got ", shape_of(a)));
        std::vector<Eigen::Vector3d> pts;
        for (py::ssize_t i = 0; i < a.shape(0); ++i)
          pts.emplace_back(a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]);
        return traj::sphere_path(as_point(center, "center"), radius, pts, tolerance);
      },
      py::arg("center"), py::arg("radius"), py::arg("points"), py::kw_only(), py::arg("tolerance") = 1e-9, R"doc(
Geodesics (great-circle arcs) through points on the sphere, in order.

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
      .def_readonly("frenet", &CartesianSample::frenet, "Frenet frames [t n b] as columns, (N, 3, 3).")
      .def_readonly("w", &CartesianSample::w, "Angular velocity of R in the base frame (dR/dt = [w]x R), (N, 3).")
      .def_readonly("dw", &CartesianSample::dw, "Angular acceleration dw/dt, (N, 3).")
      .def("__repr__", [](const CartesianSample& s) { return sample_repr("CartesianSample", s.t); });

  py::class_<CartesianTrajectory>(m, "CartesianTrajectory", "A path followed with a timing law s(t).")
      .def_property_readonly("path", &CartesianTrajectory::path)
      .def_property_readonly("timing", &CartesianTrajectory::timing)
      .def_property_readonly("t0", [](const CartesianTrajectory& c) { return c.timing().t0(); })
      .def_property_readonly("t1", [](const CartesianTrajectory& c) { return c.timing().t1(); })
      .def_property_readonly("duration", [](const CartesianTrajectory& c) { return c.timing().duration(); })
      .def("sample", &cartesian_sample, py::arg("t") = py::none(), py::kw_only(), py::arg("n") = 501,
           "p, v, a, j, R, the Frenet frame, w and dw at times t (default: n times on [t0, t1]).")
      .def(
          "plot",
          [](py::object self, py::args args, py::kwargs kwargs) {
            return call_plot("rvc.traj.plot", "plot_cartesian", self, args, kwargs);
          },
          "Position, velocity, acceleration and jerk per axis against time (rvc.traj.plot.plot_cartesian).")
      .def("__repr__", [](const CartesianTrajectory& c) {
        return str("CartesianTrajectory(segments=", c.path().segments().size(), ", length=", c.path().length(),
                   ", t0=", c.timing().t0(), ", t1=", c.timing().t1(), ")");
      });

  m.def("cartesian", &cartesian, py::arg("path"), py::arg("timing"), py::kw_only(), py::arg("orientation") = "frenet",
        R"doc(
A Cartesian trajectory: `path` followed with the timing law `timing` (a 1-dof Trajectory
from s = 0 to s = path.length, for example traj.trapezoidal(0, path.length, ...)).

orientation: "frenet" (R = [t n b]), "normal" (x along t, z along n), a 3x3 rotation
(constant), a pair (R0, R1): slerp from R0 to R1 with the fraction s / length, or an
OrientationSpline (traj.orientation_spline) whose times are arc lengths from 0 to
path.length: the tool reaches each waypoint rotation where the path is at that arc length.

The sample's w and dw are the angular velocity and acceleration of R in the base frame
(dR/dt = [w]x R): w = s' w_s(s) for a spline. The Frenet and normal frames turn at
s' p' x p'' (zero on lines, s'/r about an arc's axis), so their w steps where a line
meets an arc.
)doc");
}

}  // namespace rvc::bindings
