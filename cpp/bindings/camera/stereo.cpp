// Bindings of rvc/camera/stereo.hpp: dense depth from calibrated view pairs and their consistency.
#include "rvc/camera/stereo.hpp"

#include <pybind11/stl.h>

#include "camera.hpp"

namespace rvc::bindings {

void bind_stereo(py::module_& m) {
  m.def(
      "pair_depth",
      [](const ArrayLike& image_a, const IntrinsicsLike& K_a, const PoseLike& pose_a, const ArrayLike& image_b,
         const IntrinsicsLike& K_b, const PoseLike& pose_b, const Number& zmin_obj, const Number& zmax_obj,
         const Integer& block_size, const Integer& uniqueness, const Integer& max_disparities) {
        const double zmin = as_double(zmin_obj, "zmin");
        const double zmax = as_double(zmax_obj, "zmax");
        const Bytes ga = grey_of(image_a.h, "image_a"), gb = grey_of(image_b.h, "image_b");
        camera::StereoView a{ga.data(), static_cast<int>(ga.shape(1)), static_cast<int>(ga.shape(0)),
                             intrinsics_of(K_a), pose_of(pose_a)};
        camera::StereoView b{gb.data(), static_cast<int>(gb.shape(1)), static_cast<int>(gb.shape(0)),
                             intrinsics_of(K_b), pose_of(pose_b)};
        camera::StereoOptions o;
        o.zmin = zmin;
        o.zmax = zmax;
        o.block_size = static_cast<int>(as_int(block_size, "block_size", 3, 11));
        o.uniqueness = static_cast<int>(as_int(uniqueness, "uniqueness", 0, 100));
        o.max_disparities = static_cast<int>(as_int(max_disparities, "max_disparities", 16, 1 << 16));
        py::array_t<float> depth({ga.shape(0), ga.shape(1)});
        float* out = depth.mutable_data();
        {
          py::gil_scoped_release release;
          camera::pair_depth(a, b, o, out);
        }
        return depth;
      },
      py::arg("image_a"), py::arg("K_a"), py::arg("pose_a"), py::arg("image_b"), py::arg("K_b"), py::arg("pose_b"),
      py::kw_only(), py::arg("zmin"), py::arg("zmax"), py::arg("block_size") = 5, py::arg("uniqueness") = 10,
      py::arg("max_disparities") = 512,
      R"(Depth map (H, W) float32 of view a (camera z, NaN where unknown) from the calibrated pair (a, b):
rectified by rvc onto a plane parallel to the baseline, matched by OpenCV's StereoSGBM over the
disparities that the depth range [zmin, zmax] implies, triangulated and written back into view a.)");

  m.def(
      "consistent_depth",
      [](const ArrayLike& a_obj, const ArrayLike& b_obj, const Number& tolerance_obj) {
        const double tolerance = as_double(tolerance_obj, "tolerance");
        const Floats a = ensured<Floats>(as_numeric(a_obj, "a")), b = ensured<Floats>(as_numeric(b_obj, "b"));
        if (a.ndim() != 2 || b.ndim() != 2 || a.shape(0) != b.shape(0) || a.shape(1) != b.shape(1))
          throw InvalidInput(str("depth maps must be 2-D of one shape, got ", shape_of(a), " and ", shape_of(b)));
        py::array_t<float> out({a.shape(0), a.shape(1)});
        const float *pa = a.data(), *pb = b.data();
        float* po = out.mutable_data();
        const int n = static_cast<int>(a.size());
        {
          py::gil_scoped_release release;
          camera::consistent_depth(pa, pb, n, tolerance, po);
        }
        return out;
      },
      py::arg("a"), py::arg("b"), py::kw_only(), py::arg("tolerance") = 0.01,
      "Depths two maps agree on within tolerance (relative): their mean; NaN elsewhere.");
}

}  // namespace rvc::bindings
