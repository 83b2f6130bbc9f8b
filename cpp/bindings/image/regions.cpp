// Bindings of rvc/image/regions.hpp: hole filling, area opening, labelling, regionprops.
#include "rvc/image/regions.hpp"

#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include "image.hpp"

namespace rvc::bindings {

namespace {
struct Labels {
  py::array_t<std::int32_t> labels;
  int count;
};
}  // namespace

void bind_regions(py::module_& m) {
  py::class_<Labels>(m, "Labels", "Connected components of a mask.")
      .def_readonly("labels", &Labels::labels, "(H, W) int32: 1..count, 0 background.")
      .def_readonly("count", &Labels::count, "Number of components.")
      .def("__repr__", [](const Labels& l) {
        return str("Labels(count=", l.count, ", shape=(", l.labels.shape(0), ", ", l.labels.shape(1), "))");
      });
  m.def(
      "fill_holes",
      [](const ArrayLike& mask) {
        const auto in = as_bytes_mask(mask.h, "mask");
        py::array_t<std::uint8_t> out({in.shape(0), in.shape(1)});
        std::uint8_t* dst = out.mutable_data();
        {
          py::gil_scoped_release release;
          image::fill_holes(in.data(), static_cast<int>(in.shape(0)), static_cast<int>(in.shape(1)), dst);
        }
        return as_bool(out);
      },
      py::arg("mask"), "The mask with its holes (background not 4-connected to the border) set.");

  m.def(
      "area_open",
      [](const ArrayLike& mask, const Integer& min_area_obj, const Integer& connectivity_obj) {
        const int min_area = static_cast<int>(as_int(min_area_obj, "min_area", 0, kMaxInt));
        const int connectivity = static_cast<int>(as_int(connectivity_obj, "connectivity", 4, 8));
        const auto in = as_bytes_mask(mask.h, "mask");
        py::array_t<std::uint8_t> out({in.shape(0), in.shape(1)});
        std::uint8_t* dst = out.mutable_data();
        {
          py::gil_scoped_release release;
          image::area_open(in.data(), static_cast<int>(in.shape(0)), static_cast<int>(in.shape(1)), min_area,
                           connectivity, dst);
        }
        return as_bool(out);
      },
      py::arg("mask"), py::arg("min_area"), py::arg("connectivity") = 8,
      "The mask without its components of fewer than `min_area` pixels.");

  m.def(
      "regionprops",
      [](const ArrayLike& labels_obj, const std::optional<ArrayLike>& intensity_obj) {
        const py::array a = as_image(labels_obj.h, "labels");
        const char k = a.dtype().kind();
        if (k == 'f') throw InvalidInput(str("labels must be an integer or bool array, got dtype ", dtype_name(a)));
        if (k != 'b') {
          const py::object lo = a.attr("min")(), hi = a.attr("max")();
          if (lo.cast<double>() < 0) throw InvalidInput(str("labels must be >= 0, got ", lo.cast<double>()));
          if (hi.cast<double>() > 1e8) throw InvalidInput(str("labels must be <= 1e8, got ", hi.cast<double>()));
        }
        const auto labels = ensured<py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>>(a);
        py::array_t<double, py::array::c_style | py::array::forcecast> intensity;
        const bool has_intensity = intensity_obj && !intensity_obj->h.is_none();
        if (has_intensity) {
          const py::array ia = as_image(intensity_obj->h, "intensity");
          if (ia.shape(0) != a.shape(0) || ia.shape(1) != a.shape(1))
            throw InvalidInput(str("intensity has shape ", shape_of(ia), ", labels ", shape_of(a)));
          intensity = contiguous<double>(ia, "intensity");
        }
        const double* ip = has_intensity ? intensity.data() : nullptr;
        image::RegionProps p;
        {
          py::gil_scoped_release release;
          p = image::regionprops(labels.data(), static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), ip);
        }
        py::typing::Dict<py::str, py::array> d;
        py::array_t<std::int32_t> label(p.count);
        for (int i = 0; i < p.count; ++i) label.mutable_data()[i] = i + 1;
        d["Label"] = label;
        d["Area"] = column(p.area);
        d["Centroid"] = columns(p.centroid);
        d["BoundingBox"] = columns(p.bounding_box);
        d["MajorAxisLength"] = column(p.major_axis);
        d["MinorAxisLength"] = column(p.minor_axis);
        d["Eccentricity"] = column(p.eccentricity);
        d["Orientation"] = column(p.orientation);
        d["Perimeter"] = column(p.perimeter);
        d["Circularity"] = column(p.circularity);
        d["EquivDiameter"] = column(p.equiv_diameter);
        d["ConvexArea"] = column(p.convex_area);
        d["Solidity"] = column(p.solidity);
        d["FilledArea"] = column(p.filled_area);
        d["Extent"] = column(p.extent);
        d["EulerNumber"] = column(p.euler_number);
        d["MaxFeretDiameter"] = column(p.max_feret);
        d["MaxFeretAngle"] = column(p.max_feret_angle);
        d["MinFeretDiameter"] = column(p.min_feret);
        d["MinFeretAngle"] = column(p.min_feret_angle);
        const py::ssize_t n = p.count;
        d["MaxFeretCoordinates"] = columns(p.max_feret_coordinates).attr("reshape")(n, 2, 2);
        d["MinFeretCoordinates"] = columns(p.min_feret_coordinates).attr("reshape")(n, 2, 2);
        d["Extrema"] = columns(p.extrema).attr("reshape")(n, 8, 2);
        d["CentralMoments"] = columns(p.central_moments).attr("reshape")(n, 4, 4);
        d["HuMoments"] = columns(p.hu_moments);
        if (ip) {
          d["MeanIntensity"] = column(p.mean_intensity);
          d["MinIntensity"] = column(p.min_intensity);
          d["MaxIntensity"] = column(p.max_intensity);
          d["WeightedCentroid"] = columns(p.weighted_centroid);
        }
        return d;
      },
      py::arg("labels"), py::arg("intensity") = py::none(),
      "Region properties (MATLAB semantics, 0-based pixel coordinates) as a dict of arrays, one row per label "
      "1..max(labels).");
  m.def(
      "label",
      [](const ArrayLike& mask_obj, const Integer& connectivity_obj) {
        const int connectivity = static_cast<int>(as_int(connectivity_obj, "connectivity", 4, 8));
        const py::array_t<std::uint8_t> mask = as_bytes_mask(mask_obj.h, "mask");
        const int H = static_cast<int>(mask.shape(0)), W = static_cast<int>(mask.shape(1));
        if (H == 0 || W == 0) throw InvalidInput(str("mask is empty ", shape_of(mask)));
        py::array_t<std::int32_t> labels({H, W});
        const std::uint8_t* in = mask.data();
        std::int32_t* out = labels.mutable_data();
        int count;
        {
          py::gil_scoped_release release;
          count = image::label(in, H, W, connectivity, out);
        }
        return Labels{labels, count};
      },
      py::arg("mask"), py::arg("connectivity") = 8,
      "Connected components: labels (H, W) int32 with 1..count, 0 background, and count.");
}

}  // namespace rvc::bindings
