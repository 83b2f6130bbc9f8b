// Bindings of rvc/vision/boundary.hpp: object boundaries with side lines and corners.
#include "rvc/vision/boundary.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "../common/pickle.hpp"
#include "vision.hpp"

namespace rvc::bindings {

namespace v = rvc::vision;

void bind_boundary(py::module_& m) {
  py::class_<v::Boundary>(m, "Boundary", "Outer contour of a mask, its 3D points, side lines and corners.")
      .def_property_readonly(
          "contour",
          [](py::object self) {
            const auto& b = self.cast<const v::Boundary&>();
            return view(b.contour, {static_cast<py::ssize_t>(b.contour.size() / 2), 2}, self);
          },
          "(M, 2) int pixels (u, v) in contour order.")
      .def_property_readonly(
          "points",
          [](py::object self) {
            const auto& b = self.cast<const v::Boundary&>();
            return view(b.points, {static_cast<py::ssize_t>(b.points.size() / 3), 3}, self);
          },
          "(K, 3) 3D points of the contour's valid pixels.")
      .def_property_readonly(
          "polygon",
          [](py::object self) {
            const auto& b = self.cast<const v::Boundary&>();
            return view(b.polygon, {static_cast<py::ssize_t>(b.polygon.size())}, self);
          },
          "Contour indices of the simplified polygon's vertices.")
      .def_readonly("lines", &v::Boundary::lines, "One Line per side, in contour order.")
      .def_property_readonly(
          "corners",
          [](const v::Boundary& b) {
            py::array_t<double> c({static_cast<py::ssize_t>(b.corners.size()), py::ssize_t{3}});
            for (std::size_t i = 0; i < b.corners.size(); ++i)
              for (int k = 0; k < 3; ++k) c.mutable_data()[3 * i + k] = b.corners[i][k];
            return c;
          },
          "(C, 3): corner i is where lines i and i + 1 (cyclically) meet.")
      .def(py::pickle(
          [](const v::Boundary& b) {
            py::list lines, corners;
            for (const v::Line& l : b.lines) lines.append(py::cast(l));
            for (const Eigen::Vector3d& c : b.corners) corners.append(py::cast(c));
            return py::make_tuple(state_array(b.contour), state_array(b.points), state_array(b.polygon), lines,
                                  corners);
          },
          [](const py::tuple& s) {
            const py::tuple t = state_tuple(s, 5, "Boundary");
            v::Boundary b;
            b.contour = state_vector<int>(t[0]);
            b.points = state_vector<double>(t[1]);
            b.polygon = state_vector<int>(t[2]);
            for (const py::handle l : t[3]) b.lines.push_back(l.cast<v::Line>());
            for (const py::handle c : t[4]) b.corners.push_back(c.cast<Eigen::Vector3d>());
            return b;
          }));
  m.def(
      "fit_boundary",
      [](const ArrayLike& xyz_obj, const ArrayLike& valid_obj, const ArrayLike& mask_obj, std::optional<v::Plane> plane,
         const Number& line_threshold_obj, const Number& epsilon_obj, const Number& trim_obj,
         const Integer& min_points_obj, const Integer& close_radius_obj, const Number& max_parallel_deg_obj,
         const Integer& seed_obj) {
        const double line_threshold = as_double(line_threshold_obj, "line_threshold");
        const double epsilon = as_double(epsilon_obj, "epsilon");
        const double trim = as_double(trim_obj, "trim");
        const double max_parallel_deg = as_double(max_parallel_deg_obj, "max_parallel_deg");
        const int min_points = static_cast<int>(as_int(min_points_obj, "min_points", 2, kMaxInt));
        const int close_radius = static_cast<int>(as_int(close_radius_obj, "close_radius", 0, 10000));
        const std::uint64_t seed = as_seed(seed_obj);
        auto [xyz, valid] = as_organized(xyz_obj, valid_obj);
        const ByteArray mask = as_mask(mask_obj.h, "mask", xyz.shape(0), xyz.shape(1));
        v::BoundaryOptions o{line_threshold, epsilon, trim, min_points, close_radius, max_parallel_deg, seed};
        py::gil_scoped_release release;
        return v::fit_boundary(xyz.data(), valid.data(), mask.data(), static_cast<int>(xyz.shape(0)),
                               static_cast<int>(xyz.shape(1)), plane, o);
      },
      py::arg("xyz"), py::arg("valid"), py::arg("mask"), py::arg("plane"), py::arg("line_threshold"),
      py::arg("epsilon"), py::arg("trim"), py::arg("min_points"), py::arg("close_radius"), py::arg("max_parallel_deg"),
      py::arg("seed"));
  m.def(
      "intersect_lines",
      [](const v::Line& a, const v::Line& b, const Number& max_parallel_deg_obj) {
        const double max_parallel_deg = as_double(max_parallel_deg_obj, "max_parallel_deg");
        return v::intersect(a, b, max_parallel_deg);
      },
      py::arg("a"), py::arg("b"), py::arg("max_parallel_deg") = 20.0,
      "The midpoint of the common perpendicular of two lines; None when nearly parallel.");
}

}  // namespace rvc::bindings
