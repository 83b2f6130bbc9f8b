// The extension module rvc._camera: intrinsics, poses, rendering, features, calibration,
// markers, stereo depth and surfaces.
#include "../common/errors.hpp"
#include "camera.hpp"

PYBIND11_MODULE(_camera, m) {
  m.doc() =
      "rvc C++ core: camera intrinsics and poses (Fiore, LM, RANSAC), rendering, SIFT, chessboard calibration, "
      "ArUco markers, stereo depth, Poisson surfaces.";
  rvc::bindings::register_errors();
  rvc::bindings::bind_intrinsics(m);
  rvc::bindings::bind_pose(m);
  rvc::bindings::bind_render(m);
  rvc::bindings::bind_features(m);
  rvc::bindings::bind_calibration(m);
  rvc::bindings::bind_markers(m);
  rvc::bindings::bind_stereo(m);
  rvc::bindings::bind_surface(m);
  rvc::bindings::bind_distortion(m);
  rvc::bindings::bind_fusion(m);
  rvc::bindings::bind_vertex_colors(m);
}
