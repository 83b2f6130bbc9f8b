// Bindings of rvc/camera/intrinsics.hpp: pinhole intrinsics, given as an Intrinsics or a 3 x 3 matrix.
#include "rvc/camera/intrinsics.hpp"

#include "camera.hpp"

namespace rvc::bindings {

camera::Intrinsics intrinsics_of(py::handle h) {
  if (py::isinstance<camera::Intrinsics>(h)) return h.cast<camera::Intrinsics>();
  const py::array a = as_numeric(h, "K");
  if (a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3)
    throw InvalidInput(str("K must be an Intrinsics or a 3 x 3 matrix, got shape ", shape_of(a)));
  const DoubleArray M = ensured<DoubleArray>(a);
  const double* k = M.data();
  if (k[1] != 0.0 || k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0)
    throw InvalidInput(str("K must be [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] (no skew), got [[", k[0], ", ", k[1], ", ",
                           k[2], "], [", k[3], ", ", k[4], ", ", k[5], "], [", k[6], ", ", k[7], ", ", k[8], "]]"));
  camera::Intrinsics K{k[0], k[4], k[2], k[5]};
  K.validate();
  return K;
}

void bind_intrinsics(py::module_& m) {
  py::class_<camera::Intrinsics>(m, "Intrinsics",
                                 "Pinhole intrinsics in pixels (OpenCV convention: pixel centres at integers).")
      .def(py::init([](const Number& fx_obj, const Number& fy_obj, const Number& cx_obj, const Number& cy_obj) {
             const double fx = as_double(fx_obj, "fx");
             const double fy = as_double(fy_obj, "fy");
             const double cx = as_double(cx_obj, "cx");
             const double cy = as_double(cy_obj, "cy");
             camera::Intrinsics K{fx, fy, cx, cy};
             K.validate();
             return K;
           }),
           py::arg("fx"), py::arg("fy"), py::arg("cx"), py::arg("cy"))
      .def_readonly("fx", &camera::Intrinsics::fx)
      .def_readonly("fy", &camera::Intrinsics::fy)
      .def_readonly("cx", &camera::Intrinsics::cx)
      .def_readonly("cy", &camera::Intrinsics::cy)
      .def_property_readonly(
          "K",
          [](const camera::Intrinsics& K) {
            Eigen::Matrix3d M;
            M << K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1;
            return M;
          },
          "The 3 x 3 camera matrix.")
      .def(py::pickle(
          [](const camera::Intrinsics& K) { return py::make_tuple(K.fx, K.fy, K.cx, K.cy); },
          [](const py::tuple& t) {
            if (t.size() != 4)
              throw InvalidInput(str("cannot unpickle Intrinsics: its state has ", t.size(), " entries, 4 expected"));
            camera::Intrinsics K{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>(), t[3].cast<double>()};
            K.validate();
            return K;
          }))
      .def("__repr__", [](const camera::Intrinsics& K) {
        return str("Intrinsics(fx=", K.fx, ", fy=", K.fy, ", cx=", K.cx, ", cy=", K.cy, ")");
      });
}

}  // namespace rvc::bindings
