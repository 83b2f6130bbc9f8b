// The extension module rvc._vision: clouds, meshes, PCA frames, fitting, boundaries, files.
#include "../common/errors.hpp"
#include "vision.hpp"

PYBIND11_MODULE(_vision, m) {
  m.doc() = "rvc C++ core: RGB-D clouds, organised meshes, PCA frames, RANSAC fitting, boundaries, cloud/mesh files.";
  rvc::bindings::register_errors();
  pybind11::module_::import("rvc._camera");  // Intrinsics
  rvc::bindings::bind_cloud(m);
  rvc::bindings::bind_mesh(m);
  rvc::bindings::bind_pca(m);
  rvc::bindings::bind_fitting(m);
  rvc::bindings::bind_boundary(m);
  rvc::bindings::bind_io(m);
}
