// Bindings of rvc/vision/pca.hpp: canonical frames of point sets.
#include "rvc/vision/pca.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "../common/pickle.hpp"
#include "vision.hpp"

namespace rvc::bindings {

namespace v = rvc::vision;

void bind_pca(py::module_& m) {
  py::class_<v::Frame>(m, "Frame", "Canonical frame of a point set (PCA of its covariance).")
      .def_readonly("centroid", &v::Frame::centroid)
      .def_readonly("axes", &v::Frame::axes, "Principal axes as columns, by decreasing variance; right-handed.")
      .def_readonly("eigenvalues", &v::Frame::eigenvalues, "Covariance eigenvalues (1/N), decreasing.")
      .def_readonly("covariance", &v::Frame::covariance)
      .def_readonly("skewness", &v::Frame::skewness, "Third central moments along the first two axes.")
      .def_property_readonly("transform", &v::Frame::transform, "4 x 4 world-from-canonical [axes centroid; 0 1].")
      .def(py::pickle(
          [](const v::Frame& f) { return py::make_tuple(f.centroid, f.axes, f.eigenvalues, f.covariance, f.skewness); },
          [](const py::tuple& s) {
            const py::tuple t = state_tuple(s, 5, "Frame");
            v::Frame f;
            f.centroid = t[0].cast<Eigen::Vector3d>();
            f.axes = t[1].cast<Eigen::Matrix3d>();
            f.eigenvalues = t[2].cast<Eigen::Vector3d>();
            f.covariance = t[3].cast<Eigen::Matrix3d>();
            f.skewness = t[4].cast<Eigen::Vector2d>();
            return f;
          }))
      .def("__repr__", [](const v::Frame& f) {
        return str("Frame(centroid=[", f.centroid[0], ", ", f.centroid[1], ", ", f.centroid[2], "], eigenvalues=[",
                   f.eigenvalues[0], ", ", f.eigenvalues[1], ", ", f.eigenvalues[2], "])");
      });
  m.def(
      "canonical_frame",
      [](const ArrayLike& points_obj) {
        const DoubleArray p = as_points(points_obj);
        py::gil_scoped_release release;
        return v::canonical_frame(p.data(), static_cast<std::size_t>(p.shape(0)));
      },
      py::arg("points"),
      "PCA in double precision; axes signed by the third moment (heavier tail positive), right-handed.");
}

}  // namespace rvc::bindings
