// Bindings of rvc/vision/fitting.hpp: RANSAC planes and lines.
#include "rvc/vision/fitting.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "../common/pickle.hpp"
#include "vision.hpp"

namespace rvc::bindings {

namespace v = rvc::vision;

namespace {
constexpr char kBackends[] = "'rvc', 'pcl'";
}  // namespace

py::tuple line_state(const v::Line& l) {
  return py::make_tuple(l.point, l.direction, state_array(l.inliers), l.rms, l.iterations, l.s_min, l.s_max);
}

v::Line line_from_state(const py::tuple& s) {
  const py::tuple t = state_tuple(s, 7, "Line");
  v::Line l;
  l.point = t[0].cast<Eigen::Vector3d>();
  l.direction = t[1].cast<Eigen::Vector3d>();
  l.inliers = state_vector<std::int64_t>(t[2]);
  l.rms = t[3].cast<double>();
  l.iterations = t[4].cast<int>();
  l.s_min = t[5].cast<double>();
  l.s_max = t[6].cast<double>();
  return l;
}

void bind_fitting(py::module_& m) {
  py::class_<v::Plane>(m, "Plane", "Plane n . p + d = 0, |n| = 1, n towards the origin (d >= 0).")
      .def_readonly("normal", &v::Plane::normal)
      .def_readonly("d", &v::Plane::d)
      .def_property_readonly(
          "inliers",
          [](py::object self) {
            const auto& p = self.cast<const v::Plane&>();
            return view(p.inliers, {static_cast<py::ssize_t>(p.inliers.size())}, self);
          },
          "Indices of the inliers into the points, increasing (int64).")
      .def_readonly("rms", &v::Plane::rms, "RMS distance of the inliers.")
      .def_readonly("iterations", &v::Plane::iterations, "RANSAC hypotheses drawn (-1: not reported by PCL).")
      .def(
          "distance",
          [](const v::Plane& pl, const ArrayLike& points_obj) {
            const DoubleArray p = as_points(points_obj);
            py::array_t<double> out(p.shape(0));
            for (py::ssize_t i = 0; i < p.shape(0); ++i)
              out.mutable_data()[i] = pl.distance(Eigen::Map<const Eigen::Vector3d>(p.data() + 3 * i));
            return out;
          },
          py::arg("points"), "Signed distances (N,) of points (N, 3); positive on the normal's side.")
      .def(py::pickle(
          [](const v::Plane& p) { return py::make_tuple(p.normal, p.d, state_array(p.inliers), p.rms, p.iterations); },
          [](const py::tuple& s) {
            const py::tuple t = state_tuple(s, 5, "Plane");
            v::Plane p;
            p.normal = t[0].cast<Eigen::Vector3d>();
            p.d = t[1].cast<double>();
            p.inliers = state_vector<std::int64_t>(t[2]);
            p.rms = t[3].cast<double>();
            p.iterations = t[4].cast<int>();
            return p;
          }))
      .def("__repr__", [](const v::Plane& p) {
        return str("Plane(normal=[", p.normal[0], ", ", p.normal[1], ", ", p.normal[2], "], d=", p.d,
                   ", inliers=", p.inliers.size(), ", rms=", p.rms, ")");
      });

  py::class_<v::Line>(m, "Line", "3D line point + s direction; point is the inliers' centroid.")
      .def_readonly("point", &v::Line::point)
      .def_readonly("direction", &v::Line::direction)
      .def_property_readonly("inliers",
                             [](py::object self) {
                               const auto& l = self.cast<const v::Line&>();
                               return view(l.inliers, {static_cast<py::ssize_t>(l.inliers.size())}, self);
                             })
      .def_readonly("rms", &v::Line::rms)
      .def_readonly("iterations", &v::Line::iterations)
      .def_readonly("s_min", &v::Line::s_min, "Extent of the inliers along the direction.")
      .def_readonly("s_max", &v::Line::s_max)
      .def_property_readonly(
          "endpoints",
          [](const v::Line& l) {
            Eigen::Matrix<double, 2, 3, Eigen::RowMajor> e;
            e.row(0) = l.point + l.s_min * l.direction;
            e.row(1) = l.point + l.s_max * l.direction;
            return e;
          },
          "(2, 3): the segment the inliers span.")
      .def(py::pickle([](const v::Line& l) { return line_state(l); },
                      [](const py::tuple& s) { return line_from_state(s); }))
      .def("__repr__", [](const v::Line& l) {
        return str("Line(point=[", l.point[0], ", ", l.point[1], ", ", l.point[2], "], direction=[", l.direction[0],
                   ", ", l.direction[1], ", ", l.direction[2], "], inliers=", l.inliers.size(), ")");
      });

  m.def(
      "fit_plane",
      [](const ArrayLike& points_obj, const Number& threshold_obj, const Integer& max_iterations, const Integer& seed,
         const Number& probability_obj, const Integer& refine_iterations, const Choice<kBackends>& backend_choice) {
        const double threshold = as_double(threshold_obj, "threshold");
        const double probability = as_double(probability_obj, "probability");
        const std::string& backend = backend_choice.value;
        const v::RansacOptions o = ransac(threshold, max_iterations, seed, probability, refine_iterations);
        if (backend != "rvc" && backend != "pcl")
          throw InvalidInput(str("backend='", backend, "' must be 'rvc' or 'pcl'"));
        const DoubleArray p = as_points(points_obj);
        py::gil_scoped_release release;
        const std::size_t n = static_cast<std::size_t>(p.shape(0));
        return backend == "pcl" ? v::fit_plane_pcl(p.data(), n, o) : v::fit_plane(p.data(), n, o);
      },
      py::arg("points"), py::kw_only(), py::arg("threshold"), py::arg("max_iterations") = 1000, py::arg("seed") = 0,
      py::arg("probability") = 0.999, py::arg("refine_iterations") = 5, py::arg("backend") = "rvc");
  m.def(
      "fit_planes",
      [](const ArrayLike& points_obj, const Integer& count_obj, const Number& threshold_obj,
         const Integer& min_inliers_obj, const Integer& max_iterations, const Integer& seed,
         const Number& probability_obj, const Integer& refine_iterations) {
        const double threshold = as_double(threshold_obj, "threshold");
        const double probability = as_double(probability_obj, "probability");
        const int count = static_cast<int>(as_int(count_obj, "count", 1, kMaxInt));
        const auto min_inliers = static_cast<std::size_t>(as_int(min_inliers_obj, "min_inliers", 0, 1LL << 50));
        const v::RansacOptions o = ransac(threshold, max_iterations, seed, probability, refine_iterations);
        const DoubleArray p = as_points(points_obj);
        py::gil_scoped_release release;
        return v::fit_planes(p.data(), static_cast<std::size_t>(p.shape(0)), count, min_inliers, o);
      },
      py::arg("points"), py::arg("count"), py::kw_only(), py::arg("threshold"), py::arg("min_inliers") = 100,
      py::arg("max_iterations") = 1000, py::arg("seed") = 0, py::arg("probability") = 0.999,
      py::arg("refine_iterations") = 5);
  m.def(
      "fit_line",
      [](const ArrayLike& points_obj, const Number& threshold_obj, const Integer& max_iterations, const Integer& seed,
         const Number& probability_obj, const Integer& refine_iterations) {
        const double threshold = as_double(threshold_obj, "threshold");
        const double probability = as_double(probability_obj, "probability");
        const v::RansacOptions o = ransac(threshold, max_iterations, seed, probability, refine_iterations);
        const DoubleArray p = as_points(points_obj);
        py::gil_scoped_release release;
        return v::fit_line(p.data(), static_cast<std::size_t>(p.shape(0)), o);
      },
      py::arg("points"), py::kw_only(), py::arg("threshold"), py::arg("max_iterations") = 1000, py::arg("seed") = 0,
      py::arg("probability") = 0.999, py::arg("refine_iterations") = 5);
}

}  // namespace rvc::bindings
